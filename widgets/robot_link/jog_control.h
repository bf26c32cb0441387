#pragma once
// Jogging one joint: leg and joint, an offset in degrees from neutral (within the joint's
// range), and Jog, which asks for the neutral pose with that one joint moved.
#include "robot/robot.h"

#include <QWidget>

class QComboBox;
class QDoubleSpinBox;
class QPushButton;

namespace gs::widgets {

class JogControl : public QWidget {
    Q_OBJECT
public:
    explicit JogControl(QWidget* parent = nullptr);

    /// The offset box follows the ranges of the robot's joints.
    void setRobot(const robot::RobotDescription& robot);
    int joint() const;
    double offset_deg() const;
    void select(int leg, int joint, double offset_deg);

    QComboBox* legBox() const { return leg_; }
    QComboBox* jointBox() const { return joint_; }
    QDoubleSpinBox* offsetBox() const { return offset_; }
    QPushButton* jogButton() const { return jog_; }

signals:
    /// References: neutral everywhere, `offset_deg` on `joint` (leg*3 + j).
    void jogRequested(int joint, double offset_deg);

private:
    void updateRange();

    robot::RobotDescription robot_;
    QComboBox* leg_;
    QComboBox* joint_;
    QDoubleSpinBox* offset_;
    QPushButton* jog_;
};

} // namespace gs::widgets
