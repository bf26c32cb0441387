#pragma once
// The complete mutable state of a run between two batches — everything a checkpoint holds
// besides the configuration and the evaluation cache.
#include "common/rng.h"
#include "evo/result.h"
#include "gait/genotype.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace gs::evo {

struct Individual {
    uint64_t id = 0;  // unique within a run, in order of birth
    int64_t born = 0; // iteration that produced it (0: initial population)
    gait::Genotype genotype;
    std::string phenotypeKey; // gait::phenotypeKey of its phenotype
    FitnessResult fitness;
};

struct EvolutionState {
    bool initialised = false; // the initial population exists and is evaluated
    Rng::State rng{};
    uint64_t nextId = 1;
    int64_t iterations = 0;
    int64_t evaluations = 0;   // fitness requests
    int64_t simulations = 0;   // requests the cache could not answer
    int64_t bestIteration = 0; // the iteration whose offspring last improved the best
    int64_t failedEvaluations = 0;
    std::vector<Individual> population;
    std::optional<Individual> best; // best ever evaluated (first of equals)
    EventCounts events;
    std::vector<HistoryPoint> history;
    std::vector<std::string> warnings;
    StopReason stopReason = StopReason::NotStarted;
};

} // namespace gs::evo
