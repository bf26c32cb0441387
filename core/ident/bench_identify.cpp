#include "ident/bench_identify.h"

#include "common/error.h"
#include "sim/effects/registry.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <numeric>
#include <sstream>
#include <string>

namespace gs::ident {

namespace {

struct Bound {
    double min, max;
    std::string unit;
};

/// The parameter's storage in the model and its bounds.
double* slot(sim::BenchModel& m, const std::string& name, Bound& b) {
    for (const auto& s : sim::servo::dcMotorParameterSpecs())
        if (s.name == name && (name == "kt" || name == "R" || name == "armature")) {
            b = {s.min, s.max, s.unit};
            return &sim::servo::dcMotorParameter(m.motor, name);
        }
    if (name == "gain_per_s") {
        b = {0.5, 100.0, "1/s"};
        return &m.velocityServo.gain_per_s;
    }
    if (name == "omega_max_rad_s") {
        b = {0.5, 20.0, "rad/s"};
        return &m.velocityServo.omegaMax_rad_s;
    }
    if (name == "torque_limit_nm") {
        b = {0.1, 10.0, "N m"};
        return &m.velocityServo.torqueLimit_nm;
    }
    if (name == "q_offset_rad") {
        b = {-0.1, 0.1, "rad"};
        return &m.qOffset_rad;
    }
    if (name == "command_delay_s") {
        b = {0.0, 0.05, "s"};
        return &m.commandDelay_s;
    }
    if (name == "goal_rate_limit_rad_s") {
        b = {1.0, 20.0, "rad/s"};
        return &m.goalRateLimit_rad_s;
    }
    if (name == "deadband_rad") {
        b = {0.0, 0.05, "rad"};
        return &m.deadband_rad;
    }
    // An effect's parameter: "<effect>.<key>", or the key alone (bam's names are unique).
    const size_t dot = name.find('.');
    for (const sim::Effect* e : sim::benchEffects()) {
        if (dot != std::string::npos && name.substr(0, dot) != e->name())
            continue;
        const std::string key = dot == std::string::npos ? name : name.substr(dot + 1);
        const auto& params = e->description().parameters;
        for (size_t i = 0; i < params.size(); ++i)
            if (params[i].key == key) {
                b = {params[i].min, params[i].max, params[i].unit};
                return &m.effects[static_cast<size_t>(sim::effectIndex(e->name()))].values[i];
            }
    }
    return nullptr;
}

struct Simplex {
    std::vector<double> best;
    double bestError = 0, startError = 0;
};

// Nelder-Mead (reflection 1, expansion 2, contraction 1/2, shrink 1/2) in [0, 1]^p, from x0,
// until `evaluations` (counted by `error`) reaches the budget or the progress callback stops.
Simplex nelderMead(const std::vector<double>& x0,
                   const std::function<double(const std::vector<double>&)>& error,
                   const int& evaluations, const BenchFitOptions& o) {
    const size_t n = x0.size();
    std::vector<std::vector<double>> simplex(n + 1, x0);
    for (size_t i = 0; i < n; ++i)
        simplex[i + 1][i] = x0[i] + (x0[i] < 0.5 ? 0.1 : -0.1);
    std::vector<double> f(n + 1);
    for (size_t i = 0; i <= n; ++i)
        f[i] = error(simplex[i]);
    Simplex out;
    out.startError = f[0];
    std::vector<size_t> order(n + 1);
    while (evaluations < o.maxEvaluations) {
        std::iota(order.begin(), order.end(), 0);
        std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return f[a] < f[b]; });
        Progress p;
        p.stage = "bench fit";
        p.done = evaluations;
        p.total = o.maxEvaluations;
        p.fraction = fractionOf(evaluations, o.maxEvaluations);
        p.best = f[order[0]];
        if (!reportProgress(o.progress, p))
            break;
        const size_t worst = order[n];
        std::vector<double> c(n, 0.0);
        for (size_t k = 0; k < n; ++k)
            for (size_t i = 0; i < n; ++i)
                c[i] += simplex[order[k]][i] / static_cast<double>(n);
        auto along = [&](double t) {
            std::vector<double> p(n);
            for (size_t i = 0; i < n; ++i)
                p[i] = std::clamp(c[i] + t * (simplex[worst][i] - c[i]), 0.0, 1.0);
            return p;
        };
        const std::vector<double> xr = along(-1.0);
        const double fr = error(xr);
        if (fr < f[order[0]]) {
            const std::vector<double> xe = along(-2.0);
            const double fe = error(xe);
            simplex[worst] = fe < fr ? xe : xr;
            f[worst] = std::min(fe, fr);
        } else if (fr < f[order[n - 1]]) {
            simplex[worst] = xr;
            f[worst] = fr;
        } else {
            const std::vector<double> xc = along(0.5);
            const double fc = error(xc);
            if (fc < f[worst]) {
                simplex[worst] = xc;
                f[worst] = fc;
            } else {
                for (size_t k = 1; k <= n; ++k) {
                    for (size_t i = 0; i < n; ++i)
                        simplex[order[k]][i] = simplex[order[0]][i] +
                                               0.5 * (simplex[order[k]][i] - simplex[order[0]][i]);
                    f[order[k]] = error(simplex[order[k]]);
                }
            }
        }
    }
    const size_t best = static_cast<size_t>(std::min_element(f.begin(), f.end()) - f.begin());
    out.best = simplex[best];
    out.bestError = f[best];
    return out;
}

} // namespace

std::vector<std::string> benchFitParameterNames(const sim::BenchModel& model) {
    std::vector<std::string> out =
        model.servoLaw == sim::BenchServo::Velocity
            ? std::vector<std::string>{"gain_per_s", "omega_max_rad_s", "torque_limit_nm",
                                       "q_offset_rad"}
            : std::vector<std::string>{"kt", "R", "armature", "q_offset_rad"};
    for (const sim::Effect* e : sim::enabledBenchEffects(model))
        for (const auto& p : e->description().parameters)
            out.push_back(e->name() + "." + p.key);
    return out;
}

namespace {

const std::vector<double> kHeldOutGains = {12, 32};
const std::vector<std::string> kHeldOutTrajectories = {"sin_sin"};

std::vector<std::string> splitList(const std::string& s) {
    std::vector<std::string> out;
    size_t from = 0;
    for (size_t comma; (comma = s.find(',', from)) != std::string::npos; from = comma + 1)
        out.push_back(s.substr(from, comma - from));
    out.push_back(s.substr(from));
    return out;
}

} // namespace

BenchHoldOut parseBenchHoldOut(const std::string& text) {
    const size_t eq = text.find('=');
    const std::string kind = text.substr(0, eq);
    BenchHoldOut h;
    if (kind == "default" && eq == std::string::npos)
        return h;
    if (kind != "kp" && kind != "trajectory")
        throwInputError("", "--hold-out",
                        "expected kp, kp=GAIN,..., trajectory or trajectory=NAME,...", text);
    h.by = kind == "kp" ? BenchHoldOut::By::Kp : BenchHoldOut::By::Trajectory;
    if (eq == std::string::npos)
        return h;
    for (const std::string& item : splitList(text.substr(eq + 1))) {
        if (item.empty())
            throwInputError("", "--hold-out", "an empty item in the list", text);
        if (h.by == BenchHoldOut::By::Trajectory) {
            h.trajectories.push_back(item);
            continue;
        }
        size_t used = 0;
        double kp = std::nan("");
        try {
            kp = std::stod(item, &used);
        } catch (const std::exception&) {
        }
        if (used != item.size() || !(kp >= 0))
            throwInputError("", "--hold-out", "not a gain (a number >= 0)", item);
        h.kps.push_back(kp);
    }
    return h;
}

std::string benchHoldOutText(const BenchHoldOut& h) {
    if (h.by == BenchHoldOut::By::Default)
        return "default";
    std::string out = h.by == BenchHoldOut::By::Kp ? "kp=" : "trajectory=";
    if (h.by == BenchHoldOut::By::Kp) {
        const std::vector<double>& kps = h.kps.empty() ? kHeldOutGains : h.kps;
        for (size_t i = 0; i < kps.size(); ++i) {
            std::ostringstream v;
            v << kps[i];
            out += (i ? "," : "") + v.str();
        }
    } else {
        const auto& names = h.trajectories.empty() ? kHeldOutTrajectories : h.trajectories;
        for (size_t i = 0; i < names.size(); ++i)
            out += (i ? "," : "") + names[i];
    }
    return out;
}

void benchSplit(const Dataset& data, std::vector<std::string>& fitIds,
                std::vector<std::string>& heldOutIds, const BenchHoldOut& h) {
    const bool anyZero = std::any_of(data.experiments.begin(), data.experiments.end(),
                                     [](const Experiment& e) { return e.weight == 0; });
    const std::vector<double>& kps = h.kps.empty() ? kHeldOutGains : h.kps;
    const auto& names = h.trajectories.empty() ? kHeldOutTrajectories : h.trajectories;
    auto heldGain = [&](const Experiment& e) {
        return std::find(kps.begin(), kps.end(), e.bench->kp) != kps.end();
    };
    for (const auto& e : data.experiments) {
        bool held = false;
        if (h.by == BenchHoldOut::By::Default)
            held = anyZero ? e.weight == 0 : heldGain(e);
        else if (h.by == BenchHoldOut::By::Kp)
            held = heldGain(e);
        else
            held = std::find(names.begin(), names.end(), e.bench->trajectory) != names.end();
        (held ? heldOutIds : fitIds).push_back(e.id);
    }
}

BenchFitResult identifyBench(const sim::BenchModel& start, const Dataset& data,
                             const BenchFitOptions& o) {
    const auto t0 = std::chrono::steady_clock::now();
    if (!isBenchDataset(data))
        throwInputError(data.folder, "experiments", "a bench fit needs bench experiments only");
    BenchFitResult r;
    benchSplit(data, r.fitIds, r.heldOutIds, o.holdOut);
    if (r.fitIds.empty())
        throwInputError(data.folder, "experiments", "no experiment left to fit on");
    const Dataset fit = data.subset(r.fitIds);
    const Dataset held = data.subset(r.heldOutIds);

    sim::BenchModel model = start;
    const std::vector<std::string> names =
        o.parameters.empty() ? benchFitParameterNames(start) : o.parameters;
    std::vector<Bound> bounds(names.size());
    std::vector<double> x0(names.size());
    for (size_t i = 0; i < names.size(); ++i) {
        double* p = slot(model, names[i], bounds[i]);
        if (!p)
            throwInputError("", "--parameters", "not a bench parameter", names[i]);
        const double v = std::clamp(*p, bounds[i].min, bounds[i].max);
        x0[i] = (v - bounds[i].min) / (bounds[i].max - bounds[i].min);
        r.parameters.push_back({names[i], bounds[i].unit, *p, *p, bounds[i].min, bounds[i].max});
    }
    auto apply = [&](const std::vector<double>& x) {
        sim::BenchModel m = start;
        for (size_t i = 0; i < names.size(); ++i) {
            Bound b;
            double* p = slot(m, names[i], b); // sets b: call before reading it
            *p = b.min + std::clamp(x[i], 0.0, 1.0) * (b.max - b.min);
        }
        return m;
    };
    int evaluations = 0;
    auto error = [&](const std::vector<double>& x) {
        ++evaluations;
        return compareBench(apply(x), fit, o.threads).angleMae_rad;
    };

    const Simplex simplex = nelderMead(x0, error, evaluations, o);
    r.fitBefore_rad = simplex.startError;
    const size_t n = names.size();
    r.model = apply(simplex.best);
    r.fitAfter_rad = simplex.bestError;
    for (size_t i = 0; i < n; ++i) {
        Bound b;
        r.parameters[i].value = *slot(r.model, names[i], b);
    }
    if (!held.experiments.empty()) {
        r.heldOutBefore_rad = compareBench(start, held, o.threads).angleMae_rad;
        r.heldOutAfter_rad = compareBench(r.model, held, o.threads).angleMae_rad;
    }
    r.evaluations = evaluations;
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
}

} // namespace gs::ident
