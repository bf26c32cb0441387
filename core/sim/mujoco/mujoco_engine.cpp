// The MuJoCo engine (sim/engine.h): one mjData per simulator over a shared, read-only mjModel
// (mujoco_model.h). The servo law, the effects' command, servo and sensor hooks, the sensor
// frame and the feasibility signals are those of the ODE engine (simulator_*.cpp).
#include "common/error.h"
#include "common/units.h"
#include "robot/kinematics.h"
#include "sim/effects/registry.h"
#include "sim/mujoco/mujoco_model.h"
#include "sim/mujoco/mujoco_xml.h"

#include <algorithm>
#include <cmath>

namespace gs::sim {

namespace {

using mujoco::CompiledModel;
using mujoco::GeomKind;

constexpr int kSelfCollisionEvery = 10; // as the ODE engine

Eigen::Vector3d vec3(const mjtNum* v) {
    return {v[0], v[1], v[2]};
}
Eigen::Matrix3d mat3(const mjtNum* r) { // row-major 3x3
    Eigen::Matrix3d m;
    m << r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8];
    return m;
}

class MujocoEngine final : public PhysicsEngine {
public:
    MujocoEngine(const SimModel& model, Setup setup, double settle_s, const LegMask& legs);

    void reset() override {
        mj_copyData(d_, m_, settled_);
        for (auto& e : fx_.all)
            e->restore();
        startClock();
    }
    void setReferences(const robot::JointArray& refs_deg) override { refs_ = refs_deg; }
    void step() override;

    double time_s() const override { return time_; }
    double step_s() const override { return h_; }
    const SensorFrame& sensors() const override { return sensors_; }
    const SimModel& model() const override { return model_; }
    Setup setup() const override { return setup_; }
    bool blewUp() const override { return blewUp_; }
    const std::string& fatalError() const override { return error_; }
    bool selfCollision() const override { return selfCollision_; }
    const LegMask& legs() const override { return legMask_; }
    std::vector<BodyBox> boxes() const override;

private:
    void rawStep();
    void applyServos();
    void readContacts();
    void readSensors();
    void checkState();
    void checkSelfCollision();
    void startClock();

    SimModel model_;
    Setup setup_;
    double h_;
    LegMask legMask_ = kAllLegs;
    std::shared_ptr<const CompiledModel> c_;
    const mjModel* m_ = nullptr;
    struct DataDeleter {
        void operator()(mjData* d) const { mj_deleteData(d); }
    };
    // Owned so that a constructor that throws (a model MuJoCo fails on while settling) frees them.
    std::unique_ptr<mjData, DataDeleter> data_, settledData_;
    mjData* d_ = nullptr;
    mjData* settled_ = nullptr;
    mujoco::Runtimes fx_;
    robot::JointArray refs_{};
    robot::JointArray torqueLimit_{}, servoTorque_{};
    SensorFrame sensors_;
    double time_ = 0;
    long stepCount_ = 0;
    bool blewUp_ = false, selfCollision_ = false;
    std::string error_;
    Eigen::Vector3d startPos_ = Eigen::Vector3d::Zero();
    Eigen::Matrix3d headingInv_ = Eigen::Matrix3d::Identity();
};

MujocoEngine::MujocoEngine(const SimModel& model, Setup setup, double settle_s, const LegMask& legs)
    : model_(model), setup_(setup), h_(model.step_s()) {
    if (setup == Setup::Stand)
        legMask_ = legs;
    if (!(std::isfinite(h_) && h_ > 0))
        throwInputError(model.sourceFile, "solver", "the step must be positive and finite");
    if (model.servos.dcMotor)
        throwInputError(model.sourceFile, "servo",
                        "the DC-motor servo runs on the ODE engine only; the MuJoCo engine has "
                        "the paper's velocity servo (eq. 1)",
                        "\"dc_motor\"");
    for (double v :
         {model.base.trunkMass_kg, model.base.coxaMass_kg, model.base.femurMass_kg,
          model.base.tibiaMass_kg, model.base.servoGain_per_s, model.base.omegaMax_rad_s})
        if (!(v > 0 && std::isfinite(v)))
            throwInputError(model.sourceFile, "base",
                            "masses, k and omega_max must be positive and finite",
                            std::to_string(v));
    c_ = mujoco::compiledModel(model_, setup_, legMask_);
    m_ = c_->m;
    data_.reset(mj_makeData(m_));
    settledData_.reset(mj_makeData(m_));
    d_ = data_.get();
    settled_ = settledData_.get();
    fx_ = mujoco::makeRuntimes(model_, h_);
    for (int j = 0; j < robot::kJoints; ++j)
        torqueLimit_[j] = servoTorqueLimit_nm(model_, j);
    refs_.fill(0.0);
    try {
        const long steps = std::lround(settle_s / h_);
        for (long i = 0; i < steps; ++i)
            rawStep();
    } catch (const mujoco::MujocoError& e) {
        throwInputError(model.sourceFile, "engine", e.what(), "mujoco");
    }
    mj_copyData(settled_, m_, d_);
    for (auto& e : fx_.all)
        e->snapshot();
    startClock();
}

void MujocoEngine::applyServos() {
    const robot::JointArray* applied = &refs_;
    for (EffectRuntime* e : fx_.onCommand)
        applied = &e->command(*applied);
    sensors_.refApplied_deg = *applied;
    const double k = model_.base.servoGain_per_s;
    const double wmax = model_.base.omegaMax_rad_s;
    for (int j = 0; j < robot::kJoints; ++j) {
        if (c_->actuator[j] < 0)
            continue;
        const double err = (*applied)[j] * kRadPerDeg - d_->qpos[c_->qpos[j]];
        double omega = std::clamp(k * err, -wmax, wmax);
        for (const EffectRuntime* e : fx_.onServo)
            omega = e->servoSpeed(err, omega);
        const double qdot = d_->qvel[c_->dof[j]];
        d_->ctrl[c_->actuator[j]] = mujoco::servoCommand(omega, qdot, torqueLimit_[j]);
        servoTorque_[j] = d_->ctrl[c_->actuator[j]] - mujoco::kServoKv_nms * qdot;
    }
}

void MujocoEngine::rawStep() {
    applyServos();
    mj_step(m_, d_);
}

void MujocoEngine::step() {
    if (blewUp_)
        return;
    time_ = static_cast<double>(++stepCount_) * h_;
    try {
        rawStep();
    } catch (const mujoco::MujocoError& e) { // one failed simulation, not an aborted process
        blewUp_ = true;
        error_ = e.what();
        return;
    }
    readContacts();
    if (stepCount_ % kSelfCollisionEvery == 0)
        checkSelfCollision();
    readSensors();
}

void MujocoEngine::readContacts() {
    sensors_.trunkTouchesFloor = false;
    sensors_.linkTouchesFloor = false;
    sensors_.contactCount = 0;
    sensors_.footContact.fill(false);
    for (int i = 0; i < d_->ncon; ++i) {
        const mjContact& con = d_->contact[i];
        const auto k1 = c_->geomKind[static_cast<size_t>(con.geom1)];
        const auto k2 = c_->geomKind[static_cast<size_t>(con.geom2)];
        if (k1 != GeomKind::Floor && k2 != GeomKind::Floor)
            continue;
        const int g = k1 == GeomKind::Floor ? con.geom2 : con.geom1;
        const GeomKind kind = k1 == GeomKind::Floor ? k2 : k1;
        ++sensors_.contactCount;
        if (kind == GeomKind::Foot)
            sensors_.footContact[static_cast<size_t>(c_->geomLeg[static_cast<size_t>(g)])] = true;
        else if (kind == GeomKind::Trunk)
            sensors_.trunkTouchesFloor = true;
        else
            sensors_.linkTouchesFloor = true;
    }
}

void MujocoEngine::checkSelfCollision() {
    for (int i = 0; i < d_->ncon; ++i) {
        const mjContact& con = d_->contact[i];
        if (c_->geomKind[static_cast<size_t>(con.geom1)] == GeomKind::Self &&
            c_->geomKind[static_cast<size_t>(con.geom2)] == GeomKind::Self && con.dist < 0)
            selfCollision_ = true;
    }
}

void MujocoEngine::readSensors() {
    const robot::RobotDescription& r = model_.robot;
    const Eigen::Vector3d pos = vec3(d_->xpos + 3 * c_->trunkBody);
    const Eigen::Matrix3d rot = mat3(d_->xmat + 9 * c_->trunkBody);
    const bool floor = setup_ == Setup::Floor;
    sensors_.t_s = time_;
    sensors_.trunkPos_m =
        headingInv_ * (pos - startPos_) + Eigen::Vector3d(0, 0, floor ? startPos_.z() : 0.0);
    sensors_.trunkRot = headingInv_ * rot;
    if (c_->rootDof >= 0) { // free joint: linear velocity in the world, angular in the body
        sensors_.trunkVel_m_s = headingInv_ * vec3(d_->qvel + c_->rootDof);
        sensors_.trunkAngVel_rad_s = headingInv_ * (rot * vec3(d_->qvel + c_->rootDof + 3));
    } else {
        sensors_.trunkVel_m_s.setZero();
        sensors_.trunkAngVel_rad_s.setZero();
    }
    for (int j = 0; j < robot::kJoints; ++j) {
        const bool built = c_->qpos[j] >= 0;
        sensors_.q_rad[j] = built ? d_->qpos[c_->qpos[j]] : 0.0;
        sensors_.qdot_rad_s[j] = built ? d_->qvel[c_->dof[j]] : 0.0;
        sensors_.qMeasured_deg[j] = sensors_.q_rad[j] / kRadPerDeg;
        sensors_.torque_nm[j] = built ? servoTorque_[j] : 0.0; // the step's clamped servo torque
    }
    for (const EffectRuntime* e : fx_.onSensors)
        e->sense(sensors_);
    const Eigen::Matrix3d rotT = rot.transpose();
    const double lt = r.tibia.length_m;
    for (int leg = 0; leg < robot::kLegs; ++leg) {
        if (!legMask_[leg]) {
            sensors_.foot_trunk_m[leg] = robot::footPosition(r, leg, robot::LegAngles::Zero());
            sensors_.foot_world_m[leg] = rot * sensors_.foot_trunk_m[leg] + pos;
            continue;
        }
        const int b = c_->linkBody[leg][2];
        const Eigen::Vector3d world =
            vec3(d_->xpos + 3 * b) + mat3(d_->xmat + 9 * b) * Eigen::Vector3d(0.5 * lt, 0, 0);
        sensors_.foot_world_m[leg] =
            headingInv_ * (world - startPos_) + Eigen::Vector3d(0, 0, floor ? startPos_.z() : 0);
        sensors_.foot_trunk_m[leg] = rotT * (world - pos);
    }
    checkState();
}

void MujocoEngine::checkState() {
    const Eigen::Vector3d pos = vec3(d_->xpos + 3 * c_->trunkBody);
    if (!pos.allFinite() || pos.norm() > 100 || sensors_.trunkVel_m_s.norm() > 50)
        blewUp_ = true;
    // MuJoCo resets a diverged state itself (mj_checkPos/Vel/Acc) and only warns.
    for (int w : {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC})
        if (d_->warning[w].number > 0)
            blewUp_ = true;
    for (int b = 1; b < m_->nbody; ++b)
        if (!vec3(d_->xpos + 3 * b).allFinite() || vec3(d_->xpos + 3 * b).norm() > 100)
            blewUp_ = true;
    for (int i = 0; i < m_->nv; ++i)
        if (!std::isfinite(d_->qvel[i]) || std::abs(d_->qvel[i]) > 1e4)
            blewUp_ = true;
    for (int j = 0; j < robot::kJoints; ++j)
        if (!std::isfinite(sensors_.q_rad[j]) || !std::isfinite(sensors_.torque_nm[j]))
            blewUp_ = true;
}

void MujocoEngine::startClock() {
    const Eigen::Vector3d pos = vec3(d_->xpos + 3 * c_->trunkBody);
    const Eigen::Matrix3d rot = mat3(d_->xmat + 9 * c_->trunkBody);
    const double heading = std::atan2(-rot(0, 1), rot(1, 1));
    headingInv_ = Eigen::AngleAxisd(-heading, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    startPos_ = setup_ == Setup::Stand ? pos : Eigen::Vector3d(pos.x(), pos.y(), 0.0);
    time_ = 0;
    stepCount_ = 0;
    blewUp_ = false;
    selfCollision_ = false;
    error_.clear();
    refs_.fill(0.0);
    for (auto& e : fx_.all)
        e->reset(refs_);
    readContacts();
    readSensors();
}

std::vector<BodyBox> MujocoEngine::boxes() const {
    auto box = [&](int body, const Eigen::Vector3d& size, int leg, int part, double mass) {
        const mjtNum* q = d_->xquat + 4 * body;
        return BodyBox{
            size, vec3(d_->xpos + 3 * body), Eigen::Quaterniond(q[0], q[1], q[2], q[3]), leg, part,
            mass};
    };
    const robot::RobotDescription& r = model_.robot;
    const double s = r.linkSection_m;
    const double lengths[3] = {r.coxa.length_m, r.femur.length_m, r.tibia.length_m};
    std::vector<BodyBox> out{box(c_->trunkBody, r.trunkSize_m, -1, 0, 0)};
    for (int leg = 0; leg < robot::kLegs; ++leg)
        if (legMask_[leg])
            for (int part = 0; part < 3; ++part)
                out.push_back(box(c_->linkBody[leg][part], Eigen::Vector3d(lengths[part], s, s),
                                  leg, part, 0));
    for (size_t i = 0; i < c_->addedBody.size(); ++i)
        out.push_back(
            box(c_->addedBody[i], c_->terms.bodies[i].size_m, -1, 3, c_->terms.bodies[i].mass_kg));
    return out;
}

} // namespace

std::unique_ptr<PhysicsEngine> makeMujocoEngine(const SimModel& model, Setup setup, double settle_s,
                                                const LegMask& legs) {
    return std::make_unique<MujocoEngine>(model, setup, settle_s, legs);
}

} // namespace gs::sim
