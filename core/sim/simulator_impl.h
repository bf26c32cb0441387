#pragma once
// The simulator's private state (Simulator::Impl), shared by the files that implement it:
// simulator_build.cpp (world and robot), simulator_servos.cpp (servos and the effects' hooks
// on them), simulator_contacts.cpp (floor contacts, self-collision),
// simulator_state.cpp (sensors, stepping, settling, snapshots) and simulator.cpp (the API).
#include "common/units.h"
#include "sim/effects/effect.h"
#include "sim/servo/joint_servo.h"
#include "sim/simulator.h"

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <memory>
#include <ode/ode.h>
#include <vector>

namespace gs::sim::detail {

constexpr int kSelfCollisionEvery = 10;
// The tibia's collision box stops this far short of the tip, so that the foot touches the
// floor only at its tip point (the spec's point foot); see docs/simulator.md.
constexpr double kTibiaTipClearance_m = 0.02;

inline Eigen::Vector3d toEigen(const dReal* v) {
    return {v[0], v[1], v[2]};
}

inline Eigen::Matrix3d rotationOf(dBodyID b) {
    const dReal* r = dBodyGetRotation(b); // row-major 3x4
    Eigen::Matrix3d m;
    m << r[0], r[1], r[2], r[4], r[5], r[6], r[8], r[9], r[10];
    return m;
}

struct BodySnapshot {
    dVector3 pos;
    dQuaternion quat;
    dVector3 linVel;
    dVector3 angVel;
};

struct Link {
    dBodyID body = nullptr;
    dGeomID floorGeom = nullptr; // null for bodies that never touch the floor
    Eigen::Vector3d size_m;
    int leg = -1;
    int part = 0;
};

struct JointDrive {
    dJointID motorHinge = nullptr; // parent→link; its angular motor is the servo
    dJointFeedback feedback{};
    Eigen::Vector3d axisLocalParent; // axis in the parent body's frame, for torque readout
    dBodyID parent = nullptr;
    double torqueLimit_nm = 0.9;
    EffectRuntime* owner = nullptr; // an effect that drives this hinge (e.g. backlash)
    bool dc = false;                // a DC-motor servo (SimModel::servos), not eq. 1
    double dcTorque_nm = 0;         // its torque applied in the coming / last step
};

/// The effects' hooks of one simulator, resolved when the world is built.
struct EffectHooks {
    std::vector<std::unique_ptr<EffectRuntime>> runtimes; // the enabled effects', in order
    std::vector<EffectRuntime*> onBuild, onCommand, onServo, onDrive, onTorque, onContact,
        onSensors, onFriction;
    std::array<dJointID, robot::kJoints> hinges{}; // for OnTorque
};

} // namespace gs::sim::detail

namespace gs::sim {

struct Simulator::Impl {
    using BodySnapshot = detail::BodySnapshot;
    using Link = detail::Link;
    using JointDrive = detail::JointDrive;

    SimModel model;
    Setup setup;
    double settle_s;
    double h;

    dWorldID world = nullptr;
    dThreadingImplementationID threading = nullptr;
    dJointGroupID contacts = nullptr;
    dGeomID floor = nullptr;
    dBodyID trunk = nullptr;
    std::vector<ExtraBody> extraBodies; // added by effects (a payload)
    std::vector<Link> links;            // trunk first, then coxa/femur/tibia per leg
    std::array<std::array<int, 3>, robot::kLegs> linkIndex{};
    std::array<JointDrive, robot::kJoints> drives;
    std::array<dGeomID, robot::kLegs * 2> selfGeoms{}; // femur and tibia per leg
    detail::EffectHooks effects;
    bool hasDrives = false; // an effect drives a hinge: sensors are read inside rawStep

    robot::JointArray refs_deg{};
    servo::DcJointServo dcServo; // the model's DC servo as it acts (scaled)

    SensorFrame sensors;
    double time = 0;
    long stepCount = 0;
    bool blewUp = false;
    std::string odeError; // a fatal ODE error ended the simulation
    bool selfCollision = false;
    bool stepped = false; // sensors read inside rawStep (the driving effects' update)
    double startHeading = 0;
    Eigen::Vector3d startPos = Eigen::Vector3d::Zero();
    Eigen::Matrix3d headingInv = Eigen::Matrix3d::Identity();

    std::vector<BodySnapshot> settled;
    std::vector<dBodyID> allBodies;

    LegMask legMask = kAllLegs;

    Impl(const SimModel& m, Setup s, double settle, const LegMask& legs)
        : model(m), setup(s), settle_s(settle), dcServo(servo::scaledServo(m.servos.dc)) {
        h = model.step_s();
        if (setup == Setup::Stand)
            legMask = legs;
    }
    ~Impl();

    bool active(int joint) const { return legMask[joint / robot::kJointsPerLeg]; }

    // simulator_build.cpp
    void build();
    /// After a fatal ODE error: the world is kept, not torn down (~Impl).
    void keepAbandonedWorld();
    dBodyID makeBox(const Eigen::Vector3d& size, double mass, const Eigen::Vector3d& pos,
                    const Eigen::Matrix3d& rot);
    void connect(int joint, dBodyID parent, dBodyID child, const Eigen::Vector3d& anchor,
                 const Eigen::Vector3d& axis);
    void makeEffectHooks();
    void buildEffects(const Eigen::Vector3d& origin);

    // simulator_servos.cpp
    void applyServos();
    void applyDcServo(int joint, double err_rad);
    void addArmature(dBodyID link, const Eigen::Vector3d& axis);
    double motorAngle(int joint) const;
    double linkAngle(int joint) const;
    double linkRate(int joint) const;

    // simulator_contacts.cpp
    void collideWithFloor();
    void addContact(dBodyID body, const dContactGeom& geom, bool foot);
    void checkSelfCollision();

    // simulator_state.cpp
    void rawStep();
    void readSensors();
    void settle();
    void snapshot();
    void restore();
    void startClock();
};

} // namespace gs::sim
