#include "render/pose_recording.h"
#include "common/units.h"

#include "robot/kinematics.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

namespace gs::render {

namespace {

// The simulator's link frame: x along the link, y along the joint's pitch axis.
Eigen::Matrix3d linkFrame(const Eigen::Vector3d& along, const Eigen::Vector3d& side) {
    const Eigen::Vector3d x = along.normalized();
    const Eigen::Vector3d y = (side - side.dot(x) * x).normalized();
    Eigen::Matrix3d m;
    m.col(0) = x;
    m.col(1) = y;
    m.col(2) = x.cross(y);
    return m;
}

sim::BodyBox worldBox(const Eigen::Isometry3d& trunk, const Eigen::Vector3d& size_m,
                      const Eigen::Vector3d& centre_trunk, const Eigen::Matrix3d& rot_trunk,
                      int leg, int part) {
    sim::BodyBox b;
    b.size_m = size_m;
    b.position_m = trunk * centre_trunk;
    b.orientation = Eigen::Quaterniond(trunk.linear() * rot_trunk).normalized();
    b.leg = leg;
    b.part = part;
    return b;
}

/// Value of column `name` at row, if the column is there and the cell is not empty.
std::optional<double> cell(const std::map<std::string, std::vector<double>>& channels,
                           const std::string& name, size_t row) {
    const auto it = channels.find(name);
    if (it == channels.end() || row >= it->second.size() || !std::isfinite(it->second[row]))
        return std::nullopt;
    return it->second[row];
}

Eigen::Isometry3d trunkAt(const std::map<std::string, std::vector<double>>& channels, size_t row,
                          const Eigen::Isometry3d& fallback) {
    static const char* position[3] = {"trunk_x", "trunk_y", "trunk_z"};
    static const char* angles[3] = {"trunk_roll", "trunk_pitch", "trunk_yaw"};
    Eigen::Isometry3d pose = fallback;
    for (int a = 0; a < 3; ++a) {
        if (const auto v = cell(channels, position[a], row))
            pose.translation()[a] = *v;
    }
    const auto roll = cell(channels, angles[0], row), pitch = cell(channels, angles[1], row),
               yaw = cell(channels, angles[2], row);
    if (roll && pitch && yaw)
        pose.linear() = trunkRotation(*roll, *pitch, *yaw);
    return pose;
}

robot::JointArray anglesAt(const robot::RobotDescription& robot,
                           const std::map<std::string, std::vector<double>>& channels, size_t row,
                           const robot::JointArray& fallback_deg) {
    robot::JointArray q = fallback_deg;
    for (int leg = 0; leg < robot::kLegs; ++leg) {
        const std::string L = std::to_string(leg + 1);
        const auto fx = cell(channels, "foot" + L + "_x", row),
                   fy = cell(channels, "foot" + L + "_y", row),
                   fz = cell(channels, "foot" + L + "_z", row);
        if (fx && fy && fz) {
            try {
                const robot::LegAngles a =
                    robot::inverseKinematics(robot, leg, Eigen::Vector3d(*fx, *fy, *fz));
                for (int j = 0; j < robot::kJointsPerLeg; ++j)
                    q[robot::jointIndex(leg, j)] = a[j] / kRadPerDeg;
            } catch (const robot::IkError&) {
                // A noisy foot just out of reach: keep the fallback angles of this leg.
            }
        }
        for (int j = 0; j < robot::kJointsPerLeg; ++j) {
            if (const auto v = cell(channels, "q" + L + "_" + std::to_string(j + 1), row))
                q[robot::jointIndex(leg, j)] = *v;
        }
    }
    return q;
}

} // namespace

Eigen::Matrix3d trunkRotation(double roll_deg, double pitch_deg, double yaw_deg) {
    return (Eigen::AngleAxisd(yaw_deg * kRadPerDeg, Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(pitch_deg * kRadPerDeg, Eigen::Vector3d::UnitX()) *
            Eigen::AngleAxisd(roll_deg * kRadPerDeg, Eigen::Vector3d::UnitY()))
        .toRotationMatrix();
}

PlaybackFrame posedFrame(const robot::RobotDescription& robot, const Eigen::Isometry3d& trunk,
                         const robot::JointArray& q_deg, double t_s) {
    PlaybackFrame frame;
    frame.t_s = t_s;
    frame.boxes.push_back(worldBox(trunk, robot.trunkSize_m, Eigen::Vector3d::Zero(),
                                   Eigen::Matrix3d::Identity(), -1, 0));
    const double lengths[3] = {robot.coxa.length_m, robot.femur.length_m, robot.tibia.length_m};
    const double masses[3] = {robot.coxa.mass_kg, robot.femur.mass_kg, robot.tibia.mass_kg};
    double mass = robot.trunkMass_kg;
    Eigen::Vector3d weighted = robot.trunkMass_kg * trunk.translation();
    for (int leg = 0; leg < robot::kLegs; ++leg) {
        robot::LegAngles a;
        for (int j = 0; j < robot::kJointsPerLeg; ++j)
            a[j] = q_deg[robot::jointIndex(leg, j)] * kRadPerDeg;
        const auto pts = robot::legPoints(robot, leg, a);
        const Eigen::Vector3d pitchAxis =
            robot::radialDirection(robot, leg, a[0]).cross(Eigen::Vector3d::UnitZ());
        for (int part = 0; part < 3; ++part) {
            const Eigen::Vector3d along = pts[part + 1] - pts[part];
            const sim::BodyBox box = worldBox(
                trunk, Eigen::Vector3d(lengths[part], robot.linkSection_m, robot.linkSection_m),
                0.5 * (pts[part] + pts[part + 1]), linkFrame(along, pitchAxis), leg, part);
            weighted += masses[part] * box.position_m;
            mass += masses[part];
            frame.boxes.push_back(box);
        }
        frame.foot_m[leg] = trunk * pts[3];
        frame.support[leg] = frame.foot_m[leg].z() < kSupportHeight_m;
    }
    frame.centreOfMass_m = weighted / mass;
    return frame;
}

Recording poseRecording(const robot::RobotDescription& robot, const std::vector<double>& t_s,
                        const std::map<std::string, std::vector<double>>& channels,
                        const PoseFallback& fallback, double period_s) {
    Recording rec;
    rec.period_s = period_s > 0 ? period_s : 0.02;
    if (t_s.empty())
        return rec;
    const robot::JointArray neutral{};
    const double t0 = t_s.front();
    const auto frames = static_cast<int>(std::floor((t_s.back() - t0) / rec.period_s)) + 1;
    size_t row = 0;
    for (int i = 0; i < frames; ++i) {
        const double t = t0 + i * rec.period_s;
        while (row + 1 < t_s.size() && t_s[row + 1] <= t + 1e-9)
            ++row;
        const robot::JointArray& base = row < fallback.q_deg.size() ? fallback.q_deg[row] : neutral;
        rec.frames.push_back(posedFrame(robot, trunkAt(channels, row, fallback.trunk),
                                        anglesAt(robot, channels, row, base), t - t0));
    }
    return rec;
}

} // namespace gs::render
