#pragma once
// The MPI environment of one process (MPI_Init … MPI_Finalize), with MPI_ERRORS_RETURN set on
// MPI_COMM_WORLD so that a failed communication comes back as an error code (the task farm
// then treats the peer as dead) instead of aborting the job.
#include <string>

namespace gs::mpi {

class Session {
public:
    Session();
    ~Session();
    Session(const Session&) = delete;
    Session& operator=(const Session&) = delete;

    int rank() const { return rank_; }
    int size() const { return size_; }
    bool isRoot() const { return rank_ == 0; }

    /// Whether the launcher keeps the job alive when a rank dies (Open MPI: mpirun
    /// --enable-recovery). Without it Open MPI 4.1 aborts every rank (SIGTERM, then SIGKILL
    /// after about a second) as soon as one of them dies.
    static bool launcherSurvivesRankFailure();

    /// Installs a SIGTERM handler that sets a flag (the launcher's abort), see terminating().
    static void catchTermination();
    static bool terminating();

    /// MPI_Abort on the whole job (e.g. when a silent rank would block MPI_Finalize).
    [[noreturn]] void abortJob(int code);

private:
    int rank_ = 0;
    int size_ = 1;
};

/// The text of an MPI error code.
std::string errorText(int code);

} // namespace gs::mpi
