#include "evo/worker_pool.h"

#include <limits>
#include <stdexcept>

namespace gs::evo {

FitnessResult failedEvaluation(const std::string& message) {
    FitnessResult r;
    r.fitness = -std::numeric_limits<double>::infinity();
    r.feasible = false;
    r.reason = "evaluation failed: " + message;
    return r;
}

WorkerPool::WorkerPool(int threads, const FitnessFactory& factory) {
    if (threads < 1)
        throw std::invalid_argument("WorkerPool: at least one thread");
    if (!factory)
        throw std::invalid_argument("WorkerPool: no fitness factory");
    for (int i = 0; i < threads; ++i) {
        functions_.push_back(factory());
        if (!functions_.back())
            throw std::invalid_argument("WorkerPool: the fitness factory returned null");
    }
    if (threads > 1)
        for (size_t i = 0; i < functions_.size(); ++i)
            threads_.emplace_back([this, i] { workerLoop(i); });
}

WorkerPool::~WorkerPool() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stopping_ = true;
    }
    wake_.notify_all();
    for (auto& t : threads_)
        t.join();
}

void WorkerPool::runJobs(size_t worker) {
    FitnessFunction& f = *functions_[worker];
    while (true) {
        size_t job = 0;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (next_ >= gaits_->size())
                return;
            job = next_++;
        }
        // Each job writes only its own slots: no lock needed for the results.
        try {
            (*results_)[job] = f.evaluate((*gaits_)[job]);
        } catch (const std::exception& e) {
            (*errors_)[job] = e.what()[0] ? e.what() : "exception";
        } catch (...) {
            (*errors_)[job] = "unknown exception";
        }
    }
}

void WorkerPool::workerLoop(size_t worker) {
    uint64_t seen = 0;
    while (true) {
        {
            std::unique_lock<std::mutex> lock(mutex_);
            wake_.wait(lock, [&] { return stopping_ || generation_ != seen; });
            if (stopping_)
                return;
            seen = generation_;
        }
        runJobs(worker);
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (--busy_ == 0)
                done_.notify_all();
        }
    }
}

std::vector<FitnessResult>
WorkerPool::evaluate(const std::vector<gait::Gait>& gaits,
                     std::vector<std::pair<size_t, std::string>>* failures) {
    std::vector<FitnessResult> results(gaits.size());
    std::vector<std::string> errors(gaits.size());
    if (!gaits.empty()) {
        std::unique_lock<std::mutex> lock(mutex_);
        gaits_ = &gaits;
        results_ = &results;
        errors_ = &errors;
        next_ = 0;
        if (threads_.empty()) {
            lock.unlock();
            runJobs(0);
        } else {
            busy_ = threads_.size();
            ++generation_;
            wake_.notify_all();
            done_.wait(lock, [&] { return busy_ == 0; });
        }
    }
    for (size_t i = 0; i < gaits.size(); ++i) {
        if (errors[i].empty())
            continue;
        results[i] = failedEvaluation(errors[i]);
        if (failures)
            failures->emplace_back(i, errors[i]);
    }
    return results;
}

} // namespace gs::evo
