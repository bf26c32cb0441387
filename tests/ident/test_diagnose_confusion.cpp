// Does `diagnose` name the effect hidden in a data set? For each effect of the library and
// each seed, data are synthesized from a model with that effect at random but bounded
// parameters (and a randomised servo), measured with the standard noise; then diagnosed
// from the default model. Prints the confusion table (truth x verdict).
//
// Environment: GS_CONFUSION_SEEDS (default 3), GS_CONFUSION_EFFECTS (comma list, default
// all effects and "none"), GS_CONFUSION_CANDIDATES (comma list: restrict the candidates;
// default all), GS_CONFUSION_MIN_CORRECT (share that must be right, default 1.0),
// GS_CONFUSION_CHANNELS ("all", the default, or "scored": DiagnoseOptions::allChannels).
#include "../common/env_options.h"
#include "common/rng.h"
#include "ident/diagnose.h"
#include "ident/synthesize.h"
#include "sim/model.h"
#include "sim/parameters.h"

#include <QtTest>

#include <algorithm>
#include <map>
#include <sstream>

using namespace gs;
using test::envDouble;
using test::envInt;
using test::splitList;

namespace {

/// Draws the hidden effect's parameters in a range where the effect is physically plain
/// (a 0.1 deg backlash is no diagnosis problem but a noise problem).
sim::SimModel truthWith(const std::string& effect, uint64_t seed) {
    uint64_t h = 1469598103934665603ull; // FNV-1a: the same draws on every platform
    for (unsigned char ch : effect)
        h = (h ^ ch) * 1099511628211ull;
    Rng rng(seed * 7919 + h);
    auto uniform = [&](double lo, double hi) { return rng.uniform(lo, hi); };
    sim::SimModel m = sim::defaultModel();
    m.base.servoGain_per_s = uniform(7, 12);
    m.base.omegaMax_rad_s = uniform(3.5, 5.5);
    m.base.trunkMass_kg = uniform(0.95, 1.15);
    if (effect == "none")
        return m;
    sim::setEffectEnabled(m, effect, true);
    const int leg = static_cast<int>(rng.below(robot::kLegs));
    if (effect == "backlash") {
        sim::setParameter(m, "backlash.width_deg", uniform(2.5, 6));
    } else if (effect == "latency") {
        sim::setParameter(m, "latency.delay_ms", uniform(25, 80));
    } else if (effect == "joint_friction") {
        sim::setParameter(m, "joint_friction.coulomb_nm", uniform(0.1, 0.25));
        sim::setParameter(m, "joint_friction.viscous_nms", uniform(0.0, 0.03));
    } else if (effect == "deadband") {
        sim::setParameter(m, "deadband.width_deg", uniform(1.5, 4));
    } else if (effect == "soft_floor") {
        sim::setParameter(m, "soft_floor.stiffness_n_per_m", uniform(800, 3000));
        sim::setParameter(m, "soft_floor.damping_ns_per_m", uniform(20, 80));
    } else if (effect == "foot_friction") {
        sim::setParameter(m, "foot_friction.mu", uniform(0.25, 0.5));
    } else if (effect == "payload") {
        sim::setParameter(m, "payload.mass_kg", uniform(0.25, 0.6));
        sim::setParameter(m, "payload.x_m", uniform(-0.03, 0.03));
        sim::setParameter(m, "payload.y_m", uniform(-0.06, 0.06));
    } else if (effect == "weak_servo") {
        // a femur or tibia servo: a weak coxa servo carries no load and shows nowhere
        sim::setEffectJoint(m, effect, robot::jointIndex(leg, 1 + static_cast<int>(rng.below(2))));
        sim::setParameter(m, "weak_servo.torque_nm", uniform(0.2, 0.45));
    } else if (effect == "sensor_offset") {
        sim::setEffectJoint(
            m, effect, robot::jointIndex(leg, static_cast<int>(rng.below(robot::kJointsPerLeg))));
        const double magnitude = uniform(2, 5);
        sim::setParameter(m, "sensor_offset.offset_deg",
                          rng.uniform() < 0.5 ? -magnitude : magnitude);
    } else {
        // Any other effect of the library: each parameter from the range its effect declares
        // plain to see, a one-joint effect on a femur or tibia.
        const sim::Effect& e = *sim::effectNamed(effect);
        for (const sim::ParameterSpec& p : e.description().parameters)
            sim::setParameter(m, effect + "." + p.key,
                              p.plainMax > p.plainMin ? uniform(p.plainMin, p.plainMax)
                                                      : p.defaultValue);
        if (e.description().joints == sim::JointSelector::One)
            sim::setEffectJoint(m, effect,
                                robot::jointIndex(leg, 1 + static_cast<int>(rng.below(2))));
    }
    return m;
}

double median(std::vector<double> v) {
    if (v.empty())
        return 0;
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// Whether `value` sits on one of the effect's start-grid values (to 1e-6 relative): the fit
/// never moved it.
bool onStartGrid(const sim::Effect& e, double value) {
    for (bool all : {false, true})
        for (const auto& point : e.startGrid(all))
            for (double start : point)
                if (std::abs(value - start) <= 1e-6 * std::max(1.0, std::abs(start)))
                    return true;
    return false;
}

/// When the verdict names the hidden effect: each of its parameters' estimate against the
/// truth (relative error appended to `errors`; those left on a start-grid point to `onGrid`).
/// Returns the line the log shows.
std::string parameterErrors(const sim::SimModel& truth, const ident::DiagnoseResult& r,
                            const std::string& effect, std::vector<double>& errors,
                            std::vector<std::string>& onGrid) {
    if (r.verdict != effect || effect == "none" || r.ranking.empty())
        return " -";
    const ident::CandidateResult& winner = r.ranking.front();
    const sim::Effect& e = *sim::effectNamed(effect);
    std::ostringstream out;
    out.precision(4);
    for (const sim::ParameterSpec& p : e.description().parameters) {
        const std::string name = effect + "." + p.key;
        const auto it = winner.values.find(name);
        if (it == winner.values.end())
            continue;
        const double t = sim::getParameter(truth, name), v = it->second;
        const double err = std::abs(t) > 1e-12 ? std::abs(v / t - 1) : std::abs(v);
        errors.push_back(err);
        out << " " << name << "=" << v << " (truth " << t << ", " << 100 * err << " %)";
        if (onStartGrid(e, v)) {
            onGrid.push_back(name + " = " + std::to_string(v) + " (seed of " + effect + ")");
            out << " ON A START POINT";
        }
    }
    return out.str();
}

} // namespace

class TestDiagnoseConfusion : public QObject {
    Q_OBJECT
private slots:
    void confusionTable() {
        std::vector<std::string> effects = splitList(std::getenv("GS_CONFUSION_EFFECTS"));
        if (effects.empty()) {
            for (const auto& e : sim::allEffects())
                if (sim::effectNamed(e.name)->description().diagnosis.setups !=
                    sim::Setups::Bench) // the servo bench's effects: test_bench_diagnose
                    effects.push_back(e.name);
            effects.push_back("none");
        }
        const int seeds = envInt("GS_CONFUSION_SEEDS", 3);
        const int firstSeed = envInt("GS_CONFUSION_FIRST_SEED", 1); // to add seeds to a table
        const std::vector<std::string> candidates =
            splitList(std::getenv("GS_CONFUSION_CANDIDATES"));
        const char* channels = std::getenv("GS_CONFUSION_CHANNELS");
        const bool allChannels = !channels || std::string(channels) != "scored";
        std::map<std::string, std::map<std::string, int>> table;
        int correct = 0, total = 0;
        double slowest = 0;
        std::vector<double> paramErrors; // |estimate/truth - 1| of each named effect's parameter
        std::vector<std::string> onGrid; // estimates left on a start-grid point
        for (const auto& effect : effects) {
            for (int seed = firstSeed; seed < firstSeed + seeds; ++seed) {
                const sim::SimModel truth = truthWith(effect, static_cast<uint64_t>(seed));
                ident::SynthesizeOptions so;
                so.seed = static_cast<uint64_t>(seed) + 100;
                const ident::Dataset data = ident::synthesizeDataset(truth, so);
                ident::DiagnoseOptions o;
                o.candidates = candidates;
                o.allChannels = allChannels;
                const ident::DiagnoseResult r = ident::diagnose(sim::defaultModel(), data, o);
                ++table[effect][r.verdict];
                correct += r.verdict == effect;
                ++total;
                slowest = std::max(slowest, r.wall_s);
                const std::string estimates =
                    parameterErrors(truth, r, effect, paramErrors, onGrid);
                std::ostringstream hidden;
                for (const auto& name : sim::freeParameterNames(truth))
                    hidden << " " << name << "=" << sim::getParameter(truth, name);
                for (const sim::Effect* e : sim::effectRegistry())
                    if (e->description().joints == sim::JointSelector::One &&
                        sim::effectEnabled(truth, e->name()))
                        hidden << " on " << sim::jointName(sim::effectJoint(truth, e->name()));
                std::ostringstream ranking;
                for (const auto& c : r.ranking)
                    ranking << " " << c.effect << (c.joint.empty() ? "" : "@" + c.joint) << "="
                            << c.score << (c.significant ? "*" : "");
                qInfo("%s seed %d (truth:%s) -> %s (%.0f s): %s\n  ranking (score, * "
                      "significant):%s\n  estimates:%s",
                      effect.c_str(), seed, hidden.str().c_str(), r.verdict.c_str(), r.wall_s,
                      r.explanation.c_str(), ranking.str().c_str(), estimates.c_str());
            }
        }
        std::ostringstream s;
        s << "\n| hidden \\ verdict |";
        std::vector<std::string> columns = effects;
        for (const auto& [truth, row] : table)
            for (const auto& [verdict, n] : row)
                if (std::find(columns.begin(), columns.end(), verdict) == columns.end())
                    columns.push_back(verdict);
        for (const auto& c : columns)
            s << " " << c << " |";
        s << "\n|---|";
        for (size_t i = 0; i < columns.size(); ++i)
            s << "---|";
        for (const auto& effect : effects) {
            s << "\n| " << effect << " |";
            for (const auto& c : columns) {
                const int n = table[effect].count(c) ? table[effect][c] : 0;
                s << " " << (n ? std::to_string(n) : "") << " |";
            }
        }
        s << "\n"
          << correct << " of " << total << " named correctly; slowest diagnosis " << slowest
          << " s\nparameter errors of the named effects: " << paramErrors.size()
          << " estimates, median " << 100 * median(paramErrors) << " %, largest "
          << 100 * (paramErrors.empty() ? 0
                                        : *std::max_element(paramErrors.begin(), paramErrors.end()))
          << " %; on a start-grid point: " << onGrid.size();
        for (const auto& g : onGrid)
            s << "\n  " << g;
        qInfo("%s", s.str().c_str());
        const double need = envDouble("GS_CONFUSION_MIN_CORRECT", 1.0);
        QVERIFY2(correct >= need * total - 1e-9, s.str().c_str());
    }
};

QTEST_APPLESS_MAIN(TestDiagnoseConfusion)
#include "test_diagnose_confusion.moc"
