#include "ident/objective.h"
#include "common/error.h"
#include "common/parallel.h"
#include "ident/compare.h"
#include "sim/parameters.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace gs::ident {

Objective::Objective(sim::SimModel start, const Dataset& /*data*/,
                     std::vector<std::string> parameters,
                     std::vector<const Experiment*> experiments, int threads, ErrorMeasure measure,
                     NoiseLevels noise)
    : start_(std::move(start)), names_(std::move(parameters)), experiments_(std::move(experiments)),
      threads_(threads > 0 ? threads : defaultThreadCount()), measure_(measure), noise_(noise) {
    for (const auto& n : names_) {
        const sim::ParameterInfo& info = sim::parameterInfo(n);
        bounds_.push_back({info.min, info.max});
    }
}

const char* errorMeasureName(ErrorMeasure measure) {
    return measure == ErrorMeasure::AllChannels ? "all_channels" : "scored";
}

ErrorMeasure errorMeasureFromName(const std::string& name) {
    if (name == "scored")
        return ErrorMeasure::Scored;
    if (name == "all_channels")
        return ErrorMeasure::AllChannels;
    throwInputError("", "measure", "unknown error measure (scored, all_channels)", name);
}

double Objective::physical(size_t i, double u) const {
    const Bounds& b = bounds_[i];
    return b.lo + std::clamp(u, 0.0, 1.0) * (b.hi - b.lo);
}

double Objective::normalised(size_t i, double value) const {
    const Bounds& b = bounds_[i];
    return std::clamp((value - b.lo) / (b.hi - b.lo), 0.0, 1.0);
}

std::vector<double> Objective::normalisedStart() const {
    std::vector<double> u;
    for (size_t i = 0; i < names_.size(); ++i)
        u.push_back(normalised(i, sim::getParameter(start_, names_[i])));
    return u;
}

sim::SimModel Objective::modelAt(const std::vector<double>& u) const {
    sim::SimModel m = start_;
    for (size_t i = 0; i < names_.size(); ++i)
        sim::setParameter(m, names_[i], physical(i, u[i]));
    return m;
}

std::shared_ptr<const Objective::Replays> Objective::replays(const std::vector<double>& u) const {
    {
        std::lock_guard<std::mutex> lock(memoMutex_);
        for (const auto& [at, replays] : memo_)
            if (at == u)
                return replays;
    }
    ++evaluations_;
    const sim::SimModel model = modelAt(u);
    auto out = std::make_shared<Replays>(experiments_.size());
    replayAll(model, experiments_, threads_, {}, [&](size_t i, ExperimentReplay&& r) {
        (*out)[i] = std::move(r);
        return true;
    });
    constexpr size_t kRemembered = 4;
    std::lock_guard<std::mutex> lock(memoMutex_);
    memo_.emplace_front(u, out);
    if (memo_.size() > kRemembered)
        memo_.pop_back();
    return out;
}

std::vector<ExperimentScore> Objective::scores(const std::vector<double>& u) const {
    const auto r = replays(u);
    std::vector<ExperimentScore> out;
    for (size_t k = 0; k < experiments_.size(); ++k)
        out.push_back(scoreExperiment(*experiments_[k], (*r)[k]));
    return out;
}

double Objective::error(const std::vector<double>& u) const {
    double total = 0;
    if (measure_ == ErrorMeasure::AllChannels) {
        for (double r : allChannelResiduals(*replays(u)))
            total += r * r;
    } else {
        for (const auto& s : scores(u))
            total += s.weighted;
    }
    std::lock_guard<std::mutex> lock(logMutex_);
    log_.push_back({u, total});
    return total;
}

std::vector<double> Objective::residuals(const std::vector<double>& u) const {
    const auto replayed = replays(u);
    return measure_ == ErrorMeasure::AllChannels ? allChannelResiduals(*replayed)
                                                 : scoredResiduals(*replayed);
}

std::vector<double> Objective::scoredResiduals(const Replays& replayed) const {
    std::vector<double> all;
    for (size_t k = 0; k < experiments_.size(); ++k) {
        const Experiment& e = *experiments_[k];
        const ExperimentReplay& r = replayed[k];
        const double w = std::sqrt(e.weight);
        const size_t n = e.table.rows();
        for (const auto& ch : e.channels) {
            const std::vector<double> res = residualSeries(e, r, ch);
            if (e.score == Score::EndPosition) {
                double last = r.blewUp ? kBlowUpError : 0;
                for (size_t i = n; i-- > 0;)
                    if (std::isfinite(res[i])) {
                        last = res[i];
                        break;
                    }
                all.push_back(w * last);
            } else {
                for (size_t i = 0; i < n; ++i)
                    all.push_back(w * (std::isfinite(res[i]) ? res[i] : (r.blewUp ? 1.0 : 0.0)));
            }
        }
    }
    return all;
}

std::vector<double> Objective::allChannelResiduals(const Replays& replayed) const {
    std::vector<double> all;
    for (size_t k = 0; k < experiments_.size(); ++k) {
        const Experiment& e = *experiments_[k];
        const ExperimentReplay& r = replayed[k];
        const size_t n = e.table.rows();
        // The channels are those measured with a noise level on the legs the replay builds: a
        // fixed set per experiment, so the vector keeps its length from one parameter point
        // to the next (a channel a blown-up replay did not produce counts as the blow-up).
        const sim::LegMask legs = e.setup == Setup::Floor ? sim::kAllLegs : legsNeeded(e);
        std::vector<std::pair<const std::string*, double>> channels;
        for (const auto& [name, values] : e.table.measured) {
            const double sigma = noiseSigma(name, noise_);
            const int leg = legOfChannel(name);
            if (sigma > 0 && (leg < 0 || legs[static_cast<size_t>(leg)]))
                channels.emplace_back(&name, sigma);
        }
        if (channels.empty() || n == 0)
            continue;
        const double perSample = 1.0 / std::sqrt(static_cast<double>(n * channels.size()));
        if (r.blewUp) {
            all.insert(all.end(), n * channels.size(), std::sqrt(kBlowUpError) * perSample);
            continue;
        }
        for (const auto& [name, sigma] : channels) {
            const std::vector<double> res = residualSeries(e, r, *name);
            for (size_t i = 0; i < n; ++i)
                all.push_back(std::isfinite(res[i]) ? perSample * (res[i] / sigma) : 0.0);
        }
    }
    return all;
}

std::vector<Objective::LogEntry> Objective::log() const {
    std::lock_guard<std::mutex> lock(logMutex_);
    return log_;
}

std::vector<const Experiment*> fitExperiments(const Dataset& data,
                                              const std::vector<std::string>& only) {
    std::vector<const Experiment*> out;
    for (const auto& e : data.experiments) {
        const bool named = std::find(only.begin(), only.end(), e.id) != only.end();
        if (only.empty() ? e.weight > 0 : named)
            out.push_back(&e);
    }
    return out;
}

std::vector<const Experiment*> heldOutExperiments(const Dataset& data) {
    std::vector<const Experiment*> out;
    for (const auto& e : data.experiments)
        if (e.weight == 0)
            out.push_back(&e);
    return out;
}

} // namespace gs::ident
