// The population-level EA with cheap analytic fitness functions: optimum found, equilibrium
// population, determinism over thread counts, cache, checkpoint/resume, cancel, event rates.
#include "common/error.h"
#include "common/json_util.h"
#include "common/resources.h"
#include "evo/evolution.h"
#include "evo/operators.h"
#include "evo/stages.h"
#include "gait/gait_file.h"
#include "gait/genotype.h"

#include <QTemporaryDir>
#include <QTest>
#include <atomic>
#include <cmath>
#include <memory>
#include <set>

using namespace gs;
using namespace gs::evo;

namespace {

/// A strict tripod: leg 1 plays `tripodLeg1`, {1,3,5} together, {2,4,6} its shift.
gait::Gait tripodTarget(int steps) {
    static const int cycle[] = {5, 0, 1, 1, 2, 3, 4, 5};
    gait::Genotype g =
        gait::makeGenotype(gait::Encoding::Discrete, {false, true, true}, steps, 0.1);
    for (int c = 0; c < steps; ++c)
        g.states[static_cast<size_t>(c)] = cycle[c % 8];
    return gait::toGait(g, "target");
}

/// Fraction of played cells (6 legs × steps) equal to the target's; counts its calls.
class MatchTarget : public FitnessFunction {
public:
    MatchTarget(gait::Gait target, std::atomic<int64_t>* calls)
        : target_(std::move(target)), calls_(calls) {}
    FitnessResult evaluate(const gait::Gait& g) override {
        if (calls_)
            ++*calls_;
        int match = 0;
        for (int t = 0; t < target_.steps; ++t)
            for (int leg = 0; leg < 6; ++leg)
                match += g.stateAt(leg, t) == target_.stateAt(leg, t) ? 1 : 0;
        FitnessResult r;
        r.fitness = static_cast<double>(match) / (6.0 * target_.steps);
        r.speed_mps = 0.1 * r.fitness;
        r.distance_m = r.speed_mps * target_.cycleTime_s();
        r.feasible = g.minSupportLegs() >= 3;
        r.minSupportLegs = g.minSupportLegs();
        return r;
    }

private:
    gait::Gait target_;
    std::atomic<int64_t>* calls_;
};

FitnessFactory matchFactory(int steps, std::atomic<int64_t>* calls = nullptr) {
    return [steps, calls] { return std::make_unique<MatchTarget>(tripodTarget(steps), calls); };
}

/// Continuous: closeness of every played reference to 10 degrees.
class NearTen : public FitnessFunction {
public:
    FitnessResult evaluate(const gait::Gait& g) override {
        double err = 0;
        for (int t = 0; t < g.steps; ++t)
            for (int j = 0; j < 18; ++j)
                err += std::abs(g.refAt_deg(j, t) - 10.0);
        FitnessResult r;
        r.fitness = -err / (18.0 * g.steps);
        r.feasible = true;
        return r;
    }
};

/// Throws for every gait whose leg 1 starts in state 3.
class Fragile : public FitnessFunction {
public:
    FitnessResult evaluate(const gait::Gait& g) override {
        if (g.stateAt(0, 0) == 3)
            throw std::runtime_error("simulation blew up");
        FitnessResult r;
        r.fitness = g.supportCount(0);
        return r;
    }
};

EvolutionConfig smallConfig(const std::string& stage, int64_t maxEvaluations, uint64_t seed = 7) {
    EvolutionConfig c = configForStage(stage);
    c.maxPopulation = 60;
    c.maxEvaluations = maxEvaluations;
    c.maxIterations = 0;
    c.seed = seed;
    return c;
}

EvolutionResult runWith(EvolutionConfig c, int threads, const FitnessFactory& f,
                        const ProgressCallback& cb = {}) {
    c.threads = threads;
    Evolution evo(c, f, "analytic-match");
    return evo.run(cb);
}

} // namespace

class TestEvo : public QObject {
    Q_OBJECT

private slots:
    void stagePresets() {
        QCOMPARE(evo::stagePresets().size(), size_t(7));
        const std::pair<const char*, double> speeds[] = {
            {"2", 0.073}, {"3", 0.08}, {"4", 0.093}, {"5", 0.086}, {"6", 0.098}};
        for (const auto& [name, speed] : speeds) {
            QVERIFY(stagePreset(name).paperSpeed_mps.has_value());
            QCOMPARE(*stagePreset(name).paperSpeed_mps, speed);
            QVERIFY(!stagePreset(name).description.empty());
        }
        QVERIFY(stagePreset("1").encoding == gait::Encoding::Continuous);
        QCOMPARE(*stagePreset("1").paperSpeed_mps, 0.125);
        QCOMPARE(*stagePreset("6c").paperSpeed_mps, 0.099);
        QVERIFY((stagePreset("3").rules == gait::GaitRules{true, false, false}));
        // paper 5.4/5.5: stages 4 and 5 keep the cyclic property; 5 derives the right side only
        QVERIFY((stagePreset("4").rules == gait::GaitRules{true, true, false}));
        QVERIFY((stagePreset("5").rules == gait::GaitRules{true, false, true, true}));
        QCOMPARE(gait::freeLegs(stagePreset("5").rules).size(), size_t(4));
        QVERIFY((stagePreset("6").rules == gait::GaitRules{false, true, true}));
        QVERIFY(stagePreset("6c").encoding == gait::Encoding::Continuous);
        // 6c: the stride of leg 1 is the cycle-length gene, the shift half of it
        QVERIFY((stagePreset("6c").rules == gait::GaitRules{true, true, true}));
        QCOMPARE(configForStage("5").stage, std::string("5"));
        try {
            stagePreset("7");
            QFAIL("no error");
        } catch (const InputError& e) {
            QVERIFY(std::string(e.what()).find("6c") != std::string::npos);
        }
    }

    void configIsValidated() {
        EvolutionConfig c = configForStage("2");
        c.maxPopulation = 2;
        try {
            Evolution evo(c, matchFactory(16), "m");
            QFAIL("no error");
        } catch (const InputError& e) {
            QVERIFY(std::string(e.what()).find("max_population") != std::string::npos);
        }
        QCOMPARE(configForStage("2").steps(), 16);
    }

    void crossoverExchangesWholeColumns() {
        EvolutionConfig c = configForStage("4"); // three free legs per column, periodic
        Rng rng(3);
        std::set<int> cutColumns;
        for (int trial = 0; trial < 200; ++trial) {
            gait::Genotype a = randomGenotype(c, rng), b = randomGenotype(c, rng);
            a.cycleLength = 5;
            b.cycleLength = 9;
            auto [x, y] = crossover(a, b, rng);
            QCOMPARE(x.cycleLength, a.cycleLength);
            QCOMPARE(y.cycleLength, b.cycleLength);
            int swapped = 0;
            for (int col = 0; col < 16; ++col) {
                bool fromB = true, fromA = true;
                for (int k = 0; k < 3; ++k) {
                    const size_t i = static_cast<size_t>(col * 3 + k);
                    fromA = fromA && x.states[i] == a.states[i] && y.states[i] == b.states[i];
                    fromB = fromB && x.states[i] == b.states[i] && y.states[i] == a.states[i];
                }
                QVERIFY(fromA || fromB);
                if (!fromA) {
                    ++swapped;
                    cutColumns.insert(col);
                    // only columns both children play: 1 .. min(L) - 1
                    QVERIFY2(col >= 1 && col < 5, std::to_string(col).c_str());
                }
            }
            QVERIFY(swapped >= 1); // never a copy of a parent (random parents differ)
        }
        QCOMPARE(cutColumns, (std::set<int>{1, 2, 3, 4})); // the last active column too
    }

    void crossoverOfShortCyclesChangesThePhenotype() {
        // Periodic stage with L = 2..5: cuts over all 16 columns would mostly fall in unplayed
        // columns and copy a parent; over the active ones every child of differing parents
        // differs from its first parent.
        EvolutionConfig c = configForStage("3");
        Rng rng(8);
        int copies = 0;
        const int trials = 400;
        for (int trial = 0; trial < trials; ++trial) {
            gait::Genotype a = randomGenotype(c, rng), b = randomGenotype(c, rng);
            a.cycleLength = rng.intIn(2, 5);
            b.cycleLength = rng.intIn(2, 5);
            const auto children = crossover(a, b, rng);
            copies +=
                gait::toGait(children.first).expand(16).states == gait::toGait(a).expand(16).states
                    ? 1
                    : 0;
        }
        qInfo("children equal to their first parent: %d of %d", copies, trials);
        QVERIFY(copies < trials / 50);
    }

    void mutationChangesOneGene() {
        for (const char* stage : {"2", "3", "5", "1", "6c"}) {
            EvolutionConfig c = configForStage(stage);
            Rng rng(4);
            for (int trial = 0; trial < 300; ++trial) {
                const gait::Genotype a = randomGenotype(c, rng);
                gait::Genotype b = a;
                mutate(b, c, rng);
                int changed = a.cycleLength != b.cycleLength ? 1 : 0;
                for (size_t i = 0; i < a.states.size(); ++i)
                    changed += a.states[i] != b.states[i] ? 1 : 0;
                for (size_t i = 0; i < a.refs_deg.size(); ++i) {
                    changed += a.refs_deg[i] != b.refs_deg[i] ? 1 : 0;
                    const auto& r = c.jointRanges_deg[i % 3];
                    QVERIFY(b.refs_deg[i] >= r.min_deg && b.refs_deg[i] <= r.max_deg);
                }
                QVERIFY2(changed <= 1, stage);
                QVERIFY2(c.encoding == gait::Encoding::Continuous || changed == 1, stage);
                QVERIFY(b.cycleLength >= 2 && b.cycleLength <= 16);
            }
        }
    }

    void findsTheOptimum() {
        // Stage 6 (only leg 1 free): the strict tripod target is reachable exactly.
        EvolutionConfig c = smallConfig("6", 30000);
        c.patience = 0;
        const EvolutionResult r = runWith(c, 2, matchFactory(16));
        QCOMPARE(r.bestFitness.fitness, 1.0);
        QCOMPARE(r.best.expand(16).states, tripodTarget(16).expand(16).states);
        // Stage 4 (three free legs, 48 genes)
        const EvolutionResult r4 = runWith(smallConfig("4", 60000), 2, matchFactory(16));
        QCOMPARE(r4.bestFitness.fitness, 1.0);
    }

    void populationSettlesNearThreeQuarters() {
        EvolutionConfig c = configForStage("2");
        c.maxPopulation = 200;
        c.maxIterations = 8000;
        c.maxEvaluations = 0;
        const EvolutionResult r = runWith(c, 1, matchFactory(16));
        double sum = 0;
        int n = 0;
        for (const HistoryPoint& h : r.history)
            if (h.iteration >= 2000) {
                sum += h.populationSize;
                ++n;
            }
        const double share = sum / n / c.maxPopulation;
        qInfo("equilibrium population share %.3f of Mp (theory (1+sqrt 13)/6 = 0.768)", share);
        QVERIFY2(share > 0.65 && share < 0.85, std::to_string(share).c_str());
    }

    void eventRatesMatchPmAndPr() {
        EvolutionConfig c = configForStage("3");
        c.maxPopulation = 200;
        c.maxIterations = 8000;
        c.maxEvaluations = 0;
        const EvolutionResult r = runWith(c, 2, matchFactory(16));
        const EventCounts& e = r.events;
        QCOMPARE(e.meetings + e.clones, r.iterations);
        QCOMPARE(e.reproductions + e.fights, e.meetings);
        // binomial spread: sd <= sqrt(n)/2
        const double sd = std::sqrt(static_cast<double>(r.iterations)) / 2;
        QVERIFY2(
            std::abs(e.meetings - e.expectedMeetings) < 5 * sd,
            (std::to_string(e.meetings) + " vs " + std::to_string(e.expectedMeetings)).c_str());
        QVERIFY2(
            std::abs(e.reproductions - e.expectedReproductions) < 5 * sd,
            (std::to_string(e.reproductions) + " vs " + std::to_string(e.expectedReproductions))
                .c_str());
        const double meetShare = static_cast<double>(e.meetings) / r.iterations;
        QVERIFY(meetShare > 0.65 && meetShare < 0.85); // Pm = Cp/Mp near equilibrium
        // every offspring and mutant is a fitness request, clones are not
        QCOMPARE(r.evaluations, r.history.front().populationSize + 2 * e.reproductions + e.clones);
        QCOMPARE(static_cast<int64_t>(r.finalPopulation.size()),
                 r.history.front().populationSize + 2 * e.reproductions + e.clones - e.fights);
    }

    void deterministicForAnyThreadCount() {
        for (const char* stage : {"3", "1"}) {
            EvolutionConfig c = smallConfig(stage, 1500, 99);
            const FitnessFactory f =
                c.encoding == gait::Encoding::Discrete
                    ? matchFactory(16)
                    : FitnessFactory([] { return std::make_unique<NearTen>(); });
            const std::string one = resultFingerprint(runWith(c, 1, f));
            QCOMPARE(resultFingerprint(runWith(c, 2, f)), one);
            QCOMPARE(resultFingerprint(runWith(c, 4, f)), one);
            QCOMPARE(resultFingerprint(runWith(c, 1, f)), one);
            c.seed = 100;
            QVERIFY(resultFingerprint(runWith(c, 1, f)) != one);
        }
    }

    void cacheAvoidsRepeatedSimulations() {
        std::atomic<int64_t> calls{0};
        EvolutionConfig c = smallConfig("6", 3000);
        c.cycleTime_s = 0.4; // 4 steps, 6^4 = 1296 phenotypes
        const EvolutionResult r = runWith(c, 3, matchFactory(4, &calls));
        // the budget is new work: 3000 distinct phenotypes do not exist, so the run stops at
        // ten times the budget in requests
        QCOMPARE(r.stopReason, StopReason::MaxEvaluations);
        QVERIFY(r.evaluations >= 30000);
        QCOMPARE(r.simulations, calls.load());
        QVERIFY2(r.simulations < r.evaluations / 2,
                 (std::to_string(r.simulations) + " of " + std::to_string(r.evaluations)).c_str());
        QVERIFY(r.simulations <= 1296);
        // periodic genotypes with unplayed columns share phenotypes, too
        std::atomic<int64_t> calls3{0};
        const EvolutionResult r3 = runWith(smallConfig("3", 2000), 2, matchFactory(16, &calls3));
        QCOMPARE(r3.simulations, calls3.load());
        QVERIFY(r3.simulations < r3.evaluations);
    }

    void budgetAndFiguresCountNewEvaluationsOnly() {
        std::atomic<int64_t> calls{0};
        EvolutionConfig c = smallConfig("3", 500);
        const EvolutionResult r = runWith(c, 2, matchFactory(16, &calls));
        QCOMPARE(r.stopReason, StopReason::MaxEvaluations);
        QCOMPARE(r.simulations, calls.load());
        QVERIFY(r.simulations >= 500 && r.simulations < 500 + 2 * c.batchSize);
        QVERIFY(r.evaluations > r.simulations); // the cache answered some requests ...
        QCOMPARE(r.history.back().evaluations, r.simulations); // ... which are no work
        for (size_t i = 1; i < r.history.size(); ++i)
            QVERIFY(r.history[i].evaluations >= r.history[i - 1].evaluations);
    }

    void patienceIsThePaperStop() {
        EvolutionConfig c = smallConfig("6", 0);
        c.patience = 300;
        const EvolutionResult r = runWith(c, 1, matchFactory(16));
        QCOMPARE(r.stopReason, StopReason::Patience);
        int64_t lastImprovement = 0;
        for (size_t i = 1; i < r.history.size(); ++i)
            if (r.history[i].bestFitness > r.history[i - 1].bestFitness)
                lastImprovement = r.history[i].iteration;
        QVERIFY(r.iterations - lastImprovement >= 300 - c.batchSize); // history: per batch
        QVERIFY(r.iterations - lastImprovement < 300 + 2 * c.batchSize);
    }

    void checkpointResumeIsIdentical() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        for (const char* stage : {"5", "6c"}) {
            EvolutionConfig c = smallConfig(stage, 400, 5);
            const FitnessFactory f =
                c.encoding == gait::Encoding::Discrete
                    ? matchFactory(16)
                    : FitnessFactory([] { return std::make_unique<NearTen>(); });
            const EvolutionResult whole = runWith(c, 2, f);

            EvolutionConfig half = c;
            half.maxEvaluations = 200;
            half.threads = 1;
            Evolution first(half, f, "analytic-match");
            const EvolutionResult partial = first.run();
            QVERIFY(partial.simulations >= 200 && partial.simulations < 400);
            const std::string path = dir.filePath("checkpoint.json").toStdString();
            first.saveCheckpoint(path);

            Evolution second = Evolution::resume(path, f, "analytic-match");
            QCOMPARE(second.state().iterations, partial.iterations);
            second.setLimits(0, 400, 0);
            second.setThreads(4);
            const EvolutionResult resumed = second.run();
            QCOMPARE(resumed.evaluations, whole.evaluations);
            QCOMPARE(resumed.simulations, whole.simulations);
            QCOMPARE(resumed.iterations, whole.iterations);
            QVERIFY(resumed.history == whole.history);
            QVERIFY(resumed.best == whole.best);
            QVERIFY(resumed.bestFitness == whole.bestFitness);
            QVERIFY(resumed.events == whole.events);
            QCOMPARE(resultFingerprint(resumed), resultFingerprint(whole));
        }
    }

    void checkpointFromInsideTheProgressCallback() {
        // The CLI saves periodically from the callback (the state is at a batch boundary).
        QTemporaryDir dir;
        const std::string path = dir.filePath("periodic.json").toStdString();
        const EvolutionConfig c = smallConfig("3", 600, 21);
        const EvolutionResult whole = runWith(c, 1, matchFactory(16));
        Evolution evo(c, matchFactory(16), "analytic-match");
        int batches = 0;
        evo.run([&](const Progress&) -> bool {
            if (++batches == 10)
                evo.saveCheckpoint(path);
            return batches < 25; // "Ctrl-C" later on
        });
        Evolution resumed = Evolution::resume(path, matchFactory(16), "analytic-match");
        QCOMPARE(resultFingerprint(resumed.run()), resultFingerprint(whole));
    }

    void resumeRefusesAnotherModel() {
        QTemporaryDir dir;
        const std::string path = dir.filePath("cp.json").toStdString();
        Evolution evo(smallConfig("6", 100), matchFactory(16), "model-a");
        evo.run();
        evo.saveCheckpoint(path);
        try {
            Evolution::resume(path, matchFactory(16), "model-b");
            QFAIL("no error");
        } catch (const InputError& e) {
            const std::string m = e.what();
            QVERIFY2(m.find(path) != std::string::npos &&
                         m.find("model_key") != std::string::npos &&
                         m.find("model-a") != std::string::npos,
                     m.c_str());
        }
        // a checkpoint before the first run resumes too
        Evolution fresh(smallConfig("6", 100), matchFactory(16), "model-a");
        fresh.saveCheckpoint(path);
        Evolution again = Evolution::resume(path, matchFactory(16), "model-a");
        QCOMPARE(resultFingerprint(again.run()),
                 resultFingerprint(runWith(smallConfig("6", 100), 1, matchFactory(16))));
    }

    void cancelStopsAtABatchBoundaryAndContinues() {
        EvolutionConfig c = smallConfig("2", 2000);
        int batches = 0;
        bool fractionOk = true;
        Evolution evo(c, matchFactory(16), "analytic-match");
        const EvolutionResult stopped =
            evo.run([&batches, &fractionOk, &evo](const Progress& p) -> bool {
                fractionOk = fractionOk && p.fraction >= 0 && p.fraction <= 1 &&
                             p.fraction == evo.status().fractionDone && p.stage == "evolve" &&
                             p.done == evo.status().simulations;
                return ++batches < 3;
            });
        QVERIFY(fractionOk);
        QVERIFY(stopped.stopReason == StopReason::Cancelled);
        QCOMPARE(batches, 3);
        QCOMPARE(stopped.iterations, int64_t(3 * c.batchSize));
        QCOMPARE(stopped.history.size(), size_t(4)); // initial + 3 batches
        const EvolutionResult finished = evo.run();
        QVERIFY(finished.stopReason == StopReason::MaxEvaluations);
        QCOMPARE(resultFingerprint(finished), resultFingerprint(runWith(c, 1, matchFactory(16))));
    }

    void patienceStops() {
        EvolutionConfig c = smallConfig("6", 0);
        c.cycleTime_s = 0.4;
        c.patience = 300;
        const EvolutionResult r = runWith(c, 1, matchFactory(4));
        QVERIFY(r.stopReason == StopReason::Patience);
        QCOMPARE(r.bestFitness.fitness, 1.0);
    }

    void seedGaitsJoinTheInitialPopulation() {
        EvolutionConfig c = smallConfig("3", 50);
        c.seedGaits.push_back(gait::loadGait(resourcePath("gaits/hand-tripod.json")));
        const double seedFitness = MatchTarget(tripodTarget(16), nullptr)
                                       .evaluate(c.seedGaits[0])
                                       .fitness; // 0.875: not quite the strict tripod
        const EvolutionResult r = runWith(c, 1, matchFactory(16));
        QCOMPARE(r.history.front().bestFitness, seedFitness); // in the initial population
        QVERIFY(r.bestFitness.fitness >= seedFitness);
        QVERIFY(r.warnings.empty());
        EvolutionConfig six = smallConfig("6", 50);
        six.seedGaits = c.seedGaits; // not a strict tripod: recast, with a warning
        const EvolutionResult r6 = runWith(six, 1, matchFactory(16));
        QCOMPARE(r6.warnings.size(), size_t(1));
        QVERIFY(r6.warnings[0].find("Hand-designed tripod") != std::string::npos);
    }

    void failingEvaluationsAreUnfitNotFatal() {
        EvolutionConfig c = smallConfig("2", 300);
        const EvolutionResult r = runWith(c, 2, [] { return std::make_unique<Fragile>(); });
        QVERIFY(!r.warnings.empty());
        QVERIFY(r.warnings[0].find("simulation blew up") != std::string::npos);
        QVERIFY(std::isfinite(r.bestFitness.fitness));
        QVERIFY(r.best.stateAt(0, 0) != 3);
    }

    void continuousStaysInsideTheJointRanges() {
        EvolutionConfig c = smallConfig("1", 1500);
        const EvolutionResult r = runWith(c, 2, [] { return std::make_unique<NearTen>(); });
        QVERIFY(r.history.back().bestFitness > r.history.front().bestFitness);
        for (const ScoredGait& s : r.finalPopulation)
            gait::validateGait(s.gait, "final population", c.jointRanges_deg);
        QCOMPARE(r.best.encoding, gait::Encoding::Continuous);
    }

    void bestGaitIsASavableGait() {
        QTemporaryDir dir;
        const EvolutionResult r = runWith(smallConfig("5", 300), 1, matchFactory(16));
        const std::string path = dir.filePath("best.json").toStdString();
        gait::saveGait(r.best, path);
        QVERIFY(gait::loadGait(path) == r.best);
        QVERIFY(r.best.rules.periodic && r.best.rules.ipsilateral);
        QVERIFY(r.finalPopulation.front().fitness.fitness >=
                r.finalPopulation.back().fitness.fitness);
    }
};

QTEST_APPLESS_MAIN(TestEvo)
#include "test_evo.moc"
