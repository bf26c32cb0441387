#pragma once
// The diagnosis loop on bench data (setup `bench`): which physical term the bench model lacks.
// Each candidate (the DC-motor servo law in place of the paper's velocity servo, each servo
// friction effect of sim/effects/servo_friction.h, the gear's backlash, a command delay
// (latency), the firmware's goal rate limit, a dead band, a sensor offset) is added to the current
// model and fitted with the servo law's parameters on the fit experiments; the candidates are
// ranked by one measure, the held-out mean absolute angle error [rad]. The winner, if it lowers the
// held-out error significantly, is added, the model re-identified (every parameter), and the loop
// runs again until no candidate is significant (`none`).
#include "common/progress.h"
#include "ident/bench_identify.h"

#include <functional>
#include <string>
#include <vector>

namespace gs::ident {

struct BenchDiagnoseOptions {
    int threads = 0;
    int candidateEvaluations = 100; // Nelder-Mead budget of each candidate's fit
    int refitEvaluations = 400;     // the re-identification of the model with the winner
    /// The best refineCandidates candidates of the short fits that gain minRelativeGain are
    /// fitted on, from where they stopped, with this budget, and ranked again: a law with a
    /// Stribeck curve (three parameters beside the servo law's and the Coulomb and viscous
    /// friction's) is not fitted in 100 evaluations. 0: no second round.
    int refineEvaluations = 300;
    int refineCandidates = 3;
    /// Significant: the winner's held-out error is below the current one by at least this
    /// fraction of it and by at least minGain_rad (the encoder's step is 0.0015 rad).
    double minRelativeGain = 0.05;
    double minGain_rad = 0.001;
    int maxSteps = 8;
    double window_s = 1.0;               // the evidence window of an explanation
    std::vector<std::string> candidates; // empty: every candidate the model lacks
    BenchHoldOut holdOut;                // which experiments rank and judge (bench_identify.h)
    /// Called before each fit (the start model's, each candidate's, each re-identification):
    /// done = fits finished; total = 0 (the number of steps is not known); fraction an
    /// estimate; best = the current held-out error [rad]. false cancels after the running fit.
    ProgressCallback progress;
};

/// A time window of one experiment where an added term lowers the error most.
struct BenchEvidenceWindow {
    std::string experiment;
    double t0_s = 0, t1_s = 0;
    double before_rad = 0, after_rad = 0; // MAE in the window
    double maxGoalRate_rad_s = 0;         // fastest commanded goal in it
    int reversals = 0;                    // sign changes of the measured speed
    bool torqueOff = false;               // the torque was off in part of it
};

struct BenchCandidateResult {
    std::string name;    // "dc_motor", an effect's name, "latency", ...
    std::string physics; // one sentence
    std::vector<BenchFitParameter> parameters;
    double fit_rad = 0, heldOut_rad = 0;
    bool significant = false;
};

struct BenchDiagnoseStep {
    std::string added; // the winner, or "none"
    /// Best held-out error first, except that a significant candidate with fewer parameters
    /// within minRelativeGain of the best goes before it (the simpler law is named).
    std::vector<BenchCandidateResult> ranking;
    std::vector<BenchFitParameter> parameters; // of the re-identified model (all of them)
    double heldOutBefore_rad = 0, heldOutAfter_rad = 0;
    double fitBefore_rad = 0, fitAfter_rad = 0;
    BenchEvidenceWindow window;
    std::string explanation;
    double wall_s = 0;
};

struct BenchDiagnoseResult {
    sim::BenchModel start, model;         // as given (after its base fit), and the final one
    BenchFitResult startFit;              // the identification of the start model's own parameters
    std::vector<BenchDiagnoseStep> steps; // the last one adds "none"
    std::vector<std::string> fitIds, heldOutIds;
    double wall_s = 0;
    /// The progress callback asked to stop: `model` and `steps` hold the steps completed (a
    /// step cut short is left out, and no step says "none").
    bool cancelled = false;
};

/// Every candidate name the loop knows (for messages and --candidates).
std::vector<std::string> benchCandidateNames();

/// Throws gs::InputError for a data set without bench experiments or an unknown candidate.
BenchDiagnoseResult diagnoseBench(const sim::BenchModel& start, const Dataset& data,
                                  const BenchDiagnoseOptions& options);

} // namespace gs::ident
