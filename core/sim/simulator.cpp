// The ODE engine (sim/engine.h): the world of simulator_impl.h behind the engine interface.
#include "sim/ode_thread.h"
#include "sim/simulator_impl.h"

namespace gs::sim {

using namespace detail;

class OdeEngine final : public PhysicsEngine {
public:
    OdeEngine(const SimModel& model, Setup setup, double settle_s, const LegMask& legs)
        : impl_(std::make_unique<Simulator::Impl>(model, setup, settle_s, legs)) {
        try {
            impl_->build();
            impl_->settle();
        } catch (const OdeError& e) {
            impl_->odeError = e.what(); // the interrupted world is not torn down
            resetOdeThreadData();
            throw;
        }
        impl_->startClock();
    }

    void reset() override {
        impl_->restore();
        impl_->startClock();
    }
    void setReferences(const robot::JointArray& refs_deg) override { impl_->refs_deg = refs_deg; }
    void step() override;

    double time_s() const override { return impl_->time; }
    double step_s() const override { return impl_->h; }
    const SensorFrame& sensors() const override { return impl_->sensors; }
    const SimModel& model() const override { return impl_->model; }
    Setup setup() const override { return impl_->setup; }
    bool blewUp() const override { return impl_->blewUp; }
    const std::string& fatalError() const override { return impl_->odeError; }
    bool selfCollision() const override { return impl_->selfCollision; }
    const LegMask& legs() const override { return impl_->legMask; }
    std::vector<BodyBox> boxes() const override;

private:
    std::unique_ptr<Simulator::Impl> impl_;
};

void OdeEngine::step() {
    Simulator::Impl& s = *impl_;
    if (s.blewUp)
        return;
    // The clock advances first so that the sensors read inside rawStep (when an effect drives
    // a joint, for its update) carry this step's time and need not be read a second time.
    s.time = static_cast<double>(++s.stepCount) * s.h;
    try {
        s.rawStep();
        if (s.stepCount % kSelfCollisionEvery == 0)
            s.checkSelfCollision();
    } catch (const OdeError& e) { // one failed simulation, not an aborted process
        s.blewUp = true;
        s.odeError = e.what();
        resetOdeThreadData();
        return;
    }
    if (!s.hasDrives)
        s.readSensors();
}

std::vector<BodyBox> OdeEngine::boxes() const {
    std::vector<BodyBox> out;
    for (const Link& l : impl_->links) {
        const dReal* p = dBodyGetPosition(l.body);
        const dReal* q = dBodyGetQuaternion(l.body);
        BodyBox b;
        b.size_m = l.size_m;
        b.position_m = Eigen::Vector3d(p[0], p[1], p[2]);
        b.orientation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
        b.leg = l.leg;
        b.part = l.part;
        out.push_back(b);
    }
    for (const ExtraBody& e : impl_->extraBodies) {
        const dReal* p = dBodyGetPosition(e.body);
        const dReal* q = dBodyGetQuaternion(e.body);
        out.push_back({e.size_m, Eigen::Vector3d(p[0], p[1], p[2]),
                       Eigen::Quaterniond(q[0], q[1], q[2], q[3]), -1, 3, e.mass_kg});
    }
    return out;
}

std::unique_ptr<PhysicsEngine> makeOdeEngine(const SimModel& model, Setup setup, double settle_s,
                                             const LegMask& legs) {
    return std::make_unique<OdeEngine>(model, setup, settle_s, legs);
}

} // namespace gs::sim
