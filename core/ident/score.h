#pragma once
// Scores a replay against its measurement: paper eqs. 7-8 (trajectory sums and end-position
// distances, weighted), plus per-channel RMS so that errors compare across data sets.
#include "ident/dataset.h"
#include "ident/replay.h"

#include <string>
#include <vector>

namespace gs::ident {

struct ChannelError {
    std::string channel;
    double rms = 0; // root mean square of (measured - simulated), in the channel's unit
    double maxAbs = 0;
    double measuredSpan = 0; // max - min of the measurement (for relative figures)
    int samples = 0;
    bool scored = false;
};

struct ExperimentScore {
    std::string id;
    Score score = Score::Trajectory;
    double weight = 0;
    double error = 0;       // F_j of paper eq. 7 (m): sum of distances, or the end distance
    double weighted = 0;    // c_j F_j
    double rmsDistance = 0; // RMS of the per-sample distance of the scored channels (m)
    std::vector<ChannelError> channels; // every measured column that was simulated
    std::vector<double> distance;       // per-sample distance of the scored channels
    /// The replay failed: the simulation diverged or gave a non-finite value where the
    /// measurement has one (error = kBlowUpError).
    bool blewUp = false;
    /// Samples of the scored channels the measurement leaves NaN ("not measured"): skipped.
    int skippedSamples = 0;
};

/// Paper eq. 7 for one experiment, and per-channel RMS over every measured channel.
ExperimentScore scoreExperiment(const Experiment& experiment, const ExperimentReplay& replay);

/// Residual series (measured - simulated) of one channel; NaN where not measured.
std::vector<double> residualSeries(const Experiment& experiment, const ExperimentReplay& replay,
                                   const std::string& channel);

/// A diverged simulation scores this much per experiment (never a crash, never NaN).
constexpr double kBlowUpError = 1e3;

} // namespace gs::ident
