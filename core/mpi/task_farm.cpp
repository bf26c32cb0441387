#include "mpi/task_farm.h"

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mpi.h>
#include <thread>

namespace gs::mpi {

namespace {

constexpr int kTaskTag = 11;
constexpr int kReplyTag = 12;
constexpr int kStopTag = 13;
constexpr auto kIdlePoll = std::chrono::microseconds(500);

// Wire format. Task: uint64 id, then the task text. Reply: uint64 id, uint8 ok, then the text.
std::vector<char> packTask(uint64_t id, const std::string& text) {
    std::vector<char> m(sizeof id + text.size());
    std::memcpy(m.data(), &id, sizeof id);
    std::memcpy(m.data() + sizeof id, text.data(), text.size());
    return m;
}

std::vector<char> packReply(uint64_t id, bool ok, const std::string& text) {
    std::vector<char> m(sizeof id + 1 + text.size());
    std::memcpy(m.data(), &id, sizeof id);
    m[sizeof id] = ok ? 1 : 0;
    std::memcpy(m.data() + sizeof id + 1, text.data(), text.size());
    return m;
}

// Receives the message `status` announced; false on an MPI error.
bool receive(const MPI_Status& status, std::vector<char>& out) {
    int count = 0;
    if (MPI_Get_count(&status, MPI_BYTE, &count) != MPI_SUCCESS || count < 0)
        return false;
    out.resize(static_cast<size_t>(count));
    return MPI_Recv(out.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
                    MPI_STATUS_IGNORE) == MPI_SUCCESS;
}

std::string plural(size_t n, const std::string& unit) {
    return std::to_string(n) + " " + unit + (n == 1 ? "" : "s");
}

long envNumber(const char* name, long fallback) {
    const char* v = std::getenv(name);
    return v && *v ? std::strtol(v, nullptr, 10) : fallback;
}

} // namespace

struct TaskFarm::Requests {
    std::vector<MPI_Request> send;
};

TaskFarm::TaskFarm(const Session& session, FarmOptions options, TaskHandler local)
    : requests_(std::make_unique<Requests>()), options_(std::move(options)),
      local_(std::move(local)) {
    if (!session.isRoot())
        throw std::logic_error("TaskFarm: only rank 0 hands out tasks");
    if (!options_.log)
        options_.log = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
    for (int r = 1; r < session.size(); ++r) {
        Worker w;
        w.rank = r;
        workers_.push_back(std::move(w));
    }
    requests_->send.assign(workers_.size(), MPI_REQUEST_NULL);
}

TaskFarm::~TaskFarm() {
    stop();
}

int TaskFarm::liveWorkers() const {
    return static_cast<int>(
        std::count_if(workers_.begin(), workers_.end(), [](const Worker& w) { return w.alive; }));
}

int64_t TaskFarm::tasksAnswered(int rank) const {
    if (rank == 0)
        return answeredLocally_;
    for (const Worker& w : workers_)
        if (w.rank == rank)
            return w.answered;
    return 0;
}

TaskFarm::Worker* TaskFarm::workerOf(int rank) {
    for (Worker& w : workers_)
        if (w.rank == rank)
            return &w;
    return nullptr;
}

double TaskFarm::timeout() const {
    return std::max(options_.timeout_s, 20.0 * slowest_s_);
}

bool TaskFarm::issue(Worker& w, size_t index, const std::string& task) {
    MPI_Request& request = requests_->send[static_cast<size_t>(w.rank - 1)];
    w.id = nextId_++;
    w.task = index;
    w.message = packTask(w.id, task);
    w.sent = std::chrono::steady_clock::now();
    const int rc = MPI_Isend(w.message.data(), static_cast<int>(w.message.size()), MPI_BYTE, w.rank,
                             kTaskTag, MPI_COMM_WORLD, &request);
    w.busy = rc == MPI_SUCCESS;
    if (rc != MPI_SUCCESS) {
        request = MPI_REQUEST_NULL;
        w.alive = false;
        lost_.push_back(w.rank);
        options_.log("rank " + std::to_string(w.rank) + " failed (" + errorText(rc) + "); its " +
                     plural(1, options_.unit) + " re-issued");
    }
    return w.busy;
}

void TaskFarm::lose(Worker& w, const std::string& why, std::vector<size_t>& pending) {
    MPI_Request& request = requests_->send[static_cast<size_t>(w.rank - 1)];
    if (request != MPI_REQUEST_NULL) {
        MPI_Cancel(&request);
        MPI_Request_free(&request);
        request = MPI_REQUEST_NULL;
    }
    const size_t outstanding = w.busy ? 1 : 0;
    if (w.busy)
        pending.insert(pending.begin(), w.task);
    w.busy = false;
    w.alive = false;
    lost_.push_back(w.rank);
    std::string line = "rank " + std::to_string(w.rank) + " " + why + "; its " +
                       plural(outstanding, options_.unit) + " re-issued";
    if (liveWorkers() == 0)
        line += " (no worker rank left: rank 0 answers the rest itself)";
    options_.log(line);
}

bool TaskFarm::handOut(const std::vector<std::string>& tasks, std::vector<size_t>& pending) {
    bool progressed = false;
    for (Worker& w : workers_) {
        if (!w.alive || w.busy || pending.empty())
            continue;
        const size_t index = pending.front();
        pending.erase(pending.begin());
        if (!issue(w, index, tasks[index]))
            pending.insert(pending.begin(), index);
        progressed = true;
    }
    return progressed;
}

void TaskFarm::answerLocally(const std::vector<std::string>& tasks, std::vector<size_t>& pending,
                             std::vector<Reply>& replies, size_t& done) {
    while (!pending.empty()) {
        const size_t index = pending.front();
        pending.erase(pending.begin());
        try {
            replies[index] = {true, local_(tasks[index])};
        } catch (const std::exception& e) {
            replies[index] = {false, e.what()[0] ? e.what() : "exception"};
        }
        ++answeredLocally_;
        ++done;
        if (options_.abortRequested && options_.abortRequested() && done < tasks.size())
            throw FarmAborted("stopped while answering " +
                              plural(tasks.size() - done, options_.unit) + " locally");
    }
}

bool TaskFarm::collectReply(std::vector<size_t>& pending, std::vector<Reply>& replies,
                            std::vector<char>& buffer, size_t& done) {
    int flag = 0;
    MPI_Status status;
    if (MPI_Iprobe(MPI_ANY_SOURCE, kReplyTag, MPI_COMM_WORLD, &flag, &status) != MPI_SUCCESS ||
        !flag)
        return false;
    Worker* w = workerOf(status.MPI_SOURCE);
    const bool received = receive(status, buffer);
    uint64_t id = 0;
    if (received && buffer.size() >= sizeof id + 1)
        std::memcpy(&id, buffer.data(), sizeof id);
    if (w && w->alive && !received) {
        lose(*w, "failed while replying", pending);
    } else if (w && w->alive && w->busy && id == w->id) { // else: stale, dropped
        MPI_Request& request = requests_->send[static_cast<size_t>(w->rank - 1)];
        if (request != MPI_REQUEST_NULL)
            MPI_Wait(&request, MPI_STATUS_IGNORE);
        request = MPI_REQUEST_NULL;
        const double took =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - w->sent).count();
        slowest_s_ = std::max(slowest_s_, took);
        replies[w->task] = {buffer[sizeof id] != 0,
                            std::string(buffer.begin() + sizeof id + 1, buffer.end())};
        w->busy = false;
        ++w->answered;
        ++done;
    }
    return true;
}

// Failed sends and silent ranks.
void TaskFarm::checkRanks(std::vector<size_t>& pending) {
    const auto now = std::chrono::steady_clock::now();
    for (Worker& w : workers_) {
        if (!w.alive || !w.busy)
            continue;
        MPI_Request& request = requests_->send[static_cast<size_t>(w.rank - 1)];
        if (request != MPI_REQUEST_NULL) {
            int sent = 0;
            const int rc = MPI_Test(&request, &sent, MPI_STATUS_IGNORE);
            if (rc != MPI_SUCCESS) {
                request = MPI_REQUEST_NULL;
                lose(w, "failed (" + errorText(rc) + ")", pending);
                continue;
            }
        }
        if (std::chrono::duration<double>(now - w.sent).count() > timeout()) {
            char why[96];
            std::snprintf(why, sizeof why, "stopped answering (no reply in %.0f s)", timeout());
            lose(w, why, pending);
        }
    }
}

std::vector<Reply> TaskFarm::run(const std::vector<std::string>& tasks) {
    std::vector<Reply> replies(tasks.size());
    std::vector<size_t> pending; // front first
    for (size_t i = 0; i < tasks.size(); ++i)
        pending.push_back(i);
    size_t done = 0;
    std::vector<char> buffer;
    while (done < tasks.size()) {
        if (options_.abortRequested && options_.abortRequested())
            throw FarmAborted("stopped while waiting for " +
                              plural(tasks.size() - done, options_.unit));
        // Hand out work to idle ranks; answer it here when no rank is left.
        bool progressed = handOut(tasks, pending);
        if (liveWorkers() == 0) {
            answerLocally(tasks, pending, replies, done);
            continue;
        }
        progressed = collectReply(pending, replies, buffer, done) || progressed;
        checkRanks(pending);
        if (!progressed)
            std::this_thread::sleep_for(kIdlePoll);
    }
    return replies;
}

void TaskFarm::stop() {
    if (stopped_)
        return;
    stopped_ = true;
    // Lost ranks are told too: a rank that was only slow then leaves serveTasks as well.
    for (Worker& w : workers_) {
        MPI_Request& request = requests_->send[static_cast<size_t>(w.rank - 1)];
        if (request != MPI_REQUEST_NULL) {
            MPI_Cancel(&request);
            MPI_Request_free(&request);
        }
        MPI_Isend(nullptr, 0, MPI_BYTE, w.rank, kStopTag, MPI_COMM_WORLD, &request);
        if (w.alive)
            MPI_Wait(&request, MPI_STATUS_IGNORE);
        else
            MPI_Request_free(&request);
        request = MPI_REQUEST_NULL;
    }
}

int64_t serveTasks(const Session& session, const TaskHandler& handler) {
    const bool testKill = envNumber("GS_MPI_TEST_KILL_RANK", -1) == session.rank();
    const long killAfter = envNumber("GS_MPI_TEST_KILL_AFTER", 0);
    const char* mode = std::getenv("GS_MPI_TEST_KILL_MODE");
    const bool hang = mode && std::strcmp(mode, "hang") == 0;
    bool silent = false;
    int64_t answered = 0;
    std::vector<char> buffer;
    while (!Session::terminating()) {
        int flag = 0;
        MPI_Status status;
        if (MPI_Iprobe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status) != MPI_SUCCESS)
            return answered; // rank 0 is gone
        if (!flag) {
            // Polling with a sleep instead of a blocking receive: an idle rank costs no CPU,
            // which matters when ranks share cores (mpirun --oversubscribe).
            std::this_thread::sleep_for(kIdlePoll);
            continue;
        }
        if (!receive(status, buffer))
            return answered;
        if (status.MPI_TAG == kStopTag)
            return answered;
        if (status.MPI_TAG != kTaskTag || buffer.size() < sizeof(uint64_t))
            continue;
        if (testKill && answered >= killAfter) {
            if (!silent)
                std::fprintf(stderr, "rank %d: test hook GS_MPI_TEST_KILL_RANK: %s\n",
                             session.rank(), hang ? "no more answers" : "dying");
            if (!hang)
                std::raise(SIGKILL);
            silent = true; // tasks are dropped; the stop message is still honoured
            continue;
        }
        uint64_t id = 0;
        std::memcpy(&id, buffer.data(), sizeof id);
        const std::string task(buffer.begin() + sizeof id, buffer.end());
        std::vector<char> reply;
        try {
            reply = packReply(id, true, handler(task));
        } catch (const std::exception& e) {
            reply = packReply(id, false, e.what()[0] ? e.what() : "exception");
        } catch (...) {
            reply = packReply(id, false, "unknown exception");
        }
        if (MPI_Send(reply.data(), static_cast<int>(reply.size()), MPI_BYTE, 0, kReplyTag,
                     MPI_COMM_WORLD) != MPI_SUCCESS)
            return answered;
        ++answered;
    }
    return answered;
}

} // namespace gs::mpi
