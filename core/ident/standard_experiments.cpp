#include "ident/standard_experiments.h"
#include "robot/leg_states.h"

#include <cmath>
#include <functional>

namespace gs::ident {

namespace {

constexpr double kSample_s = 0.01;
const char* kJointWord[3] = {"joint 1", "joint 2", "joint 3"};

std::vector<std::string> columnsFor(Setup setup, int footLeg) {
    std::vector<std::string> cols;
    for (int j = 0; j < robot::kJoints; ++j)
        cols.push_back(angleColumnName(j));
    if (setup == Setup::Stand) {
        for (const char* a : {"_x", "_y", "_z"})
            cols.push_back("foot" + std::to_string(footLeg + 1) + a);
    } else {
        for (const char* c : {"trunk_x", "trunk_y", "trunk_z", "trunk_roll", "trunk_pitch",
                              "trunk_yaw", "acc_x", "acc_y", "gyro_x", "gyro_y", "gyro_z"})
            cols.push_back(c);
    }
    return cols;
}

/// Rows every 10 ms for `duration_s`; references from `refsAt(controlStep)`. As in the
/// shared data, the last row (the end of the experiment) repeats the references in force.
ExperimentTable tableFor(double duration_s, double tp,
                         const std::function<robot::JointArray(int)>& refsAt) {
    ExperimentTable t;
    const int rows = static_cast<int>(std::lround(duration_s / kSample_s)) + 1;
    const int perStep = static_cast<int>(std::lround(tp / kSample_s));
    t.columns.push_back("t");
    for (int j = 0; j < robot::kJoints; ++j)
        t.columns.push_back(refColumnName(j));
    for (int i = 0; i < rows; ++i) {
        t.t_s.push_back(std::round(i * kSample_s * 1e6) / 1e6);
        const int step = std::min(i, rows - 2) / perStep;
        t.refs_deg.push_back(refsAt(step));
    }
    return t;
}

MeasurementPlan plan(std::string id, std::string title, Setup setup, Score score,
                     std::vector<std::string> channels, double weight, ExperimentTable table,
                     int footLeg = 0) {
    MeasurementPlan p;
    p.experiment.id = id;
    p.experiment.title = std::move(title);
    p.experiment.file = id + ".csv";
    p.experiment.setup = setup;
    p.experiment.score = score;
    p.experiment.channels = std::move(channels);
    p.experiment.weight = weight;
    p.experiment.table = std::move(table);
    p.measuredColumns = columnsFor(setup, footLeg);
    return p;
}

std::vector<std::string> footChannels(int leg) {
    const std::string L = std::to_string(leg + 1);
    return {"foot" + L + "_x", "foot" + L + "_y", "foot" + L + "_z"};
}

/// Single-joint steps of one leg on the stand (paper experiments 1-3 for leg 1).
std::vector<MeasurementPlan> jointSteps(int leg, double tp) {
    struct Step {
        int joint;
        double from, to;
        const char* text;
    };
    const Step steps[3] = {{0, 0, -45, "step 0 to -45 deg (relative)"},
                           {1, -21, 10, "step 24 to 55 deg absolute (-21 to +10 relative)"},
                           {2, 3, 117, "step -114 to 0 deg absolute (+3 to +117 relative)"}};
    std::vector<MeasurementPlan> out;
    for (const Step& s : steps) {
        const int idx = robot::jointIndex(leg, s.joint);
        auto refs = [&](int step) {
            robot::JointArray a{};
            a[idx] = step * tp < 0.5 - 1e-9 ? s.from : s.to;
            return a;
        };
        const std::string id =
            leg == 0 ? "exp" + std::to_string(s.joint + 1)
                     : "leg" + std::to_string(leg + 1) + "_j" + std::to_string(s.joint + 1);
        out.push_back(plan(id,
                           "leg " + std::to_string(leg + 1) + ", " + kJointWord[s.joint] + " " +
                               s.text + ", step at t = 0.5 s",
                           Setup::Stand, Score::Trajectory, footChannels(leg), 1.0,
                           tableFor(2.0, tp, refs), leg));
    }
    return out;
}

/// Tripod gaits: tripod A = legs 1, 3, 5 and B = legs 2, 4, 6 play their state sequences,
/// each state held `hold` control steps; right and left legs may use different step lengths.
robot::JointArray tripodRefs(const robot::LegStateTable& right, const robot::LegStateTable& left,
                             const std::vector<int>& a, const std::vector<int>& b, int hold,
                             int step) {
    const int k = (step / hold) % static_cast<int>(a.size());
    std::array<int, robot::kLegs> states{};
    for (int leg = 0; leg < robot::kLegs; ++leg)
        states[leg] = (leg % 2 == 0) ? a[k] : b[k];
    robot::JointArray refs{};
    for (int leg = 0; leg < robot::kLegs; ++leg) {
        const auto& t = leg < 3 ? right : left;
        for (int j = 0; j < 3; ++j)
            refs[robot::jointIndex(leg, j)] = t[leg][states[leg]][j];
    }
    return refs;
}

robot::LegStateTable tableWithStep(robot::RobotDescription r, double stepLength_m) {
    r.stepLength_m = stepLength_m;
    return robot::makeLegStateTable(r);
}

// exp4: trunk up 30 mm, down to 10 mm below neutral, back: every foot moved by leg IK.
MeasurementPlan trunkHeightPlan(const robot::RobotDescription& robot) {
    const double tp = robot.controlPeriod_s;
    auto trunkHeight = [&](double dz) {
        robot::JointArray a{};
        for (int leg = 0; leg < robot::kLegs; ++leg) {
            const Eigen::Vector3d foot = robot::footPosition(robot, leg, robot::LegAngles::Zero()) -
                                         Eigen::Vector3d(0, 0, dz);
            const robot::LegAngles q = robot::inverseKinematics(robot, leg, foot) * (180.0 / M_PI);
            for (int j = 0; j < 3; ++j)
                a[robot::jointIndex(leg, j)] = q[j];
        }
        return a;
    };
    const robot::JointArray up = trunkHeight(0.030), down = trunkHeight(-0.010), rest{};
    return plan("exp4",
                "trunk up 30 mm at t = 0.2 s, down to 10 mm below neutral at 1.1 s, back "
                "to neutral at 1.6 s (all feet moved by leg IK)",
                Setup::Floor, Score::Trajectory, {"trunk_x", "trunk_y", "trunk_z"}, 1.0,
                tableFor(2.0, tp, [&](int s) {
                    const double t = s * tp + 1e-9;
                    return t < 0.2 ? rest : t < 1.1 ? up : t < 1.6 ? down : rest;
                }));
}

// exp5-exp8: tripod gaits of 2-, 3-, 4- and 6-step cycles, scored by the end position.
std::vector<MeasurementPlan> tripodGaitPlans(const robot::RobotDescription& robot) {
    const double tp = robot.controlPeriod_s;
    const robot::LegStateTable table = robot::makeLegStateTable(robot);
    struct GaitDef {
        const char* id;
        const char* title;
        std::vector<int> a, b;
    };
    const GaitDef gaits[4] = {
        {"exp5", "gait: strict tripod, 2-step cycle, tripod A states [1,4], 3.2 s", {1, 4}, {4, 1}},
        {"exp6",
         "gait: tripod, 3-step cycle, tripod A [5,1,4], tripod B [4,5,1], 3.2 s",
         {5, 1, 4},
         {4, 5, 1}},
        {"exp7",
         "gait: tripod, 4-step cycle, tripod A states [5,1,2,4], 3.2 s",
         {5, 1, 2, 4},
         {2, 4, 5, 1}},
        {"exp8",
         "gait: tripod, 6-step cycle, tripod A states [0,1,2,3,4,5], 3.2 s",
         {0, 1, 2, 3, 4, 5},
         {3, 4, 5, 0, 1, 2}},
    };
    std::vector<MeasurementPlan> out;
    for (const GaitDef& g : gaits)
        out.push_back(plan(
            g.id, g.title, Setup::Floor, Score::EndPosition, {"trunk_x", "trunk_y"}, 6.0,
            tableFor(3.2, tp, [&](int s) { return tripodRefs(table, table, g.a, g.b, 1, s); })));
    return out;
}

// ver1 and ver2: the weight-0 verification gaits, unlike any gait the fit sees.
std::vector<MeasurementPlan> verificationPlans(const robot::RobotDescription& robot) {
    const double tp = robot.controlPeriod_s;
    std::vector<MeasurementPlan> out;
    // ver1: an irregular mix of 6-, 4-, 3- and 2-step tripod cycles, step length 70 mm.
    const robot::LegStateTable long70 = tableWithStep(robot, 0.070);
    const std::vector<int> mixA = {0, 1, 2, 3, 4, 5, 5, 1, 2, 4, 5, 1, 2, 4, 5, 1, 4, 5, 1, 4,
                                   1, 4, 1, 4, 1, 4, 0, 1, 2, 3, 4, 5, 5, 1, 2, 4, 5, 1, 2, 4};
    const std::vector<int> mixB = {3, 4, 5, 0, 1, 2, 2, 4, 5, 1, 2, 4, 5, 1, 4, 5, 1, 4, 5, 1,
                                   4, 1, 4, 1, 4, 1, 3, 4, 5, 0, 1, 2, 2, 4, 5, 1, 2, 4, 5, 1};
    out.push_back(plan("ver1",
                       "verification gait: irregular mix of 6-, 4-, 3- and 2-step tripod cycles, "
                       "step length 70 mm, 4.0 s",
                       Setup::Floor, Score::EndPosition, {"trunk_x", "trunk_y"}, 0.0,
                       tableFor(4.0, tp, [&](int s) {
                           const int k = std::min(s, static_cast<int>(mixA.size()) - 1);
                           return tripodRefs(long70, long70, {mixA[k]}, {mixB[k]}, 1, 0);
                       })));
    // ver2: a turning 4-step tripod, states held 0.2 s, step length 60 mm right, 30 mm left.
    const robot::LegStateTable right60 = tableWithStep(robot, 0.060);
    const robot::LegStateTable left30 = tableWithStep(robot, 0.030);
    out.push_back(plan("ver2",
                       "verification gait: turning 4-step tripod, states held 0.2 s, step length "
                       "60 mm right / 30 mm left, 4.0 s",
                       Setup::Floor, Score::EndPosition, {"trunk_x", "trunk_y"}, 0.0,
                       tableFor(4.0, tp, [&](int s) {
                           return tripodRefs(right60, left30, {5, 1, 2, 4}, {2, 4, 5, 1}, 2, s);
                       })));
    return out;
}

} // namespace

std::vector<MeasurementPlan> standardExperiments(const robot::RobotDescription& robot) {
    const double tp = robot.controlPeriod_s;
    std::vector<MeasurementPlan> out = jointSteps(0, tp);
    out.push_back(trunkHeightPlan(robot));
    for (auto& p : tripodGaitPlans(robot))
        out.push_back(std::move(p));
    for (auto& p : verificationPlans(robot))
        out.push_back(std::move(p));
    for (int leg = 1; leg < robot::kLegs; ++leg)
        for (auto& p : jointSteps(leg, tp))
            out.push_back(std::move(p));
    return out;
}

std::vector<MeasurementPlan> paperExperiments(const robot::RobotDescription& robot) {
    std::vector<MeasurementPlan> all = standardExperiments(robot);
    all.resize(8);
    return all;
}

} // namespace gs::ident
