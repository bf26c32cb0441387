#include "common/task_pool.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace gs {

namespace {

struct Job {
    size_t n = 0;
    int maxSlots = 1;
    const std::function<void(size_t, int)>* fn = nullptr;
    std::atomic<size_t> next{0};
    int slotsTaken = 1; // slot 0 is the caller's; guarded by the pool's mutex
    int helpersActive = 0;
    std::exception_ptr error;
    std::mutex errorMutex;

    // Runs indices until none are left; returns when this thread's share is done.
    void work(int slot) {
        for (size_t i = next++; i < n; i = next++) {
            try {
                (*fn)(i, slot);
            } catch (...) {
                std::lock_guard<std::mutex> lock(errorMutex);
                if (!error)
                    error = std::current_exception();
            }
        }
    }
    bool exhausted() const { return next.load() >= n; }
};

class TaskPool {
public:
    ~TaskPool() {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            stop_ = true;
        }
        wake_.notify_all();
        for (auto& t : threads_)
            t.join();
    }

    void run(size_t n, int threads, const std::function<void(size_t, int)>& fn) {
        auto job = std::make_shared<Job>();
        job->n = n;
        job->maxSlots = threads;
        job->fn = &fn;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            while (static_cast<int>(threads_.size()) < std::min(threads - 1, kMaxThreads))
                threads_.emplace_back([this] { workerLoop(); });
            open_.push_back(job);
        }
        wake_.notify_all();
        job->work(0);
        std::unique_lock<std::mutex> lock(mutex_);
        close(job);
        done_.wait(lock, [&] { return job->helpersActive == 0; });
        lock.unlock();
        if (job->error)
            std::rethrow_exception(job->error);
    }

    int threadCount() {
        std::lock_guard<std::mutex> lock(mutex_);
        return static_cast<int>(threads_.size());
    }

private:
    static constexpr int kMaxThreads = 256;

    void close(const std::shared_ptr<Job>& job) {
        open_.erase(std::remove(open_.begin(), open_.end(), job), open_.end());
    }

    // A job this worker may join: work left and a slot free. Full or finished jobs leave the
    // list. Called with the mutex held.
    std::shared_ptr<Job> takeJob(int* slot) {
        while (!open_.empty()) {
            std::shared_ptr<Job> job = open_.front();
            if (job->exhausted() || job->slotsTaken >= job->maxSlots) {
                open_.pop_front();
                continue;
            }
            *slot = job->slotsTaken++;
            ++job->helpersActive;
            if (job->slotsTaken >= job->maxSlots)
                open_.pop_front();
            return job;
        }
        return nullptr;
    }

    void workerLoop() {
        std::unique_lock<std::mutex> lock(mutex_);
        for (;;) {
            int slot = 0;
            std::shared_ptr<Job> job;
            wake_.wait(lock, [&] { return stop_ || (job = takeJob(&slot)) != nullptr; });
            if (!job)
                return; // stopping
            lock.unlock();
            job->work(slot);
            lock.lock();
            if (--job->helpersActive == 0)
                done_.notify_all();
        }
    }

    std::mutex mutex_;
    std::condition_variable wake_;
    std::condition_variable done_;
    std::deque<std::shared_ptr<Job>> open_;
    std::vector<std::thread> threads_;
    bool stop_ = false;
};

TaskPool& pool() {
    static TaskPool instance;
    return instance;
}

} // namespace

void runOnTaskPool(size_t n, int threads, const std::function<void(size_t, int)>& fn) {
    threads = std::max(1, std::min<int>(threads, static_cast<int>(std::min<size_t>(n, 1 << 20))));
    if (threads <= 1) {
        for (size_t i = 0; i < n; ++i)
            fn(i, 0);
        return;
    }
    pool().run(n, threads, fn);
}

int taskPoolThreadCount() {
    return pool().threadCount();
}

} // namespace gs
