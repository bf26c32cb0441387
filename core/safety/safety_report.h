#pragma once
// The outcome of a gait safety check: findings, each naming the check, where (leg, joint,
// control step, time), the value against its limit and a sentence for people. A gait passes
// when no finding is an error; warnings are shown but do not stop the robot.
#include "common/json_util.h"

#include <limits>
#include <string>
#include <vector>

namespace gs::safety {

enum class Severity { Info, Warning, Error };
const char* severityName(Severity severity); // "info", "warning", "error"

/// Check names as they appear in findings and JSON.
namespace checks {
inline constexpr const char* kJointRange = "joint_range";
inline constexpr const char* kJointSpeed = "joint_speed";
inline constexpr const char* kStaticStability = "static_stability";
inline constexpr const char* kTorque = "torque";
inline constexpr const char* kSelfCollision = "self_collision";
inline constexpr const char* kFall = "fall";
inline constexpr const char* kSupport = "support";
inline constexpr const char* kSimulation = "simulation";
} // namespace checks

struct Finding {
    Severity severity = Severity::Error;
    std::string check;
    int leg = -1;   // 0..5 (spec legs 1..6), -1: the whole robot
    int joint = -1; // joint index leg*3 + j, -1: not one joint
    int step = -1;  // control step (Tp each), -1: not one step
    double time_s = std::numeric_limits<double>::quiet_NaN();
    double value = std::numeric_limits<double>::quiet_NaN();
    double limit = std::numeric_limits<double>::quiet_NaN();
    std::string unit;
    std::string message;
};

struct SafetyReport {
    std::string gaitName;
    std::string modelName;
    double duration_s = 0;
    int controlSteps = 0;
    // Summary figures over the whole run.
    double minStabilityMargin_m = std::numeric_limits<double>::quiet_NaN();
    double maxJointSpeed_deg_s = 0;
    double maxTorque_nm = 0;
    bool cancelled = false;
    std::vector<Finding> findings;

    bool passes() const;
    std::vector<Finding> errors() const;
    std::vector<Finding> warnings() const;
};

Json findingToJson(const Finding& finding);
Json reportToJson(const SafetyReport& report);
/// One line per finding, errors first: "ERROR joint_speed leg 2 femur, step 5: ...".
std::string findingLine(const Finding& finding);
/// A heading ("safe" / "NOT safe") and the findings, for terminals and dialogs.
std::string reportText(const SafetyReport& report);

} // namespace gs::safety
