#pragma once
// A fixed pool of worker threads, each with its own FitnessFunction. evaluate() hands out a list
// of gaits and returns their results in the same order, whatever the number of threads.
#include "evo/batch_evaluator.h"
#include "evo/fitness.h"

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace gs::evo {

class WorkerPool : public BatchEvaluator {
public:
    /// `threads` >= 1; the factory is called `threads` times on the calling thread. With one
    /// thread the work runs on the calling thread.
    WorkerPool(int threads, const FitnessFactory& factory);
    ~WorkerPool() override;
    WorkerPool(const WorkerPool&) = delete;
    WorkerPool& operator=(const WorkerPool&) = delete;

    int threads() const { return static_cast<int>(functions_.size()); }

    /// results[i] = evaluate(gaits[i]). An exception thrown by a FitnessFunction becomes an
    /// unfit result (fitness −inf, infeasible, reason "evaluation failed: ...") and is listed in
    /// `failures` (index, message).
    std::vector<FitnessResult>
    evaluate(const std::vector<gait::Gait>& gaits,
             std::vector<std::pair<size_t, std::string>>* failures) override;

private:
    void workerLoop(size_t worker);
    void runJobs(size_t worker);

    std::vector<std::unique_ptr<FitnessFunction>> functions_;
    std::vector<std::thread> threads_;

    std::mutex mutex_;
    std::condition_variable wake_;
    std::condition_variable done_;
    uint64_t generation_ = 0;
    bool stopping_ = false;
    size_t busy_ = 0;

    // The current job list (valid while a generation runs).
    const std::vector<gait::Gait>* gaits_ = nullptr;
    std::vector<FitnessResult>* results_ = nullptr;
    std::vector<std::string>* errors_ = nullptr;
    size_t next_ = 0; // guarded by mutex_
};

/// The result recorded for a gait whose evaluation threw.
FitnessResult failedEvaluation(const std::string& message);

} // namespace gs::evo
