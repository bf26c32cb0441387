#pragma once
// Turns what the robot link delivers into data-set rows (measurement-format.md): each FEEDBACK
// with the MOCAP frame of the same robot time (when the robot sends MOCAP), converted to the
// format's units; trunk x, y and yaw relative to the first row's pose in its heading. A FEEDBACK
// whose MOCAP never came gives a row with those columns empty (NaN: "not measured here").
#include "link/messages.h"
#include "robot/robot.h"

#include <optional>
#include <string>
#include <vector>

namespace gs::link {

struct RecordedRow {
    double t_s = 0;
    robot::JointArray refs_deg{};
    std::vector<double> measured; // one per column, NaN = not measured
};

class RowAssembler {
public:
    /// `columns`: known measured column names (q, foot, trunk, acc, gyro), in output order.
    /// Throws std::invalid_argument for a column it cannot fill.
    RowAssembler(std::vector<std::string> columns, bool expectMocap);

    /// A FEEDBACK at `t_s` (from the start of the experiment) with the references it applied.
    /// Returns the rows complete now (the previous one, if its MOCAP did not come).
    std::vector<RecordedRow> feedback(double t_s, const Feedback& fb,
                                      const robot::JointArray& refs_deg);
    std::vector<RecordedRow> mocap(const Mocap& m);
    /// The row still waiting for its MOCAP, if any.
    std::vector<RecordedRow> flush();

private:
    enum class Source { Joint, Acc, Gyro, Foot, Trunk, Angle };
    struct Column {
        Source source;
        int index; // joint, axis, foot*3+axis
    };
    RecordedRow build(const Mocap* m);

    std::vector<Column> columns_;
    bool expectMocap_;
    struct Pending {
        double t_s;
        Feedback fb;
        robot::JointArray refs;
    };
    std::optional<Pending> pending_;
    bool haveOrigin_ = false;
    double x0_ = 0, y0_ = 0, yaw0_deg_ = 0;
};

} // namespace gs::link
