#pragma once
// The project value behind a `.gaitstudio` file (docs/project-format.md): the model (robot
// embedded), the gaits, the measurement data sets (paths), and the results of evolution runs
// and identifications. Plain C++; reading validates and throws gs::InputError naming the file
// and key, so a broken file never reaches the project in memory.
#include "common/json_util.h"
#include "evaluation/cross_engine.h"
#include "evo/result.h"
#include "gait/gait.h"
#include "sim/model.h"

#include <string>
#include <vector>

namespace gs::studio {

inline constexpr const char* kProjectFormat = "gaitstudio-project";
inline constexpr int kProjectVersion = 1;

/// One finished (or cancelled) evolution run kept in the project.
struct EvolutionRecord {
    std::string label; // "stage 6, seed 3"
    std::string stage; // preset name, "" for custom
    uint64_t seed = 1;
    int maxPopulation = 0;
    double cycleTime_s = 1.6;
    int64_t evaluations = 0;
    std::string stopReason;
    std::vector<evo::HistoryPoint> history;
    gait::Gait best;
    double bestSpeed_mps = 0;
    double bestFitness = 0;
    bool bestFeasible = false;
    sim::Engine engine = sim::Engine::Ode; // the engine the run evolved on
    /// The best gait re-simulated on the other engine (`done` false: not checked, and why).
    evaluation::CrossEngineCheck crossEngine;

    bool operator==(const EvolutionRecord&) const = default;
};

/// An identification result: parameter estimates of a model against a data set.
struct IdentificationRecord {
    std::string dataset; // path as in `datasets`
    std::vector<std::string> effects;
    std::vector<std::pair<std::string, double>> parameters;
    double errorBefore = 0, errorAfter = 0;

    bool operator==(const IdentificationRecord&) const = default;
};

struct Project {
    std::string name = "Untitled";
    sim::SimModel model;
    std::vector<gait::Gait> gaits;
    int currentGait = 0;
    std::vector<std::string> datasets; // absolute in memory; written relative when possible
    std::vector<EvolutionRecord> evolution;
    std::vector<IdentificationRecord> identification;

    bool operator==(const Project& other) const;
};

/// The newcomer's project: the bundled Ragno with the hand-designed tripod and the crawl.
Project defaultProject();

/// `folder` resolves relative data-set paths (the project file's folder).
Project parseProject(const std::string& text, const std::string& sourceName,
                     const std::string& folder);
Project loadProject(const std::string& path);
/// The file text; data-set paths under `folder` are written relative to it.
std::string projectToText(const Project& project, const std::string& folder);
/// Writes atomically (gs::writeFileAtomically).
void saveProject(const Project& project, const std::string& path);

} // namespace gs::studio
