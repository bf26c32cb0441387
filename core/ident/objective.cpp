#include "ident/objective.h"
#include "common/parallel.h"
#include "ident/compare.h"
#include "sim/parameters.h"

#include <algorithm>
#include <cmath>

namespace gs::ident {

Objective::Objective(sim::SimModel start, const Dataset& data, std::vector<std::string> parameters,
                     std::vector<const Experiment*> experiments, int threads)
    : start_(std::move(start)), data_(data), names_(std::move(parameters)),
      experiments_(std::move(experiments)), threads_(threads > 0 ? threads : defaultThreadCount()) {
    for (const auto& n : names_) {
        const sim::ParameterInfo& info = sim::parameterInfo(n);
        bounds_.push_back({info.min, info.max});
    }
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

std::vector<ExperimentScore> Objective::scores(const std::vector<double>& u) const {
    ++evaluations_;
    return scoreModel(modelAt(u), data_, experiments_, threads_);
}

double Objective::error(const std::vector<double>& u) const {
    double total = 0;
    for (const auto& s : scores(u))
        total += s.weighted;
    std::lock_guard<std::mutex> lock(logMutex_);
    log_.push_back({u, total});
    return total;
}

std::vector<double> Objective::residuals(const std::vector<double>& u) const {
    ++evaluations_;
    const sim::SimModel model = modelAt(u);
    std::vector<std::vector<double>> parts(experiments_.size());
    std::vector<std::unique_ptr<ReplaySession>> sessions(static_cast<size_t>(threads_));
    parallelFor(experiments_.size(), threads_, [&](size_t k, int worker) {
        if (!sessions[worker])
            sessions[worker] = std::make_unique<ReplaySession>(model);
        const Experiment& e = *experiments_[k];
        const ExperimentReplay r = sessions[worker]->replay(e);
        const double w = std::sqrt(e.weight);
        std::vector<double>& out = parts[k];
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
                out.push_back(w * last);
            } else {
                for (size_t i = 0; i < n; ++i)
                    out.push_back(w * (std::isfinite(res[i]) ? res[i] : (r.blewUp ? 1.0 : 0.0)));
            }
        }
    });
    std::vector<double> all;
    for (const auto& p : parts)
        all.insert(all.end(), p.begin(), p.end());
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
