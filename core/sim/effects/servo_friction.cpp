// Servo friction (the bench's servo, hook OnFriction): the terms of the friction models of
// Duclusaud & Passault, "Extended friction models for the physics simulation of servo
// actuators" (2024; Rhoban's bam), each an effect that adds to the friction budget
// (FrictionContext: the largest torque friction can oppose the motion with, f + b |w|; the
// bench simulator applies it through sim/servo/friction.h, stick or slip). tau_m: the motor's
// torque, tau_e: the external (gravity) torque, w: the speed, s = exp(-|w/ws|^alpha).
//   coulomb_viscous  f += f0, b += b0                                  (M1)
//   stribeck         f += s fs; sets s for the effects after it        (M2)
//   load_friction    f += mu |tau_e - tau_m|                           (M3)
//   load_stribeck    f += s mu_s |tau_e - tau_m|                       (M4)
//   drive_asymmetry  f += |mu_e tau_e - mu_m tau_m|
//                       + s |mu_es tau_e - mu_ms tau_m|                (M5)
//   quadratic_load   while tau_e and tau_m oppose: f += s q_e tau_e^2 if the motor wins
//                    (driving), f += s q_m tau_m^2 if the load wins (back-driven)   (M6)
// Effects in registry order add in bam's order, so that a bam model is the same sum.
#include "sim/effects/servo_friction.h"

#include "sim/effects/registry.h"

#include <algorithm>
#include <cmath>

namespace gs::sim {

namespace {

double sign(double x) {
    return (x > 0) - (x < 0);
}

/// A runtime that adds one term from its parameter values.
class FrictionRuntime : public EffectRuntime {
public:
    using Term = void (*)(const std::vector<double>&, FrictionContext&);
    FrictionRuntime(std::vector<double> values, Term term)
        : values_(std::move(values)), term_(term) {}
    unsigned hooks() const override { return OnFriction; }
    void friction(FrictionContext& c) const override { term_(values_, c); }

private:
    std::vector<double> values_;
    Term term_;
};

EffectDescription describe(const char* name, const char* physics, const char* evidence,
                           std::vector<ParameterSpec> parameters) {
    return {name,
            physics,
            evidence,
            std::move(parameters),
            JointSelector::None,
            -1,
            false,
            {Setups::Bench, Channels::Scored, false, JointPick::None, {}, Evidence::Reversals}};
}

class FrictionTerm : public Effect {
public:
    FrictionTerm(EffectDescription d, FrictionRuntime::Term term, StartGrid grid)
        : Effect(std::move(d)), term_(term), grid_(std::move(grid)) {}
    std::unique_ptr<EffectRuntime> instantiate(const EffectSettings& s, double) const override {
        return std::make_unique<FrictionRuntime>(s.values, term_);
    }
    StartGrid startGrid(bool) const override { return grid_; }

private:
    FrictionRuntime::Term term_;
    StartGrid grid_;
};

void coulombViscous(const std::vector<double>& v, FrictionContext& c) {
    c.coulomb_nm += v[0];
    c.viscous_nms_per_rad += v[1];
}

void stribeck(const std::vector<double>& v, FrictionContext& c) {
    c.stribeck = std::exp(-std::pow(std::abs(c.omega_rad_s / v[1]), v[2]));
    c.coulomb_nm += c.stribeck * v[0];
}

double gearbox(const FrictionContext& c) {
    return std::abs(c.externalTorque_nm - c.motorTorque_nm);
}

void loadFriction(const std::vector<double>& v, FrictionContext& c) {
    c.coulomb_nm += v[0] * gearbox(c);
}

void loadStribeck(const std::vector<double>& v, FrictionContext& c) {
    c.coulomb_nm += c.stribeck * v[0] * gearbox(c);
}

void driveAsymmetry(const std::vector<double>& v, FrictionContext& c) {
    const double tm = c.motorTorque_nm, te = c.externalTorque_nm;
    c.coulomb_nm += std::abs(v[1] * te - v[0] * tm);
    c.coulomb_nm += c.stribeck * std::abs(v[3] * te - v[2] * tm);
}

void quadraticLoad(const std::vector<double>& v, FrictionContext& c) {
    const double tm = c.motorTorque_nm, te = c.externalTorque_nm;
    if (sign(te) == sign(tm))
        return;
    if (std::abs(te) < std::abs(tm))
        c.coulomb_nm += c.stribeck * v[1] * te * te; // the motor drives the load
    else if (std::abs(te) > std::abs(tm))
        c.coulomb_nm += c.stribeck * v[0] * tm * tm; // the load back-drives the motor
}

const char* kWhereLoadReverses = "bench experiments where the load or the motion reverses";

} // namespace

const Effect& coulombViscousEffect() {
    static const FrictionTerm e(
        describe("coulomb_viscous",
                 "the gearbox opposes the motion with a Coulomb torque and a viscous torque",
                 kWhereLoadReverses,
                 {{"friction_base", "N m", "Coulomb friction, always present", 0.0, 0.5, 0.05, 0.05,
                   0.15},
                  {"friction_viscous", "N m s/rad", "viscous friction", 0.0, 1.0, 0.1, 0.03, 0.1}}),
        coulombViscous, {{0.02}, {0.1}});
    return e;
}

const Effect& stribeckEffect() {
    static const FrictionTerm e(
        describe(
            "stribeck", "friction is larger at rest than in motion (a Stribeck curve)",
            "slow motions and holds: starting from rest, reversals of the motion",
            {{"friction_stribeck", "N m", "extra friction at rest", 0.0, 0.5, 0.05, 0.05, 0.15},
             {"dtheta_stribeck", "rad/s", "Stribeck speed", 0.01, 3.0, 0.2, 0.1, 0.3},
             {"alpha", "1", "Stribeck curve exponent", 0.5, 10.0, 1.35, 1.0, 2.0}}),
        // Hobby servos' Stribeck speeds are near 0.075 rad/s (bam's M2-M6 fits): a short fit
        // from the default 0.2 rad/s does not get there.
        stribeck, {{0.02}, {0.1}, {0.1, 0.075}, {0.3, 0.075}, {0.3}});
    return e;
}

const Effect& loadFrictionEffect() {
    static const FrictionTerm e(
        describe("load_friction", "friction grows with the torque the gearbox carries",
                 "heavy loads: holding the pendulum up, the 150 mm arm",
                 {{"load_friction_base", "1", "friction per N m of gearbox torque", 0.0, 1.0, 0.05,
                   0.05, 0.15}}),
        loadFriction, {{0.02}, {0.1}, {0.4}});
    return e;
}

const Effect& loadStribeckEffect() {
    static const FrictionTerm e(
        describe("load_stribeck",
                 "friction at rest grows with the torque the gearbox carries (with the Stribeck "
                 "curve of the stribeck effect)",
                 "holds under load: the pendulum held up, then moved",
                 {{"load_friction_stribeck", "1", "friction per N m of gearbox torque, at rest",
                   0.0, 1.0, 0.05, 0.05, 0.15}}),
        loadStribeck, {{0.02}, {0.1}, {0.4}});
    return e;
}

const Effect& driveAsymmetryEffect() {
    static const FrictionTerm e(
        describe("drive_asymmetry",
                 "friction depends on the motor's and the load's torque apart: driving and "
                 "being back-driven rub differently",
                 "where the load reverses: lowering against lifting, the torque-off fall",
                 {{"load_friction_motor", "1", "friction per N m of motor torque", 0.0, 1.0, 0.05,
                   0.05, 0.2},
                  {"load_friction_external", "1", "friction per N m of external torque", 0.0, 1.0,
                   0.05, 0.0, 0.05},
                  {"load_friction_motor_stribeck", "1", "friction per N m of motor torque, at rest",
                   0.0, 1.0, 0.05, 0.05, 0.2},
                  {"load_friction_external_stribeck", "1",
                   "friction per N m of external torque, at rest", 0.0, 1.0, 0.05, 0.0, 0.05}}),
        driveAsymmetry, {{0.02}, {0.1}});
    return e;
}

const Effect& quadraticLoadEffect() {
    static const FrictionTerm e(
        describe("quadratic_load",
                 "friction grows with the square of the torque while motor and load oppose "
                 "each other",
                 "large opposing torques: holding the heavy pendulum against gravity",
                 {{"load_friction_motor_quad", "1/(N m)",
                   "quadratic term in the motor torque while the load back-drives", 0.0, 0.05, 0.0,
                   0.01, 0.03},
                  {"load_friction_external_quad", "1/(N m)",
                   "quadratic term in the external torque while the motor drives", 0.0, 0.05, 0.0,
                   0.01, 0.03}}),
        quadraticLoad, {{0.005}, {0.02}});
    return e;
}

bool servoFrictionUsesLoad(const Effect& e) {
    return &e == &loadFrictionEffect() || &e == &loadStribeckEffect() ||
           &e == &driveAsymmetryEffect() || &e == &quadraticLoadEffect();
}

std::vector<const Effect*> bamFrictionModel(int model) {
    std::vector<const Effect*> out = {&coulombViscousEffect()};
    if (model == 2 || model >= 4)
        out.push_back(&stribeckEffect());
    if (model == 3 || model == 4)
        out.push_back(&loadFrictionEffect());
    if (model == 4)
        out.push_back(&loadStribeckEffect());
    if (model >= 5)
        out.push_back(&driveAsymmetryEffect());
    if (model == 6)
        out.push_back(&quadraticLoadEffect());
    return out;
}

std::optional<int> parseBamFrictionModel(const std::string& name) {
    if (name.size() == 2 && (name[0] == 'm' || name[0] == 'M') && name[1] >= '1' && name[1] <= '6')
        return name[1] - '0';
    return std::nullopt;
}

int bamFrictionModelOf(const EffectSet& effects) {
    const std::vector<const Effect*> all = {&coulombViscousEffect(), &stribeckEffect(),
                                            &loadFrictionEffect(),   &loadStribeckEffect(),
                                            &driveAsymmetryEffect(), &quadraticLoadEffect()};
    for (int m = 1; m <= 6; ++m) {
        const std::vector<const Effect*> want = bamFrictionModel(m);
        bool same = true;
        for (const Effect* e : all) {
            const bool in = std::find(want.begin(), want.end(), e) != want.end();
            same = same && effects[static_cast<size_t>(effectIndex(e->name()))].enabled == in;
        }
        if (same)
            return m;
    }
    return 0;
}

} // namespace gs::sim
