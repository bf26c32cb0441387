#pragma once
// The pendulum bench (docs/bench-setup.md): one servo turning an arm with a point mass at its
// end, angle 0 = hanging down. A bench robot file (format "gaitstudio-bench-robot",
// resources/robots/sts3215-bench.json) holds the pendulum, the servo model (the DC motor of
// sim/servo/dc_motor.h or the paper's velocity servo) and the servo's effects: the friction
// terms of sim/effects/servo_friction.h (bam's M1-M6 are sets of them).
#include "common/json_util.h"
#include "sim/effects/effect.h"
#include "sim/effects/effect_settings.h"
#include "sim/servo/dc_motor.h"

#include <string>
#include <vector>

namespace gs::sim {

/// An arm of the bench: a uniform bar from the axis to the point mass.
struct BenchArm {
    double length_m = 0.1;
    double mass_kg = 0.036;
};

struct BenchRobot {
    std::string id = "sts3215-bench";
    std::string name;
    std::vector<BenchArm> arms;      // an experiment uses the arm of its length
    double massRadius_m = 0.0692;    // the point mass is stacked discs: own inertia m r^2 / 2
    double outputInertia_kgm2 = 0.0; // the servo's output (horn, shaft) about the axis
    double gravity_m_s2 = 9.80665;
    int substeps = 1; // ODE steps per sample interval
};

/// Which supply voltage drives the motor: the log's nominal `vin` (bam's choice; the data
/// authors' published values are fitted with it) or the measured column servo_volts.
enum class BenchSupply { Nominal, Measured };

/// The servo law: the DC motor of sim/servo/dc_motor.h, or the paper's velocity servo (eq. 1:
/// w = k (goal - q) clamped at w_max, driven by a motor of limited torque).
enum class BenchServo { DcMotor, Velocity };
struct VelocityServoParams {
    double gain_per_s = 8.0;
    double omegaMax_rad_s = 4.0;
    double torqueLimit_nm = 0.9;
};

/// Every effect off but Coulomb + viscous friction at its defaults.
EffectSet defaultBenchEffects();

struct BenchModel {
    std::string name = "bench";
    std::string sourceFile;
    BenchRobot robot;
    BenchServo servoLaw = BenchServo::DcMotor;
    servo::DcMotorParams motor;        // servoLaw DcMotor
    VelocityServoParams velocityServo; // servoLaw Velocity
    BenchSupply supply = BenchSupply::Nominal;
    double qOffset_rad = 0.0; // encoder zero minus hanging-down: the pendulum is at q + offset
    /// Delay between the recorded goal / torque enable and the servo acting on them (the bus
    /// and the firmware's control period) [s]; 0 = none.
    double commandDelay_s = 0.0;
    /// The firmware moves its internal goal towards the commanded one at most this fast
    /// [rad/s]; 0 = no limit (the goal steps as commanded).
    double goalRateLimit_rad_s = 0.0;
    /// The servo's dead band [rad]: no drive while |goal - q| is below it, the error beyond
    /// it drives (the firmware's insensitive zone); 0 = none.
    double deadband_rad = 0.0;
    /// The effects of the model (the registry's; a bench carries only its bench effects,
    /// Setups::Bench): by default Coulomb + viscous friction (bam's M1) at its defaults.
    EffectSet effects = defaultBenchEffects();
};

/// The registry's effects that a bench model carries (Setups::Bench), in registry order.
std::vector<const Effect*> benchEffects();
/// The enabled ones of a model, in registry order.
std::vector<const Effect*> enabledBenchEffects(const BenchModel& model);
/// An effect's settings in the model (throws gs::InputError for a name that is no bench
/// effect).
EffectSettings& benchEffectSettings(BenchModel& model, const std::string& effect);
/// The names of the enabled effects, "+"-joined ("coulomb_viscous+stribeck"), and bam's name
/// for the set ("m1".."m6", or "custom").
std::string benchEffectList(const BenchModel& model);
std::string bamFrictionName(const BenchModel& model);

/// The rigid load about the axis for one experiment's mass and arm length (arm matched to
/// within 1 mm; throws gs::InputError naming the file and the lengths it has otherwise).
struct PendulumLoad {
    double mass_kg = 0;          // point mass + arm
    double com_m = 0;            // axis to the centre of mass
    double inertia_kgm2 = 0;     // about the axis: m (l^2 + r^2/2) + m_arm l^2 / 3 + output
    double gravityMoment_nm = 0; // g (m l + m_arm l / 2): gravity torque = -this x sin(q)
};
PendulumLoad pendulumLoad(const BenchModel& model, double mass_kg, double length_m);

BenchModel loadBenchModel(const std::string& path);
/// The file's `effects` object (bench effects only) or bam's `friction` object (the model
/// "m1".."m6" and its parameters by bam's names) into the model's effects.
void readBenchEffects(const JsonReader& root, BenchModel& model);
BenchModel parseBenchModel(const std::string& jsonText, const std::string& sourceName);
std::string benchModelToJson(const BenchModel& model);
/// The bundled bench (resources/robots/sts3215-bench.json).
BenchModel loadDefaultBenchModel();

} // namespace gs::sim
