#pragma once
// A task farm over MPI ranks. Rank 0 hands out tasks (opaque strings) to the other ranks, one
// at a time per rank, and returns the replies in task order; which rank answered a task never
// shows in the result. Every rank but 0 sits in serveTasks().
//
// Failures: MPI_ERRORS_RETURN is set (Session), so a failed send or receive marks its rank
// dead; a rank whose job takes longer than the timeout is considered dead too (a killed
// process gives no error on the shared-memory and TCP transports of Open MPI 4.1). Its job is
// re-issued to the other ranks, or answered by rank 0 itself when none is left, and the event
// is reported ("rank 2 stopped answering; its 1 evaluation re-issued"). Whether the processes
// survive a dead rank at all is the launcher's business: Open MPI's mpirun aborts the job
// unless started with --enable-recovery (see README.md, "Running on several machines").
#include "mpi/session.h"

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace gs::mpi {

struct Reply {
    bool ok = true;   // false: the handler threw; `text` is its message
    std::string text; // the handler's answer
};

/// Answers one task. Must be a pure function of the task text (any rank may be asked).
using TaskHandler = std::function<std::string(const std::string& task)>;

struct FarmOptions {
    /// A job running longer than max(timeout_s, 20 × the slowest job so far) marks its rank
    /// as dead.
    double timeout_s = 60;
    std::string unit = "evaluation"; // what a task is called in messages
    /// Polled while waiting; returning true throws FarmAborted (e.g. SIGTERM from mpirun).
    std::function<bool()> abortRequested;
    /// Where failure reports go (default: a line on stderr).
    std::function<void(const std::string&)> log;
};

/// Thrown by TaskFarm::run when abortRequested() said so; no reply of the call is returned.
class FarmAborted : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class TaskFarm {
public:
    /// On rank 0. `local` answers tasks on rank 0 when there is no worker rank (mpirun -n 1) or
    /// none is left.
    TaskFarm(const Session& session, FarmOptions options, TaskHandler local);
    ~TaskFarm();
    TaskFarm(const TaskFarm&) = delete;
    TaskFarm& operator=(const TaskFarm&) = delete;

    /// replies[i] answers tasks[i].
    std::vector<Reply> run(const std::vector<std::string>& tasks);

    int liveWorkers() const;
    const std::vector<int>& lostRanks() const { return lost_; }
    int64_t tasksAnswered(int rank) const; // rank 0: answered locally

    /// Sends every worker rank the stop message (serveTasks returns); called by the destructor.
    void stop();

private:
    struct Worker {
        int rank = 0;
        bool alive = true;
        bool busy = false;
        uint64_t id = 0; // of the outstanding task
        size_t task = 0; // its index in the current run() call
        std::chrono::steady_clock::time_point sent;
        std::vector<char> message; // kept alive while the send is in flight
        int64_t answered = 0;
    };

    bool issue(Worker& w, size_t index, const std::string& task); // false: the rank is lost
    void lose(Worker& w, const std::string& why, std::vector<size_t>& pending);
    // The steps of one round of run(): each returns whether anything happened.
    bool handOut(const std::vector<std::string>& tasks, std::vector<size_t>& pending);
    void answerLocally(const std::vector<std::string>& tasks, std::vector<size_t>& pending,
                       std::vector<Reply>& replies, size_t& done);
    bool collectReply(std::vector<size_t>& pending, std::vector<Reply>& replies,
                      std::vector<char>& buffer, size_t& done);
    void checkRanks(std::vector<size_t>& pending);
    double timeout() const;
    Worker* workerOf(int rank);

    struct Requests; // the MPI_Request of each worker's send (mpi.h stays out of this header)
    std::unique_ptr<Requests> requests_;
    FarmOptions options_;
    TaskHandler local_;
    std::vector<Worker> workers_;
    std::vector<int> lost_;
    uint64_t nextId_ = 1;
    double slowest_s_ = 0;
    int64_t answeredLocally_ = 0;
    bool stopped_ = false;
};

/// On every rank but 0: answers tasks until rank 0 stops the farm (or SIGTERM, see
/// Session::catchTermination). A handler exception goes back as a failed Reply. Returns the
/// number of tasks answered.
///
/// Test hook: with GS_MPI_TEST_KILL_RANK=r and GS_MPI_TEST_KILL_AFTER=k in the environment,
/// rank r answers k tasks and then, on receiving the next one, dies (SIGKILL), or stops
/// answering tasks with GS_MPI_TEST_KILL_MODE=hang (it still leaves on the stop message).
int64_t serveTasks(const Session& session, const TaskHandler& handler);

} // namespace gs::mpi
