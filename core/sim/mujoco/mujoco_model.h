#pragma once
// A compiled MuJoCo model (mjModel) of a SimModel in a setup, shared read-only by every
// simulator of that model (one mjData each), with the indices the engine reads.
#include "sim/engine.h"
#include "sim/mujoco/mujoco_effects.h"

#include <array>
#include <memory>
#include <mujoco/mujoco.h>
#include <string>
#include <vector>

namespace gs::sim::mujoco {

/// What a geom is to the engine's sensors.
enum class GeomKind : char { Other, Floor, Trunk, Link, Foot, Self };

struct CompiledModel {
    mjModel* m = nullptr;
    int trunkBody = -1;
    int rootQpos = -1, rootDof = -1; // the trunk's free joint (floor), -1 on the stand
    std::array<std::array<int, 3>, robot::kLegs> linkBody{};
    std::array<int, robot::kJoints> qpos{}, dof{}, actuator{}; // -1: joint not built
    std::vector<GeomKind> geomKind;
    std::vector<int> geomLeg;
    std::vector<int> addedBody;
    ModelTerms terms;
    std::string xml;

    CompiledModel() = default;
    CompiledModel(const CompiledModel&) = delete;
    CompiledModel& operator=(const CompiledModel&) = delete;
    ~CompiledModel();
};

/// The compiled model (from a process-wide cache keyed by modelKey, setup and legs); throws
/// InputError when the model cannot be expressed or compiled.
std::shared_ptr<const CompiledModel> compiledModel(const SimModel& model, Setup setup,
                                                   const LegMask& legs);

/// MuJoCo's error and warning handlers set for the process (errors throw EngineError, warnings
/// are counted in mjData, not printed or logged to a file). Called before any MuJoCo use.
void installMujocoHandlers();

/// A fatal MuJoCo error (mju_error), thrown by the handler.
class MujocoError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace gs::sim::mujoco
