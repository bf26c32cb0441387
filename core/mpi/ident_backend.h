#pragma once
// Diagnosis candidates over MPI ranks: DiagnoseOptions::candidateBackend =
// candidateBackend(farm) on rank 0, serveTasks(candidateHandler(data, threads)) on the others
// (every rank loads the same data set). A task is a CandidateTask, the reply its
// CandidateResult, as JSON with exact doubles: the diagnosis equals the serial one.
#include "ident/diagnose.h"
#include "mpi/task_farm.h"

namespace gs::mpi {

Json candidateTaskToJson(const ident::CandidateTask& task);
ident::CandidateTask candidateTaskFromJson(const Json& doc);
Json candidateResultToJson(const ident::CandidateResult& result);
ident::CandidateResult candidateResultFromJson(const Json& doc);

/// `farm` must outlive the returned function. A candidate that failed on its rank throws
/// its message here (as the serial diagnosis would have).
std::function<std::vector<ident::CandidateResult>(const std::vector<ident::CandidateTask>&)>
candidateBackend(TaskFarm& farm);

/// Answers candidate tasks with fitCandidate on `data` (which must outlive the handler).
TaskHandler candidateHandler(const ident::Dataset& data, int threads);

} // namespace gs::mpi
