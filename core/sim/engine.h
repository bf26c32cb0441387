#pragma once
// The physics engine behind a Simulator: the world built from a SimModel (robot, base
// parameters, servo models, effects), stepped, its sensors read, its feasibility signals
// reported. Simulator (sim/simulator.h) is what everybody uses; it owns one engine, chosen by
// SimModel::engine. The ODE engine is simulator_*.cpp, the MuJoCo engine sim/mujoco/ (built
// when CMake finds MuJoCo: GS_HAVE_MUJOCO).
#include "sim/model.h"
#include "sim/sensors.h"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace gs::sim {

/// A box of the robot for drawing: size and pose in the world.
struct BodyBox {
    Eigen::Vector3d size_m;
    Eigen::Vector3d position_m;
    Eigen::Quaterniond orientation;
    int leg = -1;       // -1 trunk, 0..5 legs
    int part = 0;       // 0 trunk / coxa, 1 femur, 2 tibia, 3 a body an effect adds (payload)
    double mass_kg = 0; // part 3 only: its mass
};

/// Which legs to build. On the stand the legs do not interact (the trunk is clamped), so an
/// experiment that moves one leg need only simulate that leg; on the floor all legs are built.
using LegMask = std::array<bool, robot::kLegs>;
constexpr LegMask kAllLegs{true, true, true, true, true, true};

/// One engine's world. Built (and settled) by its factory; the Simulator's API, one to one.
class PhysicsEngine {
public:
    virtual ~PhysicsEngine() = default;
    virtual void reset() = 0;
    virtual void setReferences(const robot::JointArray& refs_deg) = 0;
    virtual void step() = 0;
    virtual double time_s() const = 0;
    virtual double step_s() const = 0;
    virtual const SensorFrame& sensors() const = 0;
    virtual const SimModel& model() const = 0;
    virtual Setup setup() const = 0;
    virtual bool blewUp() const = 0;
    /// The engine's message when a fatal error ended the simulation ("" otherwise).
    virtual const std::string& fatalError() const = 0;
    virtual bool selfCollision() const = 0;
    virtual const LegMask& legs() const = 0;
    virtual std::vector<BodyBox> boxes() const = 0;
};

/// The engine of `model.engine`, built and settled; throws InputError for an unusable model
/// or an engine this build lacks.
std::unique_ptr<PhysicsEngine> makeEngine(const SimModel& model, Setup setup, double settle_s,
                                          const LegMask& legs);
std::unique_ptr<PhysicsEngine> makeOdeEngine(const SimModel& model, Setup setup, double settle_s,
                                             const LegMask& legs);
#ifdef GS_HAVE_MUJOCO
std::unique_ptr<PhysicsEngine> makeMujocoEngine(const SimModel& model, Setup setup, double settle_s,
                                                const LegMask& legs);
#endif

/// Why the model's engine cannot express `effect` enabled with its settings in `model` ("" if
/// it can): the MuJoCo engine has no counterpart of an effect that takes over a hinge's drive.
std::string engineCannotExpress(const SimModel& model, const std::string& effect);

/// Whether this build has the engine (ODE always; MuJoCo when CMake found it).
bool engineAvailable(Engine engine);

/// Puts `model` on the engine `name` ("ode", "mujoco"), as asked by the option or key `where`;
/// InputError for an unknown name or an engine this build lacks (naming its Debian package).
void selectEngine(SimModel& model, const std::string& name, const std::string& where);

} // namespace gs::sim
