#include "ident/diagnose_fit.h"
#include "ident/compare.h"
#include "ident/optimizers.h"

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

Fit fitParameters(const sim::SimModel& start, const Dataset& data,
                  const std::vector<std::string>& names, const ExperimentList& list, int threads,
                  int iterations, const Grid& grid, const Measure& measure) {
    const std::unique_ptr<Objective> objective =
        objectiveFor(start, data, names, list, threads, measure);
    const Objective& f = *objective;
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
    if (iterations > 0) {
        const RefineResult r = refineLM(f, u, iterations, {}, false, JacobianUpdate::Broyden);
        const double e = f.error(r.best);
        if (e < best) {
            best = e;
            u = r.best;
        }
    }
    return {f.modelAt(u), best, f.residuals(u)}; // u is most often still remembered
}

Grid gridFor(const std::string& effect, ErrorMeasure measure) {
    if (effect == "backlash")
        return grid1({1.0, 3.0, 6.0});
    if (effect == "latency")
        return grid1({10.0, 40.0, 90.0});
    if (effect == "deadband")
        return grid1({0.5, 2.0, 5.0});
    if (effect == "joint_friction")
        return grid1({0.2});
    if (effect == "foot_friction" && measure == ErrorMeasure::AllChannels) {
        Grid g; // mu and the trunk's own mass (see payload)
        for (double trunk : {1.0, 1.2})
            for (double mu : {0.3, 0.45, 0.7, 1.2})
                g.push_back({mu, trunk});
        return g;
    }
    if (effect == "foot_friction")
        return grid1({0.3, 0.8, 1.5});
    if (effect == "soft_floor")
        return grid1({1500.0});
    if (effect == "payload" && measure == ErrorMeasure::AllChannels) {
        // mass, x, y and the trunk's own mass: the attitude and IMU channels see the offset
        // from either side; the base's trunk mass has absorbed the payload and more (it also
        // stands in for the offset), so the trunk mass starts afresh too
        Grid g;
        for (double trunk : {1.0, 1.2})
            for (double mass : {0.2, 0.4})
                for (double y : {-0.04, 0.0, 0.04})
                    g.push_back({mass, 0.0, y, trunk});
        return g;
    }
    if (effect == "payload")
        return grid1({0.4});
    if (effect == "weak_servo")
        return grid1({0.25});
    if (effect == "sensor_offset")
        return grid1({-3.0, 3.0});
    return {};
}

Grid trunkMassGrid(ErrorMeasure measure) {
    return measure == ErrorMeasure::AllChannels ? grid1({0.8, 1.0, 1.2, 1.4, 1.6}) : Grid{};
}

} // namespace gs::ident::diagnosis
