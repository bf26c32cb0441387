#pragma once
// The 18 joints at a glance: reference sent, angle measured and their difference, degrees
// relative to neutral, one row per joint ("leg 1 coxa" .. "leg 6 tibia").
#include "robot/robot.h"

#include <QTableWidget>

namespace gs::widgets {

class JointFeedbackTable : public QTableWidget {
    Q_OBJECT
public:
    explicit JointFeedbackTable(QWidget* parent = nullptr);

    void showJoints(const robot::JointArray& refs_deg, const robot::JointArray& measured_deg);
    void clearValues();
    /// The measured angle shown for a joint (NaN before any feedback).
    double measuredShown(int joint) const;
    /// How many times the values were refreshed.
    int updates() const { return updates_; }

private:
    int updates_ = 0;
};

} // namespace gs::widgets
