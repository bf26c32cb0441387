#include "ident/diagnose_fit.h"
#include "common/error.h"
#include "ident/compare.h"
#include "ident/optimizers.h"
#include "ident/search_scale.h"

#include <cmath>
#include <functional>
#include <sstream>

namespace gs::ident::diagnosis {

double sumError(const sim::SimModel& m, const Dataset& data, const ExperimentList& list,
                int threads, bool weighted) {
    if (list.empty())
        return 0;
    double s = 0;
    for (const auto& sc : scoreModel(m, data, list, threads))
        s += weighted ? sc.weighted : sc.error;
    return s;
}

std::unique_ptr<Objective> objectiveFor(const sim::SimModel& m, const Dataset& data,
                                        const std::vector<std::string>& names,
                                        const ExperimentList& list, int threads,
                                        const Measure& measure) {
    return std::make_unique<Objective>(m, data, names, list, threads, measure.kind, measure.noise);
}

double heldoutError(const sim::SimModel& m, const Dataset& data, const ExperimentList& held,
                    int threads, const Measure& measure) {
    if (measure.kind == ErrorMeasure::Scored)
        return sumError(m, data, held, threads, false);
    if (held.empty())
        return 0;
    return objectiveFor(m, data, {}, held, threads, measure)->error({});
}

Grid grid1(const std::vector<double>& values) {
    Grid g;
    for (double v : values)
        g.push_back({v});
    return g;
}

namespace {

/// The best of the objective's start and the grid's points: its normalised coordinates and
/// error.
std::pair<std::vector<double>, double> bestStart(const Objective& f, const Grid& grid) {
    std::vector<double> u = f.normalisedStart();
    double best = f.error(u);
    for (const auto& point : grid) {
        std::vector<double> v = u;
        for (size_t i = 0; i < point.size() && i < v.size(); ++i)
            v[i] = f.normalised(i, point[i]);
        const double e = f.error(v);
        if (e < best) {
            best = e;
            u = v;
        }
    }
    return {u, best};
}

} // namespace

Fit fitParameters(const sim::SimModel& start, const Dataset& data,
                  const std::vector<std::string>& names, const ExperimentList& list, int threads,
                  int iterations, const Grid& grid, const Measure& measure) {
    const std::unique_ptr<Objective> objective =
        objectiveFor(start, data, names, list, threads, measure);
    const Objective& f = *objective;
    auto [u, best] = bestStart(f, grid);
    if (iterations > 0) {
        const RefineResult r = refineLM(f, u, iterations, {}, false, JacobianUpdate::Broyden);
        const double e = f.error(r.best);
        if (e < best) {
            best = e;
            u = r.best;
        }
    }
    return {f.modelAt(u), best, f.residuals(u), {}}; // u is most often still remembered
}

Fit searchParameters(const sim::SimModel& start, const Dataset& data,
                     const std::vector<std::string>& names, const ExperimentList& list, int threads,
                     int maxEvaluations, const Grid& grid, const Measure& measure) {
    const std::unique_ptr<Objective> objective =
        objectiveFor(start, data, names, list, threads, measure);
    const Objective& f = *objective;
    const SearchScale scale(f.bounds());
    const std::vector<double> u0 = bestStart(f, grid).first, w0 = scale.fromObjective(u0);
    // the start exactly as the objective saw it (a log round trip may differ in the last bit),
    // so that the compass search's first error is remembered, not replayed
    const auto toObjective = [&](const std::vector<double>& w) {
        return w == w0 ? u0 : scale.toObjective(w);
    };
    const ErrorFunction errorAt = [&](const std::vector<double>& w) {
        return f.error(toObjective(w));
    };
    const SearchResult s = searchCompass(errorAt, w0, 0.05, 0.005, maxEvaluations);
    const SettledProfile settled = profileAndSettle(errorAt, s.best, s.bestError);
    const std::vector<double> u = toObjective(settled.best);
    Fit out{f.modelAt(u), settled.bestError, f.residuals(u), {}};
    for (size_t i = 0; i < settled.coordinates.size(); ++i) {
        const auto physical = [&](double wi) {
            std::vector<double> w = settled.best;
            w[i] = wi;
            return f.physical(i, toObjective(w)[i]);
        };
        const CoordinateProfile& c = settled.coordinates[i];
        ParameterProfile p{f.names()[i],
                           f.physical(i, u[i]),
                           settled.bestError,
                           physical(c.lo),
                           physical(c.hi),
                           c.determined(),
                           {},
                           {}};
        for (const auto& probe : c.probes)
            p.probes.push_back({physical(probe.at), probe.error});
        for (size_t j : c.tradesWith)
            p.tradesWith.push_back(f.names()[j]);
        out.profile.push_back(std::move(p));
    }
    return out;
}

const sim::Effect& effectOf(const std::string& name) {
    const sim::Effect* e = sim::effectNamed(name);
    if (!e)
        throwInputError("", "candidates", "unknown effect", name);
    return *e;
}

Grid gridFor(const std::string& effect, ErrorMeasure measure) {
    return effectOf(effect).startGrid(measure == ErrorMeasure::AllChannels);
}

namespace {

ExperimentList select(const ExperimentList& list,
                      const std::function<bool(const Experiment&)>& keep) {
    ExperimentList out;
    for (const Experiment* e : list)
        if (keep(*e))
            out.push_back(e);
    return out;
}

/// The leg a stand experiment scores (its foot channels), -1 if none.
int legOf(const Experiment& e) {
    for (const auto& ch : e.channels)
        if (ch.rfind("foot", 0) == 0)
            return legOfChannel(ch);
    return -1;
}

} // namespace

std::vector<std::string> ids(const ExperimentList& list) {
    std::vector<std::string> out;
    for (const Experiment* e : list)
        out.push_back(e->id);
    return out;
}

std::string percent(double share) {
    std::ostringstream s;
    s << static_cast<int>(std::lround(100 * share)) << " %";
    return s.str();
}

Lists listsOf(const Dataset& data) {
    Lists l;
    l.fit = fitExperiments(data);
    l.held = heldOutExperiments(data);
    l.stand = select(l.fit, [](const Experiment& e) { return e.setup == Setup::Stand; });
    l.floor = select(l.fit, [](const Experiment& e) { return e.setup == Setup::Floor; });
    l.foldA = select(l.stand, [](const Experiment& e) {
        int leg = legOf(e);
        return leg >= 0 && leg < 3;
    });
    l.foldB = select(l.stand, [](const Experiment& e) { return legOf(e) >= 3; });
    return l;
}

const ExperimentList& listFor(const Lists& l, sim::Setups setups) {
    return setups == sim::Setups::Stand ? l.stand : setups == sim::Setups::Floor ? l.floor : l.fit;
}

double crossValidate(const sim::SimModel& m, const std::vector<std::string>& names,
                     const Dataset& data, const Lists& l, int threads, int refineIterations) {
    if (l.foldA.empty() || l.foldB.empty())
        return 0.0;
    const Fit a = fitParameters(m, data, names, l.foldA, threads, refineIterations, {});
    const Fit b = fitParameters(m, data, names, l.foldB, threads, refineIterations, {});
    return sumError(a.model, data, l.foldB, threads, true) +
           sumError(b.model, data, l.foldA, threads, true);
}

double channelError(const sim::SimModel& m, const Dataset& data, const ExperimentList& list,
                    int threads, const std::string& channel) {
    double sum = 0;
    for (const ExperimentScore& sc : scoreModel(m, data, list, threads))
        for (const ChannelError& c : sc.channels)
            if (c.channel == channel)
                sum += c.rms * c.rms;
    return sum;
}

Grid trunkMassGrid(ErrorMeasure measure) {
    return measure == ErrorMeasure::AllChannels ? grid1({0.8, 1.0, 1.2, 1.4, 1.6}) : Grid{};
}

} // namespace gs::ident::diagnosis
