#include "mpi/session.h"

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mpi.h>
#include <stdexcept>
#include <thread>

namespace gs::mpi {

namespace {
std::atomic<bool> gTerminating{false};
extern "C" void onSigterm(int) {
    gTerminating.store(true);
}
} // namespace

Session::Session() {
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (initialised)
        throw std::logic_error("mpi::Session: MPI is already initialised");
    int provided = 0;
    if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
        throw std::runtime_error("MPI_Init failed");
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

Session::~Session() {
    // After a rank died under mpirun --enable-recovery, MPI_Finalize (a fence over all ranks
    // in Open MPI 4.1) has been seen to wait for the dead one now and then. The output is
    // written by now: give it a while, then leave.
    if (launcherSurvivesRankFailure() && size_ > 1)
        std::thread([rank = rank_] {
            std::this_thread::sleep_for(std::chrono::seconds(10));
            std::fprintf(stderr, "rank %d: MPI_Finalize did not return within 10 s; exiting\n",
                         rank);
            std::fflush(nullptr);
            std::_Exit(0);
        }).detach();
    MPI_Finalize();
}

bool Session::launcherSurvivesRankFailure() {
    const char* v = std::getenv("OMPI_MCA_orte_enable_recovery");
    if (v)
        return std::strcmp(v, "1") == 0 || std::strcmp(v, "true") == 0;
    // Not Open MPI's mpirun (e.g. MPICH, srun): assume the launcher's default, which is to
    // abort the job; the farm still detects silent ranks.
    return false;
}

void Session::catchTermination() {
    struct sigaction sa {};
    sa.sa_handler = onSigterm;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGTERM, &sa, nullptr);
}

bool Session::terminating() {
    return gTerminating.load();
}

void Session::abortJob(int code) {
    MPI_Abort(MPI_COMM_WORLD, code);
    std::_Exit(code);
}

std::string errorText(int code) {
    char text[MPI_MAX_ERROR_STRING];
    int length = 0;
    if (MPI_Error_string(code, text, &length) != MPI_SUCCESS)
        return "MPI error " + std::to_string(code);
    return std::string(text, static_cast<size_t>(length));
}

} // namespace gs::mpi
