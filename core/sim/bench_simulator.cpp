#include "sim/bench_simulator.h"
#include "sim/servo/friction.h"

#include "common/error.h"
#include "sim/effects/registry.h"
#include "sim/ode_thread.h"

#include <algorithm>
#include <cmath>
#include <ode/ode.h>

namespace gs::sim {

namespace {
constexpr double kMaxRate_rad_s = 100.0; // far beyond any servo: the run is unstable

/// The position error the servo acts on: within the dead band none, beyond it the excess.
double servoError(double error, double deadband) {
    if (deadband <= 0)
        return error;
    if (std::abs(error) <= deadband)
        return 0.0;
    return error > 0 ? error - deadband : error + deadband;
}
} // namespace

struct BenchSimulator::Ode {
    dWorldID world = nullptr;
    dBodyID body = nullptr;
    dJointID hinge = nullptr;
    dMass engaged{}, free{}; // the body with the armature, and the pendulum alone (gear)
    dThreadingImplementationID threading = nullptr;
    ~Ode() {
        if (world)
            dWorldDestroy(world); // destroys the body and the joint too
        if (threading)
            dThreadingFreeImplementation(threading);
    }
};

BenchSimulator::BenchSimulator(const BenchModel& model, double mass_kg, double length_m)
    : model_(model), load_(pendulumLoad(model, mass_kg, length_m)), ode_(std::make_unique<Ode>()) {
    ensureOdeReadyForThisThread();
    for (const Effect* e : enabledBenchEffects(model_)) {
        auto r = e->instantiateBench(model_.effects[static_cast<size_t>(effectIndex(e->name()))]);
        if (r && (r->hooks() & EffectRuntime::OnFriction))
            friction_.push_back(std::move(r));
        else if (r && (r->hooks() & EffectRuntime::OnGear) &&
                 model_.servoLaw == BenchServo::DcMotor && !gear_)
            gear_ = std::move(r); // the velocity servo's hinge motor drives the load directly
    }
    if (gear_)
        halfBand_rad_ = gear_->gearHalfBand_rad();
    inertia_ = load_.inertia_kgm2 + model_.motor.armature_kgm2;
    const double c = load_.com_m;
    // About the centre of mass: what is left of the axis inertia after the parallel-axis
    // term. The armature turns with the output on the same axis: for a fixed hinge it adds
    // to the same inertia, so it is part of this body.
    const double aroundCom = inertia_ - load_.mass_kg * c * c;
    if (!(aroundCom > 0) || !(load_.mass_kg > 0))
        throwInputError(model_.sourceFile, "pendulum",
                        "the pendulum's inertia about its centre of mass is not positive",
                        std::to_string(aroundCom));
    ode_->world = dWorldCreate();
    // Each world steps in its own thread's implementation (ODE's default one is shared).
    ode_->threading = dThreadingAllocateSelfThreadedImplementation();
    dWorldSetStepThreadingImplementation(
        ode_->world, dThreadingImplementationGetFunctions(ode_->threading), ode_->threading);
    dWorldSetGravity(ode_->world, 0, 0, -model_.robot.gravity_m_s2);
    dWorldSetERP(ode_->world, 0.2);
    dWorldSetCFM(ode_->world, 1e-9);
    dWorldSetAutoDisableFlag(ode_->world, 0);
    ode_->body = dBodyCreate(ode_->world);
    dMass& m = ode_->engaged;
    dMassSetParameters(&m, load_.mass_kg, 0, 0, 0, aroundCom, aroundCom, aroundCom, 0, 0, 0);
    dBodySetMass(ode_->body, &m);
    if (gear_) {
        const double alone = load_.inertia_kgm2 - load_.mass_kg * c * c;
        if (!(alone > 0))
            throwInputError(model_.sourceFile, "pendulum",
                            "the pendulum's own inertia about its centre of mass is not positive",
                            std::to_string(alone));
        dMassSetParameters(&ode_->free, load_.mass_kg, 0, 0, 0, alone, alone, alone, 0, 0, 0);
    }
    dBodySetPosition(ode_->body, 0, 0, -c);
    ode_->hinge = dJointCreateHinge(ode_->world, nullptr);
    dJointAttach(ode_->hinge, ode_->body, nullptr); // the fixed base is the static world
    dJointSetHingeAnchor(ode_->hinge, 0, 0, 0);
    dJointSetHingeAxis(ode_->hinge, 1, 0, 0);
}

BenchSimulator::~BenchSimulator() = default;

void BenchSimulator::reset(double q_rad, double qdot_rad_s) {
    const double a = q_rad + model_.qOffset_rad; // the pendulum's own angle
    const double c = load_.com_m;
    dMatrix3 r;
    dRFromAxisAndAngle(r, 1, 0, 0, a);
    dBodySetRotation(ode_->body, r);
    dBodySetPosition(ode_->body, 0, c * std::sin(a), -c * std::cos(a));
    dBodySetAngularVel(ode_->body, qdot_rad_s, 0, 0);
    // v = w x p for p = (0, c sin a, -c cos a), w = (qdot, 0, 0)
    dBodySetLinearVel(ode_->body, 0, qdot_rad_s * c * std::cos(a), qdot_rad_s * c * std::sin(a));
    dBodySetForce(ode_->body, 0, 0, 0);
    dBodySetTorque(ode_->body, 0, 0, 0);
    blewUp_ = false;
    motorTorque_ = frictionTorque_ = 0;
    // The gear starts free with the pendulum in the band's middle.
    motor_rad_ = q_rad;
    motorRate_rad_s_ = qdot_rad_s;
    contact_ = 0;
    if (gear_)
        dBodySetMass(ode_->body, &ode_->free);
}

void BenchSimulator::setRate(double w) {
    const double a = dJointGetHingeAngle(ode_->hinge);
    const double c = load_.com_m;
    dBodySetAngularVel(ode_->body, w, 0, 0);
    dBodySetLinearVel(ode_->body, 0, w * c * std::cos(a), w * c * std::sin(a));
}

double BenchSimulator::gravityTorque_nm() const {
    return -load_.gravityMoment_nm * std::sin(dJointGetHingeAngle(ode_->hinge));
}

double BenchSimulator::angle_rad() const {
    return dJointGetHingeAngle(ode_->hinge) - model_.qOffset_rad;
}

double BenchSimulator::rate_rad_s() const {
    return dJointGetHingeAngleRate(ode_->hinge);
}

void BenchSimulator::step(const BenchStepInput& in, double dt_s) {
    if (blewUp_ || !(dt_s > 0))
        return;
    const int n = model_.robot.substeps;
    const double h = dt_s / n;
    for (int k = 0; k < n && gear_; ++k) {
        gearStep(in, h);
        if (blewUp_)
            return;
    }
    for (int k = 0; k < n && !gear_; ++k) {
        const double q = angle_rad();
        const double pendulum = q + model_.qOffset_rad;
        const double w = rate_rad_s();
        const bool dc = model_.servoLaw == BenchServo::DcMotor;
        const double err = servoError(in.goal_rad - q, model_.deadband_rad);
        const double duty =
            dc && in.torqueEnabled ? servo::dutyCycle(model_.motor, in.kp, err) : 0.0;
        // The velocity servo is ODE's hinge motor (a constraint torque the solver finds); its
        // torque is not known before the step, so friction sees the load only.
        const double tm =
            dc ? servo::motorTorque(model_.motor, duty, in.supply_v, w, in.torqueEnabled) : 0.0;
        if (!dc) {
            const VelocityServoParams& v = model_.velocityServo;
            const double target =
                std::clamp(v.gain_per_s * err, -v.omegaMax_rad_s, v.omegaMax_rad_s);
            dJointSetHingeParam(ode_->hinge, dParamVel, in.torqueEnabled ? target : 0.0);
            dJointSetHingeParam(ode_->hinge, dParamFMax, in.torqueEnabled ? v.torqueLimit_nm : 0.0);
        }
        const double te = -load_.gravityMoment_nm * std::sin(pendulum);
        const double tf = gearboxFriction_nm(tm, te, w, inertia_, h);
        motorTorque_ = tm;
        frictionTorque_ = tf;
        // A parameter set that makes the explicit step unstable (stiff back-EMF on a small
        // inertia) is stopped before ODE sees a non-finite state.
        const double next = w + h * (tm + tf + te) / inertia_;
        if (!std::isfinite(next) || std::abs(next) > kMaxRate_rad_s) {
            blewUp_ = true;
            return;
        }
        dJointAddHingeTorque(ode_->hinge, tm + tf);
        dWorldStep(ode_->world, h);
        if (!std::isfinite(rate_rad_s()) || std::abs(rate_rad_s()) > kMaxRate_rad_s) {
            blewUp_ = true;
            return;
        }
    }
}

} // namespace gs::sim

namespace gs::sim {

/// The friction effects' torque on a joint of `inertia` turning at `w` under motor torque `tm`
/// and external torque `te`, no more than would bring it to rest within the step `h`.
double BenchSimulator::gearboxFriction_nm(double tm, double te, double w, double inertia,
                                          double h) const {
    FrictionContext fc;
    fc.motorTorque_nm = tm;
    fc.externalTorque_nm = te;
    fc.omega_rad_s = w;
    for (const auto& r : friction_)
        r->friction(fc);
    return servo::frictionTorque({fc.coulomb_nm, fc.viscous_nms_per_rad}, w,
                                 inertia / h * w + tm + te);
}

void BenchSimulator::gearStep(const BenchStepInput& in, double h) {
    const double q = angle_rad();
    const double err = servoError(in.goal_rad - q, model_.deadband_rad);
    const double duty = in.torqueEnabled ? servo::dutyCycle(model_.motor, in.kp, err) : 0.0;
    const double wm = contact_ != 0 ? rate_rad_s() : motorRate_rad_s_;
    const double tm = servo::motorTorque(model_.motor, duty, in.supply_v, wm, in.torqueEnabled);
    motorTorque_ = tm;
    if (contact_ != 0 && engagedGearStep(h, tm, gravityTorque_nm()))
        return;
    freeGearStep(h, tm);
}

/// The face drives the pendulum: one body as without a gear. False (nothing stepped, the
/// gear set free) when the face would have to pull the pendulum.
bool BenchSimulator::engagedGearStep(double h, double tm, double te) {
    const double w = rate_rad_s();
    const double tf = gearboxFriction_nm(tm, te, w, inertia_, h);
    // The torque the face puts on the pendulum: its share of the common acceleration less
    // gravity's.
    const double alpha = (tm + tf + te) / inertia_;
    const double onLoad = load_.inertia_kgm2 * alpha - te;
    if (contact_ * onLoad > 0) {
        contact_ = 0;
        motorRate_rad_s_ = w;
        dBodySetMass(ode_->body, &ode_->free);
        return false;
    }
    frictionTorque_ = tf;
    if (!std::isfinite(alpha) || std::abs(w + h * alpha) > kMaxRate_rad_s) {
        blewUp_ = true;
        return true;
    }
    dJointAddHingeTorque(ode_->hinge, tm + tf);
    dWorldStep(ode_->world, h);
    motor_rad_ = angle_rad() - contact_ * halfBand_rad_;
    motorRate_rad_s_ = rate_rad_s();
    blewUp_ = !std::isfinite(motorRate_rad_s_) || std::abs(motorRate_rad_s_) > kMaxRate_rad_s;
    return true;
}

/// The pendulum swings alone; the motor turns its armature against the gearbox friction
/// (no load on the gear). A face that the pendulum reaches engages (momentum kept).
void BenchSimulator::freeGearStep(double h, double tm) {
    const double jm = model_.motor.armature_kgm2;
    const double wm = motorRate_rad_s_;
    const double tf = gearboxFriction_nm(tm, 0.0, wm, jm, h);
    frictionTorque_ = tf;
    motorRate_rad_s_ = wm + h * (tm + tf) / jm;
    motor_rad_ += h * motorRate_rad_s_;
    dWorldStep(ode_->world, h);
    const double w = rate_rad_s();
    if (!std::isfinite(motorRate_rad_s_) || std::abs(motorRate_rad_s_) > kMaxRate_rad_s ||
        !std::isfinite(w) || std::abs(w) > kMaxRate_rad_s) {
        blewUp_ = true;
        return;
    }
    const double q = angle_rad();
    const int face = gear_->gearEngages(q - motor_rad_, w - motorRate_rad_s_);
    if (face == 0)
        return;
    const double jl = load_.inertia_kgm2;
    const double merged = (jl * w + jm * motorRate_rad_s_) / (jl + jm);
    contact_ = face;
    dBodySetMass(ode_->body, &ode_->engaged);
    setRate(merged);
    motor_rad_ = q - face * halfBand_rad_;
    motorRate_rad_s_ = merged;
}

} // namespace gs::sim
