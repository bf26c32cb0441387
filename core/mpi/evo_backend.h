#pragma once
// The EA's batch evaluation over MPI ranks: Evolution::setBatchEvaluator(MpiBatchEvaluator)
// on rank 0, serveTasks(evaluationHandler(...)) on the others. A task is the run's model key
// and the phenotype as a gait document; the reply is the fitness record (evo_json, doubles
// exact). The results are those of the threaded WorkerPool, bit for bit.
#include "evo/batch_evaluator.h"
#include "evo/fitness.h"
#include "gait/validation.h"
#include "mpi/task_farm.h"

#include <string>

namespace gs::mpi {

class MpiBatchEvaluator : public evo::BatchEvaluator {
public:
    /// `farm` must outlive this object.
    MpiBatchEvaluator(TaskFarm& farm, std::string modelKey);
    std::vector<evo::FitnessResult>
    evaluate(const std::vector<gait::Gait>& gaits,
             std::vector<std::pair<size_t, std::string>>* failures) override;

private:
    TaskFarm& farm_;
    std::string modelKey_;
};

/// Answers evaluation tasks of `modelKey` with one FitnessFunction made by `factory` (on
/// first use). A task of another key fails (the ranks were started with different models).
TaskHandler evaluationHandler(std::string modelKey, evo::FitnessFactory factory,
                              gait::JointRanges ranges);

} // namespace gs::mpi
