#pragma once
// The reality-gap loop on Ragno data: diagnose, add the winner (fitted), diagnose again from
// that model (which re-identifies it), until the verdict is `none` or the steps run out. A robot
// carries more than one effect; the loop names them one after the other.
#include "ident/diagnose.h"

namespace gs::ident {

struct DiagnoseLoopOptions {
    /// Each step's diagnosis: threads, candidates (those already in the model are left out),
    /// channels, backend. Its progress callback is not used: see `progress`.
    DiagnoseOptions diagnose;
    int maxSteps = 4; // diagnoses; the last may still name an effect (endedAtNone false)
    /// stage "step K: <the diagnosis's stage>", fraction over the steps so far (an estimate:
    /// the number of steps is not known); false cancels.
    ProgressCallback progress;
};

struct DiagnoseLoopStep {
    std::string added;                    // the verdict: an effect, or "none"
    std::string joint;                    // of a per-joint effect
    std::map<std::string, double> values; // the winner's fitted values (effect and servo)
    /// The winner's held-out error before and after, in its measure (the base's at `none`).
    double heldoutBefore = 0, heldoutAfter = 0;
    ErrorMeasure measure = ErrorMeasure::Scored;
    DiagnoseResult diagnosis;
};

struct DiagnoseLoopResult {
    std::vector<DiagnoseLoopStep> steps;
    std::vector<std::string> named; // the effects added, in order
    /// The start model with every named effect, fitted: at `none` re-identified all together
    /// (that diagnosis's base model), else the last winner's fit.
    sim::SimModel model;
    /// Whether the data pin down the model's compass-searched floor parameters: at `none`
    /// that diagnosis's base profile; empty otherwise.
    std::vector<ParameterProfile> profile;
    bool endedAtNone = false;
    bool cancelled = false;
    double wall_s = 0;
};

DiagnoseLoopResult diagnoseLoop(const sim::SimModel& start, const Dataset& data,
                                const DiagnoseLoopOptions& options = {});

/// steps[] (step, added, joint, parameters, heldout_before/after, measure, the diagnosis),
/// named, final_parameters, final_profile, ended_at_none, cancelled, wall_s.
Json diagnoseLoopToJson(const DiagnoseLoopResult& result);

} // namespace gs::ident
