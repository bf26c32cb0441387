#pragma once
// One physical effect of the simulation model beyond the base servo of paper eq. 1 and the
// rigid floor: what it is, its parameters, its model-file JSON, the hooks by which it acts in
// the simulation, and how a diagnosis fits it. Each effect is one file pair in this folder;
// registry.cpp lists them. How to add one: docs/adding-an-effect.md.
#include "common/json_util.h"
#include "robot/robot.h"
#include "sim/effects/effect_settings.h"
#include "sim/sensors.h"

#include <Eigen/Core>
#include <memory>
#include <ode/ode.h>
#include <string>
#include <vector>

namespace gs::sim {

/// One parameter: its key in the effect's JSON object ("width_deg"; its full name is
/// "<effect>.<key>"), unit, meaning, physical bounds and default. plainMin/plainMax: a range
/// in which the effect is plain to see in the standard experiments (a test that hides the
/// effect in synthetic data draws from it); both 0 = the default only.
struct ParameterSpec {
    std::string key;
    std::string unit;
    std::string meaning;
    double min = 0, max = 0, defaultValue = 0;
    double plainMin = 0, plainMax = 0;
};

/// Which joints an effect sits on: none (it acts on the whole robot), one ("joint":
/// "leg2_femur"), or a list ("joints": [...], absent or empty = all 18).
enum class JointSelector { None, One, List };

/// Which setups' experiments see the effect (and so fit it). Bench: an effect of the servo
/// bench's model only (sim/bench_model.h, the friction family of servo_friction.h); the
/// robot's model and its diagnosis do not carry it.
enum class Setups { Stand, Floor, Both, Bench };

/// In which measure a diagnosis fits and judges the effect: paper eq. 8 on the scored
/// channels; every measured channel unless the diagnosis asks for the scored ones
/// (DiagnoseOptions::allChannels); every measured channel always.
enum class Channels { Scored, AllByDefault, All };

/// How a diagnosis picks the joint of a one-joint effect from the base model's residuals:
/// the largest mean residual of a measured angle (an offset), or, for a joint short of torque,
/// the residuals of floor experiments' angles while the model loads a joint name the suspects
/// and the data choose among them: the suspect where the effect at its start values fits best.
enum class JointPick { None, LargestMeanResidual, LargestLoadedResidual };

/// Which evidence the diagnosis names first when the effect wins: where the worst windows
/// lie, how many of them reverse a joint's velocity, how many have a joint at its torque
/// limit, or the picked joint's own angle channel.
enum class Evidence { Activity, Reversals, Saturation, OwnAngle };

/// How a diagnosis fits the effect's parameters: a start grid and Levenberg-Marquardt, or the
/// grid and a compass search (then each parameter's profile) where the error is rough at the
/// scale of LM's probes. A torque limit is crossed or not in each control step: its error has a
/// clear minimum at the scale of 0.01 N m and jumps by percents between probes 0.001 N m apart,
/// so that LM's first steps are rejected and it stops beside its start.
enum class FitSearch { Refine, Compass };

/// What a diagnosis needs to know about an effect.
struct DiagnosisHints {
    Setups setups = Setups::Stand;
    Channels channels = Channels::Scored;
    /// It changes what is measured only, not the motion: fitted without the servo, judged on
    /// its joint's own angle channel.
    bool measurementOnly = false;
    JointPick jointPick = JointPick::None;
    /// Base parameters fitted together with it in the all-channel measure ("trunk_mass").
    std::vector<std::string> fittedWithAllChannels;
    Evidence evidence = Evidence::Activity;
    FitSearch search = FitSearch::Refine;
};

/// The hints of an effect that acts on the floor only: judged on every channel by default,
/// named by where the worst windows lie; `fittedWith`: base parameters fitted together with it.
DiagnosisHints floorOnlyHints(std::vector<std::string> fittedWith = {});

struct EffectDescription {
    std::string name;     // "backlash": the key in the model file
    std::string physics;  // one sentence; the diagnosis explanation starts with it
    std::string evidence; // which experiments can see it
    std::vector<ParameterSpec> parameters;
    JointSelector joints = JointSelector::None;
    int defaultJoint = -1; // JointSelector::One
    /// Model-file version 1 lists the first nine effects even when off; an effect added later
    /// is written only when enabled, so that older models keep their text and modelKey().
    bool writtenWhenOff = false;
    DiagnosisHints diagnosis;
};

/// Start points of a diagnosis fit: values of the effect's first parameters (then of the
/// parameters in fittedWithAllChannels); the rest start at their defaults.
using StartGrid = std::vector<std::vector<double>>;

/// A body an effect adds to the robot, fixed to the trunk (drawn and counted in the centre of
/// mass as a BodyBox of part 3).
struct ExtraBody {
    dBodyID body = nullptr;
    Eigen::Vector3d size_m;
    double mass_kg = 0;
};

/// What an effect's hooks may use while the world is built.
struct BuildContext {
    dWorldID world;
    dBodyID trunk;
    Eigen::Vector3d origin; // the trunk's start position
    double h;               // the step
    /// Makes a box body (it is saved and restored with the others) and records it as an
    /// extra body of the robot.
    std::function<dBodyID(const Eigen::Vector3d& size, double mass_kg, const Eigen::Vector3d& pos)>
        addBody;
};

/// What a servo friction effect (OnFriction, the bench's servo) sees and adds to: the motor's
/// and the external (gravity) torque at the joint, its speed, the Stribeck factor s(w) that
/// the Stribeck effect sets for the effects after it in registry order (0 without it), and
/// the friction budget: the largest torque friction opposes the motion with is
/// coulomb_nm + viscous_nms_per_rad |w| (sim/servo/friction.h applies it, stick or slip).
struct FrictionContext {
    double motorTorque_nm = 0, externalTorque_nm = 0, omega_rad_s = 0;
    double stribeck = 0;
    double coulomb_nm = 0, viscous_nms_per_rad = 0;
};

/// The hooks of one effect in one simulator, made when the world is built. Each overrides
/// the hooks it needs and names them in hooks(); the simulator calls only those (resolved
/// once at build time: no look-ups per step). Called in registry order.
class EffectRuntime {
public:
    enum Hook : unsigned {
        OnBuild = 1u << 0,    // build(): add bodies
        OnCommand = 1u << 1,  // command(): the references the servo acts on
        OnServo = 1u << 2,    // servoSpeed(): eq. 1's commanded speed from the angle error
        OnDrive = 1u << 3,    // drives()/drive()/...: takes over a joint's drive
        OnTorque = 1u << 4,   // addTorques(): extra joint torques before each step
        OnContact = 1u << 5,  // contact(): surface of a floor contact
        OnSensors = 1u << 6,  // sense(): what the sensors read
        OnFriction = 1u << 7, // friction(): the servo's friction budget (bench)
        OnGear = 1u << 8,     // gearHalfBand_rad()/gearEngages(): lost motion (bench)
    };
    virtual ~EffectRuntime() = default;
    virtual unsigned hooks() const = 0;

    virtual void build(BuildContext&) {}
    /// The clock starts (after settling and on every reset): `refs` are the settling pose.
    virtual void reset(const robot::JointArray& /*refs*/) {}
    virtual const robot::JointArray& command(const robot::JointArray& refs) { return refs; }
    virtual double servoSpeed(double /*err_rad*/, double omega) const { return omega; }

    /// OnDrive: whether it drives this joint's hinge (one effect per joint).
    virtual bool drives(int /*joint*/) const { return false; }
    /// The motor-side angle the servo loop acts on.
    virtual double motorAngle(int /*joint*/, dJointID hinge) const {
        return dJointGetHingeAngle(hinge);
    }
    /// Sets the hinge's motor for the coming step, the servo commanding `omega`.
    virtual void drive(int /*joint*/, dJointID /*hinge*/, double /*omega*/,
                       double /*torqueLimit_nm*/) {}
    /// After each step, with the link angle and motor torque just read.
    virtual void afterStep(int /*joint*/, double /*q_rad*/, double /*torque_nm*/) {}
    /// The settled state (snapshot) and back to it (restore).
    virtual void snapshot() {}
    virtual void restore() {}

    /// OnTorque: `hinges` holds each joint's hinge, null for joints not built.
    virtual void addTorques(const std::array<dJointID, robot::kJoints>& /*hinges*/) const {}
    /// OnTorque effects that are joint friction: their Coulomb torque and viscous coefficient,
    /// for an engine that models joint friction itself (the MuJoCo engine); false otherwise.
    virtual bool jointFriction(double& /*coulomb_nm*/, double& /*viscous_nms*/) const {
        return false;
    }
    virtual void contact(dContact& /*c*/, bool /*foot*/) const {}
    virtual void sense(SensorFrame& /*s*/) const {}
    virtual void friction(FrictionContext& /*c*/) const {}
    /// OnGear (the bench's DC-motor servo; sim/bench_simulator.h keeps the motor side's angle
    /// and speed): half the width of the gear's lost-motion band [rad].
    virtual double gearHalfBand_rad() const { return 0; }
    /// OnGear: while the load is free inside the band, the face it engages now from the gap
    /// (load angle - motor-side angle) and the relative speed (load - motor side): +1 the
    /// face at +half band, -1 the one at -half band, 0 still free.
    virtual int gearEngages(double /*gap_rad*/, double /*relative_rad_s*/) const { return 0; }
};

class Effect {
public:
    explicit Effect(EffectDescription description) : d_(std::move(description)) {}
    virtual ~Effect() = default;
    Effect(const Effect&) = delete;
    Effect& operator=(const Effect&) = delete;

    const EffectDescription& description() const { return d_; }
    const std::string& name() const { return d_.name; }

    /// Its settings with the defaults (off).
    EffectSettings defaults() const;

    /// Reads the effect's JSON object (present in the file: "enabled" defaults to true).
    /// The default reads the parameters (range-checked) and the joint selector.
    virtual void readJson(const JsonReader& e, EffectSettings& s) const;
    virtual Json toJson(const EffectSettings& s) const;

    /// The torque limit of a joint's servo with this effect enabled (default: unchanged).
    virtual double torqueLimit_nm(const EffectSettings& /*s*/, int /*joint*/, double limit) const {
        return limit;
    }
    /// The hooks of this effect in one simulator (null: none).
    virtual std::unique_ptr<EffectRuntime> instantiate(const EffectSettings& /*s*/,
                                                       double /*h*/) const {
        return nullptr;
    }
    /// Start points of a diagnosis fit, in the all-channel measure or the scored one.
    virtual StartGrid startGrid(bool /*allChannels*/) const { return {}; }

    /// Whether a bench model (sim/bench_model.h) carries it: the Setups::Bench effects, and an
    /// effect of the robot that has a bench form too (backlash).
    virtual bool onBench() const { return d_.diagnosis.setups == Setups::Bench; }
    /// Its hooks in the bench simulator (sim/bench_simulator.h): by default the same runtime
    /// as in the robot's simulator.
    virtual std::unique_ptr<EffectRuntime> instantiateBench(const EffectSettings& s) const {
        return instantiate(s, 0.0);
    }

private:
    EffectDescription d_;
};

/// Whether `joint` is in a joint list (empty = all).
bool jointListed(const std::vector<int>& joints, int joint);

} // namespace gs::sim
