#include "link/recording/row_assembler.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace gs::link {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double wrap180(double deg) {
    double d = std::fmod(deg + 180.0, 360.0);
    if (d < 0)
        d += 360.0;
    return d - 180.0;
}

int digit(char c) {
    return c >= '1' && c <= '9' ? c - '0' : -1;
}

/// Rounded to the micrometre the link carries.
double micro(double m) {
    return std::round(m * 1e6) / 1e6;
}

int axis(char c) {
    return c == 'x' ? 0 : c == 'y' ? 1 : c == 'z' ? 2 : -1;
}
} // namespace

RowAssembler::RowAssembler(std::vector<std::string> names, bool expectMocap)
    : expectMocap_(expectMocap) {
    for (const std::string& n : names) {
        Column c{Source::Joint, -1};
        if (n.size() == 4 && n[0] == 'q' && n[2] == '_' && digit(n[1]) >= 1 && digit(n[1]) <= 6 &&
            digit(n[3]) >= 1 && digit(n[3]) <= 3)
            c = {Source::Joint, (digit(n[1]) - 1) * 3 + digit(n[3]) - 1};
        else if (n == "acc_x" || n == "acc_y")
            c = {Source::Acc, axis(n.back())};
        else if (n.size() == 6 && n.rfind("gyro_", 0) == 0 && axis(n.back()) >= 0)
            c = {Source::Gyro, axis(n.back())};
        else if (n.size() == 7 && n.rfind("foot", 0) == 0 && n[5] == '_' && digit(n[4]) >= 1 &&
                 digit(n[4]) <= 6 && axis(n[6]) >= 0)
            c = {Source::Foot, (digit(n[4]) - 1) * 3 + axis(n[6])};
        else if (n == "trunk_x" || n == "trunk_y" || n == "trunk_z")
            c = {Source::Trunk, axis(n.back())};
        else if (n == "trunk_roll" || n == "trunk_pitch" || n == "trunk_yaw")
            c = {Source::Angle, n == "trunk_roll" ? 0 : n == "trunk_pitch" ? 1 : 2};
        else
            throw std::invalid_argument("RowAssembler: cannot record the column \"" + n + "\"");
        columns_.push_back(c);
    }
}

RecordedRow RowAssembler::build(const Mocap* m) {
    const Pending& p = *pending_;
    RecordedRow row;
    row.t_s = p.t_s;
    row.refs_deg = p.refs;
    if (m && !haveOrigin_) {
        haveOrigin_ = true;
        x0_ = m->trunk_um[0] / 1e6;
        y0_ = m->trunk_um[1] / 1e6;
        yaw0_deg_ = m->rpy_mdeg[2] / 1e3;
    }
    const double c0 = std::cos(-yaw0_deg_ * M_PI / 180.0), s0 = std::sin(-yaw0_deg_ * M_PI / 180.0);
    for (const Column& c : columns_) {
        double v = kNaN;
        switch (c.source) {
        case Source::Joint:
            v = degFromCentideg(p.fb.angles_cdeg[c.index]);
            break;
        case Source::Acc:
            v = p.fb.acc_cm_s2[c.index] / 100.0;
            break;
        case Source::Gyro:
            v = p.fb.gyro_ddeg_s[c.index] / 10.0;
            break;
        case Source::Foot:
            if (m)
                v = m->feet_um[c.index] / 1e6;
            break;
        case Source::Trunk:
            if (m) {
                const double dx = m->trunk_um[0] / 1e6 - x0_, dy = m->trunk_um[1] / 1e6 - y0_;
                v = c.index == 0   ? micro(c0 * dx - s0 * dy)
                    : c.index == 1 ? micro(s0 * dx + c0 * dy)
                                   : m->trunk_um[2] / 1e6;
            }
            break;
        case Source::Angle:
            if (m)
                v = c.index == 2 ? std::round(wrap180(m->rpy_mdeg[2] / 1e3 - yaw0_deg_) * 1e3) / 1e3
                                 : m->rpy_mdeg[c.index] / 1e3;
            break;
        }
        row.measured.push_back(v);
    }
    pending_.reset();
    return row;
}

std::vector<RecordedRow> RowAssembler::feedback(double t_s, const Feedback& fb,
                                                const robot::JointArray& refs_deg) {
    std::vector<RecordedRow> out = flush();
    pending_ = Pending{t_s, fb, refs_deg};
    if (!expectMocap_)
        out.push_back(build(nullptr));
    return out;
}

std::vector<RecordedRow> RowAssembler::mocap(const Mocap& m) {
    if (!pending_ || pending_->fb.robotTime_ms != m.robotTime_ms)
        return {};
    return {build(&m)};
}

std::vector<RecordedRow> RowAssembler::flush() {
    if (!pending_)
        return {};
    return {build(nullptr)};
}

} // namespace gs::link
