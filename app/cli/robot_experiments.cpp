#include "robot_experiments.h"

#include "common/error.h"
#include "robot/kinematics.h"
#include "robot/leg_states.h"

#include <algorithm>
#include <cmath>
#include <string_view>

namespace gs::cli {

namespace {

constexpr int kStandSteps = 20;  // 2.0 s
constexpr int kGaitSteps = 32;   // 3.2 s
constexpr int kVerifySteps = 40; // 4.0 s
constexpr double kRadToDeg = 180.0 / M_PI;

std::vector<std::string> jointColumns() {
    std::vector<std::string> out;
    for (int leg = 1; leg <= robot::kLegs; ++leg)
        for (int j = 1; j <= robot::kJointsPerLeg; ++j)
            out.push_back("q" + std::to_string(leg) + "_" + std::to_string(j));
    return out;
}

std::vector<std::string> footColumns(int leg1) {
    const std::string f = "foot" + std::to_string(leg1);
    return {f + "_x", f + "_y", f + "_z"};
}

std::vector<std::string> floorColumns() {
    std::vector<std::string> out = jointColumns();
    for (const char* c : {"trunk_x", "trunk_y", "trunk_z", "trunk_roll", "trunk_pitch", "trunk_yaw",
                          "acc_x", "acc_y", "gyro_x", "gyro_y", "gyro_z"})
        out.push_back(c);
    return out;
}

PlannedExperiment base(const std::string& id, const std::string& title, ident::Setup setup,
                       ident::Score score, std::vector<std::string> channels, double weight) {
    PlannedExperiment p;
    p.entry.id = id;
    p.entry.title = title;
    p.entry.file = id + ".csv";
    p.entry.setup = setup;
    p.entry.score = score;
    p.entry.channels = std::move(channels);
    p.entry.weight = weight;
    return p;
}

/// Leg `leg1` (1..6), joint `joint1` (1..3) stepped at t = 0.5 s, on the stand.
PlannedExperiment jointStep(const std::string& id, int leg1, int joint1) {
    static const char* const kTitles[3] = {
        "joint 1 step 0 to -45 deg (relative), step at t = 0.5 s",
        "joint 2 step 24 to 55 deg absolute (-21 to +10 relative), step at t = 0.5 s",
        "joint 3 step -114 to 0 deg absolute (+3 to +117 relative), step at t = 0.5 s"};
    static const double kFrom[3] = {0.0, -21.0, 3.0};
    static const double kTo[3] = {-45.0, 10.0, 117.0};
    PlannedExperiment p =
        base(id, "leg " + std::to_string(leg1) + ", " + kTitles[joint1 - 1], ident::Setup::Stand,
             ident::Score::Trajectory, footColumns(leg1), 1.0);
    p.measuredColumns = jointColumns();
    for (const auto& c : footColumns(leg1))
        p.measuredColumns.push_back(c);
    const int joint = robot::jointIndex(leg1 - 1, joint1 - 1);
    for (int k = 0; k < kStandSteps; ++k) {
        robot::JointArray refs{};
        refs[joint] = k < 5 ? kFrom[joint1 - 1] : kTo[joint1 - 1];
        p.steps_deg.push_back(refs);
    }
    p.duration_s = kStandSteps * 0.1;
    return p;
}

/// The references that raise the trunk by `trunkUp_m`: every foot moved down by that much from
/// its neutral point, by leg IK.
robot::JointArray trunkHeight(const robot::RobotDescription& robot, double trunkUp_m) {
    robot::JointArray refs{};
    for (int leg = 0; leg < robot::kLegs; ++leg) {
        const Eigen::Vector3d neutral = robot::footPosition(robot, leg, robot::LegAngles::Zero());
        const robot::LegAngles a =
            robot::inverseKinematics(robot, leg, neutral - Eigen::Vector3d(0, 0, trunkUp_m));
        for (int j = 0; j < robot::kJointsPerLeg; ++j)
            refs[robot::jointIndex(leg, j)] = a[j] * kRadToDeg;
    }
    return refs;
}

PlannedExperiment trunkUpDown(const robot::RobotDescription& robot) {
    PlannedExperiment p =
        base("exp4",
             "trunk up 30 mm at t = 0.2 s, down to 10 mm below neutral at 1.1 s, "
             "back to neutral at 1.6 s (all feet moved by leg IK)",
             ident::Setup::Floor, ident::Score::Trajectory, {"trunk_x", "trunk_y", "trunk_z"}, 1.0);
    p.measuredColumns = floorColumns();
    const robot::JointArray up = trunkHeight(robot, 0.030);
    const robot::JointArray down = trunkHeight(robot, -0.010);
    for (int k = 0; k < kStandSteps; ++k)
        p.steps_deg.push_back(k < 2     ? robot::JointArray{}
                              : k <= 10 ? up
                              : k <= 15 ? down
                                        : robot::JointArray{});
    p.duration_s = kStandSteps * 0.1;
    return p;
}

/// A tripod gait: legs 1, 3, 5 play `tripodA` (one state per control step, repeated), legs
/// 2, 4, 6 play `tripodB`, or the 180-degree shift of A when B is empty (a strict tripod).
/// Right legs use step length `right_m`, left legs `left_m`.
PlannedExperiment tripod(const std::string& id, const std::string& title, double weight,
                         const std::vector<int>& tripodA, const std::vector<int>& tripodB,
                         int steps, const robot::RobotDescription& robot, double right_m,
                         double left_m) {
    PlannedExperiment p = base(id, title, ident::Setup::Floor, ident::Score::EndPosition,
                               {"trunk_x", "trunk_y"}, weight);
    p.measuredColumns = floorColumns();
    robot::RobotDescription r = robot;
    r.stepLength_m = right_m;
    const robot::LegStateTable right = robot::makeLegStateTable(r);
    r.stepLength_m = left_m;
    const robot::LegStateTable left = robot::makeLegStateTable(r);
    for (int k = 0; k < steps; ++k) {
        const int a = tripodA[static_cast<size_t>(k) % tripodA.size()];
        const int b = tripodB.empty() ? robot::phaseShift(a)
                                      : tripodB[static_cast<size_t>(k) % tripodB.size()];
        robot::JointArray refs{};
        for (int leg = 0; leg < robot::kLegs; ++leg) {
            const int state = leg % 2 == 0 ? a : b;
            const Eigen::Vector3d& v = (leg < 3 ? right : left)[leg][state];
            for (int j = 0; j < robot::kJointsPerLeg; ++j)
                refs[robot::jointIndex(leg, j)] = v[j];
        }
        p.steps_deg.push_back(refs);
    }
    p.duration_s = steps * 0.1;
    return p;
}

std::vector<int> statesOf(std::string_view digits) {
    std::vector<int> out;
    for (char c : digits)
        out.push_back(c - '0');
    return out;
}

} // namespace

std::vector<PlannedExperiment> paperExperiments(const robot::RobotDescription& robot) {
    const double ls = robot.stepLength_m;
    std::vector<PlannedExperiment> plan;
    plan.push_back(jointStep("exp1", 1, 1));
    plan.push_back(jointStep("exp2", 1, 2));
    plan.push_back(jointStep("exp3", 1, 3));
    plan.push_back(trunkUpDown(robot));
    plan.push_back(tripod("exp5", "gait: strict tripod, 2-step cycle, tripod A states [1,4], 3.2 s",
                          6, {1, 4}, {}, kGaitSteps, robot, ls, ls));
    plan.push_back(tripod("exp6",
                          "gait: tripod, 3-step cycle, tripod A [5,1,4], tripod B [4,5,1], 3.2 s",
                          6, {5, 1, 4}, {4, 5, 1}, kGaitSteps, robot, ls, ls));
    plan.push_back(tripod("exp7", "gait: tripod, 4-step cycle, tripod A states [5,1,2,4], 3.2 s", 6,
                          {5, 1, 2, 4}, {}, kGaitSteps, robot, ls, ls));
    plan.push_back(tripod("exp8",
                          "gait: tripod, 6-step cycle, tripod A states [0,1,2,3,4,5], 3.2 s", 6,
                          {0, 1, 2, 3, 4, 5}, {}, kGaitSteps, robot, ls, ls));
    // 6-, 4-, 3- and 2-step tripod cycles in an irregular order; tripod B is A's 180-degree
    // shift except in the 3-step cycles, which pair as in exp6 ([5,1,4] with [4,5,1]).
    plan.push_back(tripod(
        "ver1",
        "verification gait: irregular mix of 6-, 4-, 3- and 2-step tripod cycles, "
        "step length 70 mm, 4.0 s",
        0, statesOf("0123455124512451451414141401234551245124"),
        statesOf("3450122451245145145141414134501224512451"), kVerifySteps, robot, 0.070, 0.070));
    plan.push_back(
        tripod("ver2",
               "verification gait: turning 4-step tripod, states held 0.2 s, step length "
               "60 mm right / 30 mm left, 4.0 s",
               0, {5, 5, 1, 1, 2, 2, 4, 4}, {}, kVerifySteps, robot, 0.060, 0.030));
    for (int leg = 2; leg <= robot::kLegs; ++leg)
        for (int j = 1; j <= robot::kJointsPerLeg; ++j)
            plan.push_back(
                jointStep("leg" + std::to_string(leg) + "_j" + std::to_string(j), leg, j));
    return plan;
}

std::vector<PlannedExperiment> experimentPlan(const std::string& name,
                                              const robot::RobotDescription& robot,
                                              const std::vector<std::string>& only) {
    if (name != "paper")
        throwInputError("", "--experiments", "unknown experiment plan; known: paper", name);
    std::vector<PlannedExperiment> plan = paperExperiments(robot);
    if (only.empty())
        return plan;
    for (const std::string& id : only)
        if (std::none_of(plan.begin(), plan.end(), [&](const auto& p) { return p.entry.id == id; }))
            throwInputError("", "--only", "no experiment of that id in the plan \"" + name + "\"",
                            id);
    std::erase_if(plan, [&](const PlannedExperiment& p) {
        return std::find(only.begin(), only.end(), p.entry.id) == only.end();
    });
    return plan;
}

} // namespace gs::cli
