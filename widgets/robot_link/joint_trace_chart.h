#pragma once
// One joint over the last seconds: the reference sent and the angle measured, live. Keeps the
// history of all 18 joints, so choosing another joint shows its past at once.
#include "robot/robot.h"

#include <QWidget>
#include <deque>

class QComboBox;
class QCustomPlot;

namespace gs::widgets {

class JointTraceChart : public QWidget {
    Q_OBJECT
public:
    explicit JointTraceChart(QWidget* parent = nullptr);

    void append(double t_s, const robot::JointArray& refs_deg,
                const robot::JointArray& measured_deg);
    void clear();
    void setJoint(int joint);
    int joint() const { return joint_; }
    /// Redraws with the samples appended since the last call (the panel calls it at 10 Hz).
    void refresh();

    QCustomPlot* plot() const { return plot_; }
    QComboBox* jointBox() const { return jointBox_; }
    double window_s() const { return window_s_; }

private:
    struct Sample {
        double t_s;
        robot::JointArray refs, measured;
    };
    QCustomPlot* plot_;
    QComboBox* jointBox_;
    std::deque<Sample> samples_;
    int joint_ = 1;
    double window_s_ = 10.0;
    bool dirty_ = false;
};

} // namespace gs::widgets
