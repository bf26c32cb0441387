#pragma once
// Compares a model with a data set: every experiment replayed and scored (paper eqs. 7-8 and
// per-channel RMS), the worst time windows with what the robot was doing then, and
// Ljung-style adequacy tests on the residuals (whiteness, cross-correlation with the
// commands and the joint velocities).
#include "common/json_util.h"
#include "common/progress.h"
#include "ident/score.h"
#include "sim/model.h"

#include <functional>
#include <string>
#include <vector>

namespace gs::ident {

struct WorstWindow {
    std::string experiment;
    std::string channel; // "foot1" (scored channel group) or a measured column
    double t0_s = 0, t1_s = 0;
    double meanResidual = 0;      // mean distance in the window (channel unit)
    double shareOfExperiment = 0; // share of the experiment's residual sum in this window
    std::vector<std::string> moving, reversing, loaded, saturated; // joint names
    std::vector<int> feetInContact;                                // legs 1..6
    std::string activity;                                          // one sentence
};

struct ResidualTest {
    std::string experiment;
    std::string channel;
    int samples = 0;
    int maxLag = 0;
    double band = 0;                     // 95 % confidence band: 1.96 / sqrt(N)
    std::vector<double> autocorrelation; // lags 1..maxLag
    int autocorrelationOutside = 0;      // lags outside the band
    bool white = false;                  // residual indistinguishable from white noise
    double maxCrossCommand = 0;          // largest |r| with the command changes, lags 0..maxLag
    int maxCrossCommandLag = 0;
    double maxCrossVelocity = 0; // largest |r| with the moving joints' velocity
    int maxCrossVelocityLag = 0;
    bool uncorrelated = false; // no cross-correlation outside the band (Bonferroni)
    bool adequate() const { return white && uncorrelated; }
};

struct CompareOptions {
    int threads = 0; // 0: all cores
    int worstWindows = 8;
    double window_s = 0.1;
    int maxLag = 20;
    bool allLegs = false; // simulate static stand legs too
    /// done/total: experiments replayed; return false to cancel
    ProgressCallback progress;
    /// Experiments to include (empty: all).
    std::vector<std::string> only;
};

struct ComparisonResult {
    double totalError = 0;   // paper eq. 8 over the experiments with weight > 0
    double heldOutError = 0; // the same sum, unweighted, over the weight-0 experiments
    std::vector<ExperimentScore> experiments;
    std::vector<ExperimentReplay> replays;
    std::vector<WorstWindow> worstWindows;
    std::vector<ResidualTest> residualTests;
    std::vector<std::string> warnings;
    double wall_s = 0;
    bool cancelled = false;
};

ComparisonResult compareModel(const sim::SimModel& model, const Dataset& data,
                              const CompareOptions& options = {});

/// Replays and scores only (no windows or tests): the objective of identification.
std::vector<ExperimentScore> scoreModel(const sim::SimModel& model, const Dataset& data,
                                        const std::vector<const Experiment*>& experiments,
                                        int threads);

std::vector<WorstWindow> findWorstWindows(const Experiment& e, const ExperimentReplay& r,
                                          const ExperimentScore& s, const sim::SimModel& model,
                                          double window_s, int count);
std::vector<ResidualTest> residualTests(const Experiment& e, const ExperimentReplay& r, int maxLag);

Json comparisonToJson(const ComparisonResult& result);

} // namespace gs::ident
