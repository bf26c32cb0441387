// The Simulator's API over the model's engine, and the engine factory.
#include "sim/engine.h"
#include "common/error.h"
#include "sim/effects/registry.h"
#include "sim/simulator.h"
#ifdef GS_HAVE_MUJOCO
#include "sim/mujoco/mujoco_effects.h"
#endif

namespace gs::sim {

bool engineAvailable(Engine engine) {
#ifdef GS_HAVE_MUJOCO
    return engine == Engine::Ode || engine == Engine::Mujoco;
#else
    return engine == Engine::Ode;
#endif
}

void selectEngine(SimModel& model, const std::string& name, const std::string& where) {
    const Engine engine = parseEngine(name, where);
    if (!engineAvailable(engine))
        throwInputError("", where,
                        "this build has no MuJoCo engine (CMake did not find libmujoco-dev)", name);
    model.engine = engine;
}

std::string engineCannotExpress(const SimModel& model, const std::string& effect) {
#ifdef GS_HAVE_MUJOCO
    if (model.engine == Engine::Mujoco) {
        const int i = effectIndex(effect);
        if (i >= 0)
            return mujoco::cannotExpress(*effectRegistry()[static_cast<size_t>(i)],
                                         model.effects[static_cast<size_t>(i)], model.step_s());
    }
#else
    (void)model;
    (void)effect;
#endif
    return {};
}

std::unique_ptr<PhysicsEngine> makeEngine(const SimModel& model, Setup setup, double settle_s,
                                          const LegMask& legs) {
    if (model.engine == Engine::Ode)
        return makeOdeEngine(model, setup, settle_s, legs);
#ifdef GS_HAVE_MUJOCO
    return makeMujocoEngine(model, setup, settle_s, legs);
#else
    throwInputError(model.sourceFile, "engine",
                    "this build has no MuJoCo engine (CMake did not find libmujoco-dev); "
                    "install it and rebuild, or use the ode engine",
                    engineName(model.engine));
#endif
}

Simulator::Simulator(const SimModel& model, Setup setup, double settle_s, const LegMask& legs) {
    validateRobot(model.robot);
    engine_ = makeEngine(model, setup, settle_s, legs);
}

Simulator::~Simulator() = default;

void Simulator::reset() {
    engine_->reset();
}
void Simulator::setReferences(const robot::JointArray& refs_deg) {
    engine_->setReferences(refs_deg);
}
void Simulator::step() {
    engine_->step();
}
double Simulator::time_s() const {
    return engine_->time_s();
}
double Simulator::step_s() const {
    return engine_->step_s();
}
const SensorFrame& Simulator::sensors() const {
    return engine_->sensors();
}
const SimModel& Simulator::model() const {
    return engine_->model();
}
Setup Simulator::setup() const {
    return engine_->setup();
}
bool Simulator::blewUp() const {
    return engine_->blewUp();
}
const std::string& Simulator::odeError() const {
    return engine_->fatalError();
}
bool Simulator::selfCollision() const {
    return engine_->selfCollision();
}
const LegMask& Simulator::legs() const {
    return engine_->legs();
}
std::vector<BodyBox> Simulator::boxes() const {
    return engine_->boxes();
}
Engine Simulator::engine() const {
    return engine_->model().engine;
}

} // namespace gs::sim
