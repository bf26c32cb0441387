#pragma once
// The pendulum bench in ODE: a world with one fixed base and one hinge (the servo's output
// axis, along x) carrying the pendulum; gravity along -z, angle 0 = hanging down. Each step
// applies the servo's torque and the friction torque of the model's friction effects
// (sim/effects/servo_friction.h, applied by sim/servo/friction.h) to the hinge, ODE
// integrates the rigid body with gravity. With a gear effect (OnGear: backlash) and the DC
// motor, the motor side (armature, gearbox friction) has an angle and speed of its own: while
// the pendulum is inside the band it swings alone and the motor turns its armature alone; a
// face engages with an inelastic impact (momentum kept) and lets go when it would have to
// pull the pendulum.
#include "sim/bench_model.h"

#include <memory>
#include <vector>

namespace gs::sim {

struct BenchStepInput {
    double goal_rad = 0; // goal position (encoder frame)
    bool torqueEnabled = true;
    double kp = 0; // the servo's P-gain register
    double supply_v = 12.0;
};

class BenchSimulator {
public:
    /// One experiment's pendulum (mass and arm length pick the load); throws gs::InputError
    /// for a length the bench has no arm for.
    BenchSimulator(const BenchModel& model, double mass_kg, double length_m);
    ~BenchSimulator();
    BenchSimulator(const BenchSimulator&) = delete;
    BenchSimulator& operator=(const BenchSimulator&) = delete;

    /// Puts the pendulum at the encoder angle q (rad) with speed qdot (rad/s).
    void reset(double q_rad, double qdot_rad_s);
    /// Advances by dt (in the model's substeps), holding the input.
    void step(const BenchStepInput& input, double dt_s);

    double angle_rad() const; // encoder angle: the pendulum's angle minus the model's q offset
    double rate_rad_s() const;
    double lastMotorTorque_nm() const { return motorTorque_; }
    double lastFrictionTorque_nm() const { return frictionTorque_; }
    const PendulumLoad& load() const { return load_; }
    /// The angle's moment of inertia the integration uses (load + armature).
    double totalInertia_kgm2() const { return inertia_; }
    bool blewUp() const { return blewUp_; }
    /// The gear's state (a gear effect only): the motor side's angle (encoder frame) and the
    /// engaged face (+1, -1; 0 free inside the band).
    double motorSideAngle_rad() const { return motor_rad_; }
    int gearContact() const { return contact_; }

private:
    struct Ode;
    double gravityTorque_nm() const;
    void setRate(double w_rad_s);
    double gearboxFriction_nm(double tm, double te, double w, double inertia, double h) const;
    void gearStep(const BenchStepInput& input, double h);
    bool engagedGearStep(double h, double tm, double te);
    void freeGearStep(double h, double tm);
    BenchModel model_;
    PendulumLoad load_;
    double inertia_ = 0;
    double motorTorque_ = 0, frictionTorque_ = 0;
    bool blewUp_ = false;
    std::vector<std::unique_ptr<EffectRuntime>> friction_; // the OnFriction hooks, in order
    std::unique_ptr<EffectRuntime> gear_;                  // the OnGear hook, or none
    double halfBand_rad_ = 0, motor_rad_ = 0, motorRate_rad_s_ = 0;
    int contact_ = 0;
    std::unique_ptr<Ode> ode_;
};

} // namespace gs::sim
