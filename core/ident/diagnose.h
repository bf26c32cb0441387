#pragma once
// Diagnosis: which physical effect is the model missing? Each candidate from the effect
// library is added to the current (re-identified) model and fitted on the experiments that
// can see it; candidates are ranked by how much they cut the error on experiments not used
// for fitting (the weight-0 verification gaits, plus a leg-wise cross-validation on the
// stand), with a BIC penalty for the parameters they add. The verdict is the candidate that
// explains the residual, or "none" when no candidate improves held-out error significantly.
#include "common/json_util.h"
#include "ident/compare.h"
#include "ident/objective.h"
#include "ident/optimizers.h"
#include "ident/profile_check.h"

#include <map>

namespace gs::ident {

struct CandidateResult;

/// Everything fitting one candidate needs besides the data set: what diagnose() hands to a
/// candidate backend (e.g. MPI ranks, core/mpi), which runs fitCandidate() wherever it likes.
struct CandidateTask {
    std::string effect;
    sim::SimModel base;             // the re-identified base model
    int joint = -1;                 // weak_servo, sensor_offset: the joint picked from residuals
    std::vector<std::string> servo; // the servo parameters refitted with a stand effect
    double baseHeldout = 0;         // the base model's held-out error
    double baseCv = 0;              // the base servo fit's stand cross-validation error
    int refineIterations = 6;
    /// The base model's weighted error and least-squares residuals on the experiments this
    /// candidate is fitted on; fitCandidate() computes them when the residuals are empty.
    double baseErrorOn = 0;
    std::vector<double> baseResidualsOn;
    /// What the fit and the held-out figures of this candidate measure (baseHeldout,
    /// baseErrorOn and baseResidualsOn are in the same measure), and the sensor noise for
    /// ErrorMeasure::AllChannels.
    ErrorMeasure measure = ErrorMeasure::Scored;
    NoiseLevels noise;
};

struct DiagnoseOptions {
    int threads = 0;
    int refineIterations = 6;
    std::vector<std::string> candidates; // empty: every effect not already in the model
    /// Candidates that act on the floor (payload, soft_floor, foot_friction, and weak_servo,
    /// joint_friction, which act on both setups) are fitted and judged on every measured
    /// channel in units of the sensor noise (ErrorMeasure::AllChannels): joint angles during
    /// gaits, trunk attitude and IMU show what the scored end positions only hint at (a
    /// payload's offset, friction in the joints). Off: paper eq. 8 on the scored channels for
    /// them. Stand candidates are judged on the scored channels either way, and sensor_offset,
    /// which only the joint's own angle shows, on every channel either way.
    bool allChannels = true;
    NoiseLevels sensorNoise;
    /// Progress: a stage text and the fraction of the diagnosis done (while candidates are
    /// fitted here, done/total count them); false cancels.
    ProgressCallback progress;
    /// Fits the candidates elsewhere: one result per task, in order, each equal to
    /// fitCandidate(task, data, threads). Empty: fitted here, in parallel on `threads`.
    std::function<std::vector<CandidateResult>(const std::vector<CandidateTask>&)> candidateBackend;
};

struct CandidateResult {
    std::string effect;
    std::vector<std::string> parameters;         // fitted: the effect's and the servo's
    std::map<std::string, double> values;        // fitted values
    std::string joint;                           // for per-joint effects
    std::vector<std::string> fitExperiments;     // ids the candidate was fitted on
    double errorBefore = 0, errorAfter = 0;      // eq. 8 on its fit experiments
    double heldoutBefore = 0, heldoutAfter = 0;  // verification gaits (+ stand CV folds)
    ErrorMeasure measure = ErrorMeasure::Scored; // of errorBefore/After, heldoutBefore/After
    double deltaBic = 0;                         // < 0: the added parameters pay for themselves
    double score = 0;                            // ranking score (higher: more likely)
    bool significant = false;
    std::string note;
    double wall_s = 0;   // time its fit took
    sim::SimModel model; // the base model with this effect, fitted
};

struct DiagnoseResult {
    std::string verdict;  // an effect name or "none"
    double baseError = 0; // eq. 8 of the re-identified base model on the fit experiments
    double baseHeldout = 0;
    sim::SimModel baseModel;
    /// Whether the data pin down the base model's compass-searched floor parameters (empty when
    /// the floor needs no such search: only the trunk mass, fitted by Levenberg-Marquardt).
    std::vector<ParameterProfile> baseProfile;
    std::vector<CandidateResult> ranking; // best first
    std::string explanation;
    std::vector<WorstWindow> evidence; // the base model's worst windows
    /// What the diagnosis did other than asked, one line each: candidates left out because
    /// they cannot act together with the model's effects, the base comparison's warnings
    /// (replays that could not start, non-finite samples skipped).
    std::vector<std::string> warnings;
    double wall_s = 0;
    bool cancelled = false;
};

DiagnoseResult diagnose(const sim::SimModel& current, const Dataset& data,
                        const DiagnoseOptions& options = {});

/// One candidate of a diagnosis (what diagnose() runs for each; `threads` does not change it).
CandidateResult fitCandidate(const CandidateTask& task, const Dataset& data, int threads);

Json diagnoseToJson(const DiagnoseResult& result);

} // namespace gs::ident
