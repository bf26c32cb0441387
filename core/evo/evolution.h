#pragma once
// The population-level evolutionary algorithm of the paper (section 4.1).
//
// A random initial population of random size 2..Mp−1 (plus the seed gaits). Each iteration
// draws two distinct individuals; with Pm = Cp/Mp they MEET: with Pr = 1 − Cp/Mp they
// REPRODUCE (two-point column crossover, two offspring join), otherwise they FIGHT (the one with
// lower fitness is removed; on a tie the second drawn). If they do not meet, the first is CLONED
// and MUTATED: the original stays and a mutated copy joins (population +1). The expected change
// 1 + p − 3p² (p = Cp/Mp) vanishes at p = (1 + √13)/6 ≈ 0.77: the population settles there.
//
// Deviation from the strictly sequential loop, for parallel and deterministic evaluation:
// iterations are processed in batches of `batchSize` (independent of the thread count). The
// batch's pairs and actions are drawn one after another from the run's Rng using the current
// projected population size Cp (every drawn action counted) for Pm and Pr; pairs are drawn from
// the individuals alive at the batch start and not yet removed by a fight of the same batch —
// fights only involve evaluated individuals, so their outcome is known while drawing and no
// drawn action ever has to be skipped. The only difference to the sequential loop: offspring
// made within a batch can be picked from the next batch on. Then the new individuals are
// evaluated in parallel (cache first), and the batch is committed in order. A batch ends early
// when fewer than two such individuals remain. Stop conditions and the progress callback are
// checked between batches only; a batch is never shortened by a limit.
#include "common/progress.h"
#include "evo/batch_evaluator.h"
#include "evo/cache.h"
#include "evo/config.h"
#include "evo/fitness.h"
#include "evo/result.h"
#include "evo/state.h"

#include <memory>
#include <string>

namespace gs::evo {

class WorkerPool;

class Evolution {
public:
    /// Validates the config (gs::InputError). `modelKey` names everything the fitness depends on
    /// besides the phenotype (robot, model parameters, simulated time); part of the cache key.
    Evolution(EvolutionConfig config, FitnessFactory factory, std::string modelKey);

    /// Runs until a stop condition (or cancel) and returns the result. May be called again to
    /// continue, e.g. after setLimits(); the initial population is made on the first call.
    /// `progress` is called after each batch (stage "evolve"; done: new evaluations, total:
    /// maxEvaluations or 0, fraction: status().fractionDone, best: the best fitness); false
    /// cancels at that batch boundary. status() tells the rest (population, best speed, ...).
    EvolutionResult run(const ProgressCallback& progress = {});

    /// Writes the full state as JSON (atomically): config, population with fitness, Rng state,
    /// counters, history, best, cache. Resuming continues exactly as an uninterrupted run.
    void saveCheckpoint(const std::string& path) const;
    /// Throws gs::InputError naming the file and key; also when `modelKey` differs from the
    /// checkpoint's (the cached fitness values belong to another model — seed a new run with
    /// the gaits instead).
    static Evolution resume(const std::string& path, FitnessFactory factory, std::string modelKey);

    /// New stop limits (e.g. a higher maxEvaluations after resuming); 0 disables one.
    void setLimits(int64_t maxIterations, int64_t maxEvaluations, int64_t patience);
    /// Results do not depend on the thread count, so it may change between runs.
    void setThreads(int threads);
    /// Evaluates the batches with `backend` instead of a WorkerPool of config().threads (null:
    /// back to the pool). Results do not depend on it. Not saved in checkpoints.
    void setBatchEvaluator(std::shared_ptr<BatchEvaluator> backend) {
        backend_ = std::move(backend);
    }

    const EvolutionConfig& config() const { return config_; }
    const std::string& modelKey() const { return cache_.modelKey(); }
    const EvolutionState& state() const { return state_; }
    const EvaluationCache& cache() const { return cache_; }
    /// The current state as a result value (valid at any time between runs).
    EvolutionResult result() const;
    /// Counters, limits and the best so far (valid at any time, also inside the callback).
    EvolutionStatus status() const;

private:
    Evolution(EvolutionConfig config, FitnessFactory factory, EvaluationCache cache,
              EvolutionState state);

    void initialise(BatchEvaluator& pool);
    void runBatch(BatchEvaluator& pool);
    /// The batch's outcome becomes the state: survivors in their order, then the newborns.
    void commitBatch(const std::vector<bool>& removed, std::vector<Individual>& newborns,
                     int64_t projected, int done, const EventCounts& events, const Rng& rng);
    void evaluate(std::vector<Individual>& individuals, BatchEvaluator& pool);
    void recordHistory();
    StopReason limitReached() const;
    gait::Gait phenotypeOf(const Individual& individual, const std::string& name) const;

    EvolutionConfig config_;
    FitnessFactory factory_;
    EvaluationCache cache_;
    EvolutionState state_;
    std::shared_ptr<BatchEvaluator> backend_;
};

} // namespace gs::evo
