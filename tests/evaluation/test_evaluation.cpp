// Gaits walked in the simulator: the bundled hand tripod, and a short real stage-6 evolution
// that must find a feasible strict tripod, identically on 1 and 2 threads.
#include "../common/engine_under_test.h"
#include "common/error.h"
#include "common/resources.h"
#include "evaluation/gait_evaluator.h"
#include "evo/evolution.h"
#include "evo/seed_stats.h"
#include "evo/sim_fitness.h"
#include "evo/stage_run.h"
#include "evo/stages.h"
#include "gait/gait_file.h"

#include <QTest>
#include <cmath>

using namespace gs;

class TestEvaluation : public QObject {
    Q_OBJECT
private slots:
    void handTripodWalksStraightAndFeasibly() {
        evaluation::GaitEvaluator ev(test::modelUnderTest());
        const auto g = gait::loadGait(resourcePath("gaits/hand-tripod.json"));
        const auto e = ev.evaluate(g, 1.6);
        qInfo("hand tripod: %.4f m/s, lateral %.4f m, yaw %.2f deg", e.speed_mps, e.lateral_m,
              e.yaw_deg);
        QVERIFY(e.feasible);
        QVERIFY(e.speed_mps >= 0.06 && e.speed_mps <= 0.12);
        QVERIFY(std::abs(e.lateral_m) < 0.01);
        QVERIFY(std::abs(e.yaw_deg) < 3);
        QVERIFY(e.gridMinSupportLegs >= 3);
    }

    void unsafeGaitIsJudgedUnfit() {
        gait::Gait g = gait::Gait::makeDiscrete(16);
        for (int leg = 0; leg < 6; ++leg)
            for (int s = 0; s < 16; ++s)
                g.states[leg][s] = (s % 2) ? 3 : 4; // every leg in the air
        evaluation::GaitEvaluator ev(test::modelUnderTest());
        const auto e = ev.evaluate(g, 1.6);
        QVERIFY(!e.feasible);
        QVERIFY(e.fitness < 0);
        QVERIFY(!e.reasons.empty());
    }

    void paperFitnessIsDistanceOverTimeFeasibleOrNot() {
        gait::Gait g = gait::Gait::makeDiscrete(16);
        for (int leg = 0; leg < 6; ++leg)
            for (int s = 0; s < 16; ++s)
                g.states[leg][s] = (s % 2) ? 3 : 4; // every leg in the air
        evaluation::GaitEvaluator paper(test::modelUnderTest(), evaluation::FitnessMode::Paper);
        evaluation::GaitEvaluator feasible(test::modelUnderTest(),
                                           evaluation::FitnessMode::Feasible);
        const auto p = paper.evaluate(g, 1.6);
        const auto f = feasible.evaluate(g, 1.6);
        QVERIFY(!p.feasible && !f.feasible); // feasibility is reported either way
        QCOMPARE(p.reasons, f.reasons);
        QCOMPARE(p.fitness, p.speed_mps); // eq. 5
        QCOMPARE(f.fitness, f.speed_mps - evaluation::kInfeasiblePenalty_mps);
        QCOMPARE(p.gridMinSupportLegs, 0);
        // the grid's support is judged with the run (one place): its reason is listed
        bool grid = false;
        for (const std::string& why : p.reasons)
            grid = grid || why.find("gait grid") != std::string::npos;
        QVERIFY(grid);
        // a feasible gait gets its speed in both modes
        const auto hand = gait::loadGait(resourcePath("gaits/hand-tripod.json"));
        QCOMPARE(paper.evaluate(hand).fitness, feasible.evaluate(hand).fitness);
        // the modes are named in the cache key (the feasible one keeps the old key)
        const sim::SimModel m = test::modelUnderTest();
        QVERIFY(evo::fitnessKey(m, 1.6, evo::FitnessMode::Paper) !=
                evo::fitnessKey(m, 1.6, evo::FitnessMode::Feasible));
        QCOMPARE(evo::fitnessKey(m, 1.6, evo::FitnessMode::Feasible), sim::modelKey(m) + "/Ts=1.6");
        try {
            evaluation::fitnessModeFromName("fast", "--fitness");
            QFAIL("no error");
        } catch (const InputError& e) {
            QVERIFY(std::string(e.what()).find("--fitness") != std::string::npos);
            QVERIFY(std::string(e.what()).find("fast") != std::string::npos);
        }
    }

    void stagedRunsTakeTheModelsJointRanges() {
        // the CLI and the studio's wizard build staged runs with this one function
        sim::SimModel model = sim::defaultModel();
        model.robot.range_deg[1] = {-20, 35};
        evo::StageRunSettings s;
        s.stage = "1"; // continuous: the genes are bounded by the joint ranges
        s.seed = 4;
        s.seedGaits = {gait::loadGait(resourcePath("gaits/hand-tripod.json"))}; // discrete
        std::vector<std::string> skipped;
        const evo::EvolutionConfig c = evo::stageRunConfig(s, model, &skipped);
        QCOMPARE(c.jointRanges_deg[1].min_deg, -20.0);
        QCOMPARE(c.jointRanges_deg[1].max_deg, 35.0);
        QCOMPARE(c.controlPeriod_s, model.robot.controlPeriod_s);
        QCOMPARE(c.patience, evo::kPaperPatience);
        QVERIFY(c.seedGaits.empty());
        QCOMPARE(skipped.size(), size_t(1));
        QVERIFY(skipped[0].find("does not fit stage 1") != std::string::npos);
        s.stage = "6";
        QCOMPARE(evo::stageRunConfig(s, model).seedGaits.size(), size_t(1));
        // every continuous gene the EA draws stays inside the model's range
        evo::EvolutionConfig small = c;
        small.maxPopulation = 8;
        small.maxEvaluations = 6;
        evo::Evolution run(small, evo::simFitnessFactory(model, 0.4), evo::fitnessKey(model, 0.4));
        for (const evo::ScoredGait& g : run.run().finalPopulation)
            for (const auto& column : g.gait.refs_deg)
                for (int leg = 0; leg < 6; ++leg) {
                    QVERIFY(column[leg * 3 + 1] >= -20.0);
                    QVERIFY(column[leg * 3 + 1] <= 35.0);
                }
    }

    void coachPicksDistinctBestGaitsAndSharesAreCounted() {
        evo::EvolutionResult r;
        QVERIFY(evo::coachPick(r).empty()); // not run
        QCOMPARE(evo::feasibleShare(r), 0.0);
        const gait::Gait hand = gait::loadGait(resourcePath("gaits/hand-tripod.json"));
        gait::Gait other = hand;
        other.states[0][0] = (other.states[0][0] + 1) % 6;
        r.best = hand;
        evo::FitnessResult feasible, infeasible;
        feasible.feasible = true;
        r.finalPopulation = {{hand, feasible}, {hand, feasible}, {other, infeasible}};
        const std::vector<gait::Gait> pick = evo::coachPick(r, 5);
        QCOMPARE(pick.size(), size_t(2)); // the duplicate of the best is dropped
        QVERIFY(pick[0] == hand);
        QVERIFY(pick[1] == other);
        QCOMPARE(evo::coachPick(r, 1).size(), size_t(1));
        QCOMPARE(evo::feasibleShare(r), 2.0 / 3.0);
        // mean and sample sd over seeds (the CLI's summary and the studio's chart)
        std::vector<evo::HistoryPoint> a(2), b(1);
        a[0].evaluations = 10;
        a[0].bestFitness = 1;
        a[1].evaluations = 20;
        a[1].bestFitness = 3;
        b[0].evaluations = 15;
        b[0].bestFitness = 5;
        const evo::SeedStats at12 =
            evo::bestOverSeedsAt({&a, &b}, 12, evo::HistoryAxis::Evaluations);
        QCOMPARE(at12.runs, 1);
        QCOMPARE(at12.mean, 1.0);
        const evo::SeedStats at20 =
            evo::bestOverSeedsAt({&a, &b}, 20, evo::HistoryAxis::Evaluations);
        QCOMPARE(at20.runs, 2);
        QCOMPARE(at20.mean, 4.0);
        QCOMPARE(at20.sd, std::sqrt(2.0));
        QCOMPARE(at20.min, 3.0);
        QCOMPARE(at20.max, 5.0);
    }

    void shortStage6RunIsAFeasibleTripodOnAnyThreadCount() {
        const sim::SimModel model = test::modelUnderTest();
        evo::EvolutionConfig c = evo::configForStage("6");
        c.maxPopulation = 60;
        c.maxEvaluations = 80;
        c.seed = 3;
        std::string fingerprints[2];
        for (int t = 1; t <= 2; ++t) {
            c.threads = t;
            evo::Evolution run(c, evo::simFitnessFactory(model, 1.6), evo::fitnessKey(model, 1.6));
            const evo::EvolutionResult r = run.run();
            fingerprints[t - 1] = evo::resultFingerprint(r);
            QVERIFY(r.simulations <= r.evaluations);
            // stage 6: legs 1, 3, 5 play one sequence and 2, 4, 6 its phase shift
            for (int s = 0; s < 16; ++s) {
                const int a = r.best.stateAt(0, s);
                QCOMPARE(r.best.stateAt(2, s), a);
                QCOMPARE(r.best.stateAt(4, s), a);
                QCOMPARE(r.best.stateAt(1, s), robot::phaseShift(a));
            }
            if (t == 1)
                qInfo("stage 6, 80 evaluations: best %.4f m/s, feasible %d, %lld simulated",
                      r.bestFitness.speed_mps, r.bestFitness.feasible,
                      static_cast<long long>(r.simulations));
        }
        QCOMPARE(fingerprints[1], fingerprints[0]);
    }
};

QTEST_APPLESS_MAIN(TestEvaluation)
#include "test_evaluation.moc"
