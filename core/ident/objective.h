#pragma once
// The identification objective: a model whose named parameters are set from a vector in
// [0, 1]^p (each mapped onto its physical bounds), replayed over a set of experiments.
// error() is paper eq. 8; residuals() is the least-squares form used by the local refinement.
#include "ident/dataset.h"
#include "ident/noise_levels.h"
#include "ident/replay.h"
#include "ident/score.h"
#include "sim/model.h"

#include <atomic>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace gs::ident {

struct Bounds {
    double lo = 0, hi = 1;
};

/// What error() and residuals() measure.
enum class ErrorMeasure {
    /// Paper eq. 8 on the manifest's scored channels, weighted by the manifest.
    Scored,
    /// Every measured channel the model simulates, in units of its sensor noise: per
    /// experiment the mean over channels of (RMS residual / sigma)^2, summed over experiments
    /// without weights (a perfect model scores about 1 per experiment). Channels without a
    /// noise level are left out.
    AllChannels,
};

/// "scored" or "all_channels" (JSON, MPI messages).
const char* errorMeasureName(ErrorMeasure measure);
ErrorMeasure errorMeasureFromName(const std::string& name); // throws InputError

class Objective {
public:
    /// `experiments` point into `data`, which must outlive the objective.
    Objective(sim::SimModel start, const Dataset& data, std::vector<std::string> parameters,
              std::vector<const Experiment*> experiments, int threads,
              ErrorMeasure measure = ErrorMeasure::Scored, NoiseLevels noise = {});

    ErrorMeasure measure() const { return measure_; }

    size_t dimension() const { return names_.size(); }
    const std::vector<std::string>& names() const { return names_; }
    const std::vector<Bounds>& bounds() const { return bounds_; }
    void setBounds(size_t i, Bounds b) { bounds_[i] = b; }
    const std::vector<const Experiment*>& experiments() const { return experiments_; }

    /// Physical value of parameter i for a normalised coordinate u in [0, 1].
    double physical(size_t i, double u) const;
    double normalised(size_t i, double value) const;
    std::vector<double> normalisedStart() const;

    sim::SimModel modelAt(const std::vector<double>& u) const;
    /// The measure over the experiments (paper eq. 8 unless AllChannels); also logged for
    /// the staged bound reduction.
    double error(const std::vector<double>& u) const;
    std::vector<ExperimentScore> scores(const std::vector<double>& u) const;
    /// Residual vector whose sum of squares is the measure's error for AllChannels; for
    /// Scored: sqrt(c_j) times each scored channel's residual per sample (trajectory) or the
    /// end-position x, y differences (end_position).
    std::vector<double> residuals(const std::vector<double>& u) const;

    /// Simulations run so far (a point asked for again is served from memory).
    int evaluations() const { return evaluations_.load(); }
    struct LogEntry {
        std::vector<double> u;
        double error;
    };
    std::vector<LogEntry> log() const;

private:
    using Replays = std::vector<ExperimentReplay>;
    /// The experiments replayed at u. Local refinement asks for the same point more than once
    /// (its cost, then its Jacobian; error and residuals of a start): the last few are kept.
    std::shared_ptr<const Replays> replays(const std::vector<double>& u) const;
    std::vector<double> scoredResiduals(const Replays& replayed) const;
    std::vector<double> allChannelResiduals(const Replays& replayed) const;

    sim::SimModel start_;
    std::vector<std::string> names_;
    std::vector<Bounds> bounds_;
    std::vector<const Experiment*> experiments_;
    int threads_;
    ErrorMeasure measure_ = ErrorMeasure::Scored;
    NoiseLevels noise_;
    mutable std::atomic<int> evaluations_{0};
    mutable std::mutex logMutex_;
    mutable std::vector<LogEntry> log_;
    mutable std::mutex memoMutex_;
    mutable std::deque<std::pair<std::vector<double>, std::shared_ptr<const Replays>>> memo_;
};

/// Experiments used for fitting: weight > 0, or the named ones.
std::vector<const Experiment*> fitExperiments(const Dataset& data,
                                              const std::vector<std::string>& only = {});
/// Held-out experiments: weight 0.
std::vector<const Experiment*> heldOutExperiments(const Dataset& data);

} // namespace gs::ident
