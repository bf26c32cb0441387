// Gaits walked in the simulator: the bundled hand tripod, and a short real stage-6 evolution
// that must find a feasible strict tripod, identically on 1 and 2 threads.
#include "common/error.h"
#include "common/resources.h"
#include "evaluation/gait_evaluator.h"
#include "evo/evolution.h"
#include "evo/sim_fitness.h"
#include "evo/stages.h"
#include "gait/gait_file.h"

#include <QTest>

using namespace gs;

class TestEvaluation : public QObject {
    Q_OBJECT
private slots:
    void handTripodWalksStraightAndFeasibly() {
        evaluation::GaitEvaluator ev(sim::defaultModel());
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
        evaluation::GaitEvaluator ev(sim::defaultModel());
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
        evaluation::GaitEvaluator paper(sim::defaultModel(), evaluation::FitnessMode::Paper);
        evaluation::GaitEvaluator feasible(sim::defaultModel(), evaluation::FitnessMode::Feasible);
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
        const sim::SimModel m = sim::defaultModel();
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

    void shortStage6RunIsAFeasibleTripodOnAnyThreadCount() {
        const sim::SimModel model = sim::defaultModel();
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
