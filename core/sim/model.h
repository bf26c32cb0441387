#pragma once
// A simulation model: the robot, the six identifiable base parameters (paper, section 6.2),
// the physical effects beyond the base servo model, and the solver settings. A value; the
// simulator never changes it. Model files: docs/model-format.md.
#include "robot/robot.h"
#include "sim/effects/effect_settings.h"
#include "sim/servo/joint_servo.h"

#include <optional>
#include <string>
#include <vector>

namespace gs::sim {

/// The paper's six identifiable parameters.
struct BaseParameters {
    double trunkMass_kg = 1.010;
    double coxaMass_kg = 0.040;
    double femurMass_kg = 0.080;
    double tibiaMass_kg = 0.070;
    double servoGain_per_s = 8.0; // k
    double omegaMax_rad_s = 4.0;  // ω_max
};

enum class Stepper { Exact, Quick };

/// How ODE integrates. The default (exact `dWorldStep`, 1 ms) is what the reference data sets
/// were made with and is bit-reproducible in any number of threads.
struct SolverSettings {
    Stepper stepper = Stepper::Exact;
    int quickIterations = 20;
    double step_s = 0.0; // 0 = the robot's sim_step_s
    double erp = 0.2;
    double cfm = 1e-9;
};

/// Which servo law drives each joint: the paper's velocity servo (eq. 1, an ODE angular motor
/// with fmax = the torque limit; the default) or, on the listed joints, a DC-motor servo
/// (sim/servo/joint_servo.h; model file key `servo`, docs/model-format.md).
struct JointServos {
    bool dcMotor = false; // false: the paper's servo on every joint
    servo::DcJointServo dc;
    std::vector<int> joints; // the DC servo's joints, empty = all 18

    bool isDc(int joint) const;
};

/// The physics engine that simulates the model (sim/engine.h). ODE is the paper's and the
/// default; MuJoCo is optional (built when CMake finds it).
enum class Engine { Ode, Mujoco };
/// "ode", "mujoco".
std::string engineName(Engine engine);
/// "ode" or "mujoco" → the engine; throws InputError naming `where` otherwise.
Engine parseEngine(const std::string& name, const std::string& where);

struct SimModel {
    robot::RobotDescription robot;
    BaseParameters base;
    JointServos servos;
    EffectSet effects; // one entry per effect of core/sim/effects/registry.h
    SolverSettings solver;
    Engine engine = Engine::Ode; // in the model file and modelKey() only when not ODE
    std::string name = "default";
    std::string sourceFile;

    double step_s() const { return solver.step_s > 0 ? solver.step_s : robot.simStep_s; }
};

/// The default model: the bundled Ragno with the spec's defaults, no effects.
SimModel defaultModel();
SimModel modelForRobot(const robot::RobotDescription& robot);

/// Model files. The robot is either embedded or referenced ("robot": "ragno-v1" or a path).
SimModel loadModel(const std::string& path);
SimModel parseModel(const std::string& jsonText, const std::string& sourceName);
std::string modelToJson(const SimModel& model);
void saveModel(const SimModel& model, const std::string& path);

/// A stable hash of everything that changes simulation results (cache keys, checkpoints).
std::string modelKey(const SimModel& model);

/// Joint names "leg2_femur" ⇄ index 4.
std::string jointName(int jointIndex);
std::optional<int> parseJointName(const std::string& name);

} // namespace gs::sim
