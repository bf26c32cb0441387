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
        auto r = e->instantiate(model_.effects[static_cast<size_t>(effectIndex(e->name()))], 0.0);
        if (r && (r->hooks() & EffectRuntime::OnFriction))
            friction_.push_back(std::move(r));
    }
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
    dMass m;
    dMassSetParameters(&m, load_.mass_kg, 0, 0, 0, aroundCom, aroundCom, aroundCom, 0, 0, 0);
    dBodySetMass(ode_->body, &m);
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
    for (int k = 0; k < n; ++k) {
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
        FrictionContext fc;
        fc.motorTorque_nm = tm;
        fc.externalTorque_nm = te;
        fc.omega_rad_s = w;
        for (const auto& r : friction_)
            r->friction(fc);
        const servo::FrictionBudget budget{fc.coulomb_nm, fc.viscous_nms_per_rad};
        // The torque that would bring the joint to rest within this step.
        const double stop = inertia_ / h * w + tm + te;
        const double tf = servo::frictionTorque(budget, w, stop);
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
