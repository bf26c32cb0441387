#pragma once
// Where a batch of phenotypes is evaluated: the threaded WorkerPool by default, or another
// backend (e.g. MPI ranks, core/mpi) plugged into Evolution::setBatchEvaluator. A backend must
// return the results in the order of the gaits and may not depend on how it spreads the work;
// the run's results are then the same for every backend.
#include "evo/fitness.h"

#include <string>
#include <utility>
#include <vector>

namespace gs::evo {

class BatchEvaluator {
public:
    virtual ~BatchEvaluator() = default;
    /// results[i] = fitness of gaits[i]. An evaluation that failed comes back as
    /// failedEvaluation(message) (worker_pool.h) and is listed in `failures` (index, message).
    virtual std::vector<FitnessResult>
    evaluate(const std::vector<gait::Gait>& gaits,
             std::vector<std::pair<size_t, std::string>>* failures) = 0;
};

} // namespace gs::evo
