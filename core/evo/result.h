#pragma once
// What a run reports: its status between batches, and the result value at the end.
#include "evo/fitness.h"

#include <cstdint>
#include <string>
#include <vector>

namespace gs::evo {

enum class StopReason {
    NotStarted,
    MaxIterations,
    MaxEvaluations,
    Patience,  // the best did not improve for `patience` iterations
    Cancelled, // the progress callback returned false
};
const char* stopReasonName(StopReason reason); // "max_iterations", ... (checkpoints, CLI)
StopReason stopReasonFromName(const std::string& name);

/// One row of HISTORY.csv, recorded after the initial population and after every batch.
struct HistoryPoint {
    int64_t iteration = 0;   // iterations completed
    int64_t evaluations = 0; // new evaluations so far (cache misses: the work, the budget)
    double bestFitness = 0;  // best ever
    double meanFitness = 0;  // over the current population (finite values only)
    int populationSize = 0;
    double bestSpeed_mps = 0;

    bool operator==(const HistoryPoint&) const = default;
};

/// How often each action happened, and how often the paper's probabilities say it should have:
/// expectedMeetings = Σ Pm, expectedReproductions = Σ Pm·Pr over the iterations.
struct EventCounts {
    int64_t meetings = 0;
    int64_t reproductions = 0;
    int64_t fights = 0;
    int64_t clones = 0; // no meeting: clone + mutant
    double expectedMeetings = 0;
    double expectedReproductions = 0;

    bool operator==(const EventCounts&) const = default;
};

/// Where a run stands (Evolution::status()): what the studio and the CLI show between batches.
struct EvolutionStatus {
    int64_t iterations = 0;
    int64_t evaluations = 0;
    int64_t simulations = 0;
    int populationSize = 0;
    int maxPopulation = 0;
    int64_t maxIterations = 0;  // 0: no limit
    int64_t maxEvaluations = 0; // 0: no limit (compared with `simulations`)
    FitnessResult best;
    double meanFitness = 0;
    /// 0..1, the larger of iterations/maxIterations and simulations/maxEvaluations.
    double fractionDone = 0;
};

struct ScoredGait {
    gait::Gait gait;
    FitnessResult fitness;
};

struct EvolutionResult {
    gait::Gait best; // phenotype-level gait, rules and cycle length of the run
    FitnessResult bestFitness;
    int64_t evaluations = 0; // fitness requests (initial population, offspring, mutants)
    int64_t simulations = 0; // requests not answered by the cache (actually simulated)
    int64_t iterations = 0;
    std::vector<ScoredGait> finalPopulation; // best first (ties: older first)
    std::vector<HistoryPoint> history;
    EventCounts events;
    StopReason stopReason = StopReason::NotStarted;
    std::vector<std::string> warnings;
};

/// A hash of everything deterministic in a result (best, counters, history, events, final
/// population), as 16 hex digits: equal for any thread count and after checkpoint/resume.
std::string resultFingerprint(const EvolutionResult& result);

} // namespace gs::evo
