#pragma once
// Diagnosis: which physical effect is the model missing? Each candidate from the effect
// library is added to the current (re-identified) model and fitted on the experiments that
// can see it; candidates are ranked by how much they cut the error on experiments not used
// for fitting (the weight-0 verification gaits, plus a leg-wise cross-validation on the
// stand), with a BIC penalty for the parameters they add. The verdict is the candidate that
// explains the residual, or "none" when no candidate improves held-out error significantly.
#include "common/json_util.h"
#include "ident/compare.h"
#include "ident/optimizers.h"

#include <map>

namespace gs::ident {

struct DiagnoseOptions {
    int threads = 0;
    int refineIterations = 6;
    std::vector<std::string> candidates; // empty: every effect not already in the model
    /// Progress: a stage text and the fraction of the diagnosis done; false cancels.
    std::function<bool(const std::string& stage, double fraction)> progress;
};

struct CandidateResult {
    std::string effect;
    std::vector<std::string> parameters;        // fitted: the effect's and the servo's
    std::map<std::string, double> values;       // fitted values
    std::string joint;                          // for per-joint effects
    std::vector<std::string> fitExperiments;    // ids the candidate was fitted on
    double errorBefore = 0, errorAfter = 0;     // eq. 8 on its fit experiments
    double heldoutBefore = 0, heldoutAfter = 0; // verification gaits (+ stand CV folds)
    double deltaBic = 0;                        // < 0: the added parameters pay for themselves
    double score = 0;                           // ranking score (higher: more likely)
    bool significant = false;
    std::string note;
    sim::SimModel model; // the base model with this effect, fitted
};

struct DiagnoseResult {
    std::string verdict;  // an effect name or "none"
    double baseError = 0; // eq. 8 of the re-identified base model on the fit experiments
    double baseHeldout = 0;
    sim::SimModel baseModel;
    std::vector<CandidateResult> ranking; // best first
    std::string explanation;
    std::vector<WorstWindow> evidence; // the base model's worst windows
    double wall_s = 0;
    bool cancelled = false;
};

DiagnoseResult diagnose(const sim::SimModel& current, const Dataset& data,
                        const DiagnoseOptions& options = {});

Json diagnoseToJson(const DiagnoseResult& result);

} // namespace gs::ident
