// The bench rows of the confusion table (issue 13): does the bench diagnosis loop name the
// friction law hidden in bench data, and find its parameters? For each servo friction effect
// (and `none`) and each seed, bench logs (bench_synth_support.h: the five trajectories, kp 8,
// 12, 24, both set-ups, encoder noise and quantisation) are synthesized from a DC-motor bench
// model with that law beside the start model's friction, at values near the data authors'
// published fits (jittered per seed); the loop starts from the same DC motor without the law:
//   coulomb_viscous                      from the frictionless DC motor,
//   stribeck, load_friction, none        from M1 (Coulomb + viscous, the bundled model),
//   load_stribeck, drive_asymmetry,      from M2 (M1 + Stribeck): their rest terms are weighted
//   quadratic_load                       by the Stribeck curve, which only stribeck sets.
// A case is right when the loop's first step names the law and the loop ends at `none`; a
// law that nests the hidden one (drive_asymmetry nests load_friction and load_stribeck) is a
// near miss, counted apart. A law is visible in a case when the start model, identified, is
// worse on the held-out logs than the truth itself by the loop's significance (else no
// candidate can be significant: the evidence is printed, the start's, the hidden law's
// candidate's and the truth's held-out error). For each right case: every parameter of the
// law in the final model against the truth (relative error), and a flag for a value left on
// its start point or on a bound.
//
// Passes when every case ends at `none`, the visible cases are right or near misses (share
// GS_BENCH_CONFUSION_MIN_CORRECT, default 1), the median parameter error of the right cases is
// within 20 % and nothing is flagged. Environment: GS_BENCH_CONFUSION_SEEDS (default 3),
// GS_BENCH_CONFUSION_EFFECTS (comma list of row labels, default every row),
// GS_BENCH_CONFUSION_SMALL (1: the heavy set-up and three trajectories only),
// GS_BENCH_CONFUSION_CANDIDATE_EVALUATIONS, GS_BENCH_CONFUSION_REFINE_EVALUATIONS,
// GS_BENCH_CONFUSION_REFIT_EVALUATIONS (the loop's fit budgets, default 100, 300 and 400 as
// the CLI's).
#ifndef Q_MOC_RUN // moc cannot parse <numbers>, which these headers include
#include "../common/env_options.h"
#include "bench_synth_support.h"
#include "ident/bench_diagnose.h"
#include "sim/effects/servo_friction.h"
#endif

#include <QtTest>

#include <algorithm>
#include <map>
#include <sstream>

using namespace gs;
using gs::test::envDouble;
using gs::test::envInt;
using gs::test::splitList;
using namespace gs::ident;

namespace {

struct Row {
    std::string label;         // the row's name ("stribeck", "stribeck x3")
    std::string hidden;        // the law's effect, or "none"
    std::vector<double> truth; // the hidden law's parameters (none: empty)
    int start;                 // 0: frictionless DC motor, 1: M1, 2: M2
};

// Near the published fits of the data README (M1: Coulomb 0.0528 N m, viscous 0.0590 N m s/rad;
// M6: Stribeck 0.084 N m at 0.075 rad/s, alpha 1.30, motor-side load friction 0.29); the
// quadratic terms at twice the published ones (0.0089, 0.0021 1/(N m)). The rows "x3": the
// laws that move the angle by less than the loop's significance (0.001 rad) at those values,
// three times as strong (the quadratic one near its bound).
const std::vector<Row>& rows() {
    static const std::vector<Row> r = {
        {"none", "none", {}, 1},
        {"coulomb_viscous", "coulomb_viscous", {0.053, 0.059}, 0},
        {"stribeck", "stribeck", {0.084, 0.075, 1.30}, 1},
        {"load_friction", "load_friction", {0.15}, 1},
        {"load_stribeck", "load_stribeck", {0.20}, 2},
        {"drive_asymmetry", "drive_asymmetry", {0.25, 0.08, 0.15, 0.05}, 2},
        {"quadratic_load", "quadratic_load", {0.02, 0.01}, 2},
        {"stribeck_x3", "stribeck", {0.25, 0.075, 1.30}, 1},
        {"load_stribeck_x3", "load_stribeck", {0.60}, 2},
        {"quadratic_load_x3", "quadratic_load", {0.04, 0.03}, 2},
    };
    return r;
}

const Row* findRow(const std::string& name) {
    for (const Row& r : rows())
        if (r.label == name)
            return &r;
    return nullptr;
}

/// The laws that contain the hidden one as a special case.
bool nests(const std::string& named, const std::string& hidden) {
    return named == sim::driveAsymmetryEffect().name() &&
           (hidden == sim::loadFrictionEffect().name() ||
            hidden == sim::loadStribeckEffect().name());
}

/// The bundled DC motor with `level` of bam's friction family (0 none, 1 M1, 2 M2).
sim::BenchModel startModel(int level) {
    sim::BenchModel m = sim::loadDefaultBenchModel();
    sim::benchEffectSettings(m, sim::coulombViscousEffect().name()).enabled = level >= 1;
    if (level >= 2)
        sim::benchEffectSettings(m, sim::stribeckEffect().name()).enabled = true;
    return m;
}

/// The truth: the start's structure with every value jittered (seeded), M1's friction at the
/// published values, Stribeck near M6's, plus the hidden law.
sim::BenchModel truthModel(const Row& row, uint64_t seed, std::vector<double>& hiddenValues) {
    uint64_t h = 1469598103934665603ull; // FNV-1a: the same draws on every platform
    for (unsigned char ch : row.label)
        h = (h ^ ch) * 1099511628211ull;
    Rng rng(seed * 7919 + h);
    auto jitter = [&](double v, double f) { return v * rng.uniform(1 - f, 1 + f); };
    sim::BenchModel m = startModel(row.start);
    m.motor.kt_nm_per_a = jitter(m.motor.kt_nm_per_a, 0.1);
    m.motor.resistance_ohm = jitter(m.motor.resistance_ohm, 0.1);
    m.motor.armature_kgm2 = jitter(m.motor.armature_kgm2, 0.1);
    m.qOffset_rad = jitter(m.qOffset_rad, 0.2);
    if (row.start >= 1)
        sim::benchEffectSettings(m, sim::coulombViscousEffect().name()).values = {
            jitter(0.053, 0.15), jitter(0.059, 0.15)};
    if (row.start >= 2)
        sim::benchEffectSettings(m, sim::stribeckEffect().name()).values = {
            jitter(0.084, 0.15), jitter(0.075, 0.15), jitter(1.30, 0.1)};
    hiddenValues.clear();
    if (row.hidden == "none")
        return m;
    sim::EffectSettings& s = sim::benchEffectSettings(m, row.hidden);
    s.enabled = true;
    for (double v : row.truth)
        hiddenValues.push_back(jitter(v, 0.15));
    s.values = hiddenValues;
    return m;
}

struct Case {
    std::string label, hidden, named, sequence;
    bool endsAtNone = false;
    std::vector<double> errors; // relative, per parameter of the named law (right cases)
    std::vector<std::string> flags;
    double heldOutStart = 0, heldOutFinal = 0, wall_s = 0;
    double heldOutTruth = 0;  // the truth itself on the held-out logs: the noise floor
    double heldOutHidden = 0; // the hidden law's candidate in the first ranking (0: not tried)
    std::string firstRanking; // its first three, with their held-out errors
};

bool same(double a, double b) {
    return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b));
}

Case runCase(const Row& row, uint64_t seed, const ident::test::BenchSynthSpec& spec,
             const BenchDiagnoseOptions& o) {
    std::vector<double> truthValues;
    const sim::BenchModel truth = truthModel(row, seed, truthValues);
    const Dataset data = ident::test::synthesizeBench(truth, spec, seed);
    const BenchDiagnoseResult r = diagnoseBench(startModel(row.start), data, o);
    Case c;
    c.label = row.label;
    c.hidden = row.hidden;
    c.heldOutTruth = compareBench(truth, data.subset(r.heldOutIds), o.threads).angleMae_rad;
    if (!r.steps.empty()) {
        std::ostringstream first;
        first.precision(4);
        const auto& ranking = r.steps.front().ranking;
        for (size_t k = 0; k < ranking.size(); ++k) {
            if (ranking[k].name == row.hidden)
                c.heldOutHidden = ranking[k].heldOut_rad;
            if (k < 3)
                first << (k ? ", " : "") << ranking[k].name << " " << ranking[k].heldOut_rad;
        }
        c.firstRanking = first.str();
    }
    c.named = r.steps.empty() ? "" : r.steps.front().added;
    for (const auto& s : r.steps)
        c.sequence += (c.sequence.empty() ? "" : " > ") + s.added;
    c.endsAtNone = !r.steps.empty() && r.steps.back().added == "none";
    c.heldOutStart = r.startFit.heldOutAfter_rad;
    c.heldOutFinal = r.steps.empty() ? c.heldOutStart : r.steps.back().heldOutAfter_rad;
    c.wall_s = r.wall_s;
    if (c.named != row.hidden || row.hidden == "none")
        return c;
    // the final model's values against the truth; the candidate fit's start and the bounds
    const BenchCandidateResult* cand = nullptr;
    for (const auto& x : r.steps.front().ranking)
        if (x.name == row.hidden)
            cand = &x;
    sim::BenchModel found = r.model;
    const std::vector<double>& values = sim::benchEffectSettings(found, row.hidden).values;
    for (size_t i = 0; cand && i < truthValues.size(); ++i) {
        c.errors.push_back(std::abs(values[i] / truthValues[i] - 1));
        const BenchFitParameter& p = cand->parameters[i];
        if (same(values[i], p.start) || same(values[i], p.min) || same(values[i], p.max))
            c.flags.push_back(p.name + " = " + std::to_string(values[i]) + " (start " +
                              std::to_string(p.start) + ", bounds " + std::to_string(p.min) + ".." +
                              std::to_string(p.max) + ")");
    }
    return c;
}

double median(std::vector<double> v) {
    if (v.empty())
        return std::nan("");
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string percent(double x) {
    std::ostringstream s;
    s.precision(3);
    s << 100 * x << " %";
    return s.str();
}

struct Tally {
    int right = 0, rightOrNear = 0, visible = 0, endAtNone = 0, total = 0, flags = 0;
    std::vector<double> errors; // of every right case's parameters
};

/// Whether the data show the hidden law at all: the start model, identified, is already within
/// the loop's significance of the truth's own error on the held-out logs (then no candidate
/// can be significant).
bool visible(const Case& c, const BenchDiagnoseOptions& o) {
    const double gap = c.heldOutStart - c.heldOutTruth;
    return gap >= o.minGain_rad && gap >= o.minRelativeGain * c.heldOutStart;
}

/// The table: truth x (right, near miss, other, ends at none), parameter errors, evidence.
std::string table(const std::vector<Case>& cases, const std::vector<std::string>& labels,
                  const BenchDiagnoseOptions& o, Tally& tally) {
    std::ostringstream t;
    t << "\n| hidden | cases | named | near miss (nesting law) | other | ends at none | law "
         "visible "
         "| median parameter error | flags | held-out rad: start / hidden law's candidate / "
         "truth (medians) |\n|---|---|---|---|---|---|---|---|---|---|\n";
    for (const std::string& name : labels) {
        int n = 0, named = 0, near = 0, none = 0, shown = 0, rowFlags = 0;
        std::vector<double> errors, start, hidden, truth;
        std::map<std::string, int> other;
        for (const Case& c : cases) {
            if (c.label != name)
                continue;
            ++n;
            const bool ok = c.named == c.hidden && c.endsAtNone;
            const bool isNear = nests(c.named, c.hidden);
            named += ok;
            near += isNear;
            if (!ok && !isNear)
                ++other[c.named];
            const bool seen = c.hidden == "none" || visible(c, o);
            shown += seen;
            tally.visible += seen;
            tally.rightOrNear += seen && (ok || isNear);
            start.push_back(c.heldOutStart);
            hidden.push_back(c.heldOutHidden);
            truth.push_back(c.heldOutTruth);
            none += c.endsAtNone;
            rowFlags += static_cast<int>(c.flags.size());
            errors.insert(errors.end(), c.errors.begin(), c.errors.end());
        }
        std::string others;
        for (const auto& [k, v] : other)
            others += (others.empty() ? "" : ", ") + k + " " + std::to_string(v);
        t.precision(4);
        t << "| " << name << " | " << n << " | " << named << " | " << near << " | "
          << (others.empty() ? "-" : others) << " | " << none << " | " << shown << " | "
          << (errors.empty() ? "-" : percent(median(errors))) << " | " << rowFlags << " | "
          << median(start) << " / " << median(hidden) << " / " << median(truth) << " |\n";
        tally.right += named;
        tally.total += n;
        tally.endAtNone += none;
        tally.flags += rowFlags;
        tally.errors.insert(tally.errors.end(), errors.begin(), errors.end());
    }
    t << "right " << tally.right << " of " << tally.total << "; right or near miss "
      << tally.rightOrNear << " of the " << tally.visible
      << " cases whose law the data show; median parameter error "
      << (tally.errors.empty() ? std::string("-") : percent(median(tally.errors))) << "; flags "
      << tally.flags << "\n";
    return t.str();
}

} // namespace

class TestBenchConfusion : public QObject {
    Q_OBJECT
private slots:
    void loopNamesTheHiddenFrictionLaw() {
        const int seeds = envInt("GS_BENCH_CONFUSION_SEEDS", 3);
        std::vector<std::string> wanted = splitList(std::getenv("GS_BENCH_CONFUSION_EFFECTS"));
        if (wanted.empty())
            for (const Row& r : rows())
                wanted.push_back(r.label);
        ident::test::BenchSynthSpec spec;
        if (envInt("GS_BENCH_CONFUSION_SMALL", 0)) {
            spec.setups = {{1.1682, 0.15}};
            spec.trajectories = {"brutal", "up_and_down", "lift_and_drop"};
        }
        BenchDiagnoseOptions o;
        o.threads = 2;
        o.candidateEvaluations = envInt("GS_BENCH_CONFUSION_CANDIDATE_EVALUATIONS", 100);
        o.refitEvaluations = envInt("GS_BENCH_CONFUSION_REFIT_EVALUATIONS", 400);
        o.refineEvaluations = envInt("GS_BENCH_CONFUSION_REFINE_EVALUATIONS", 300);
        o.maxSteps = 4;
        std::vector<Case> cases;
        for (const std::string& name : wanted) {
            const Row* row = findRow(name);
            QVERIFY2(row, ("not a row of the bench table: " + name).c_str());
            for (int seed = 1; seed <= seeds; ++seed) {
                cases.push_back(runCase(*row, static_cast<uint64_t>(seed), spec, o));
                const Case& c = cases.back();
                std::ostringstream line;
                line.precision(4);
                line << "  " << c.label << " seed " << seed << ": " << c.sequence << "  held-out "
                     << c.heldOutStart << " -> " << c.heldOutFinal << " rad (truth "
                     << c.heldOutTruth << ", the hidden law's candidate " << c.heldOutHidden
                     << "), " << c.wall_s << " s; first ranking " << c.firstRanking;
                for (double e : c.errors)
                    line << "  err " << percent(e);
                for (const auto& f : c.flags)
                    line << "  FLAG " << f;
                qInfo("%s", line.str().c_str());
            }
        }
        Tally tally;
        const std::string t = table(cases, wanted, o, tally);
        qInfo("%s", t.c_str());
        const double minCorrect = envDouble("GS_BENCH_CONFUSION_MIN_CORRECT", 1.0);
        QVERIFY2(tally.rightOrNear >= minCorrect * tally.visible, t.c_str());
        QVERIFY2(tally.endAtNone == tally.total, t.c_str());
        QVERIFY2(tally.errors.empty() || median(tally.errors) <= 0.2, t.c_str());
        QVERIFY2(tally.flags == 0, t.c_str());
    }
};

QTEST_APPLESS_MAIN(TestBenchConfusion)
#include "test_bench_confusion.moc"
