// Evolution on the MuJoCo engine: one mjData per worker over one shared mjModel, so the same
// seed gives a bit-identical run in 1 and 2 threads (and another seed another run).
#include "evo/evolution.h"
#include "evo/result.h"
#include "evo/sim_fitness.h"
#include "evo/stages.h"
#include "sim/model.h"

#include <QTest>

using namespace gs;

class TestEvoMujoco : public QObject {
    Q_OBJECT
private slots:
    void deterministicForOneAndTwoThreads() {
        sim::SimModel model = sim::defaultModel();
        model.engine = sim::Engine::Mujoco;
        evo::EvolutionConfig c = evo::configForStage("6");
        c.maxPopulation = 12;
        c.maxEvaluations = 36;
        c.maxIterations = 0;
        c.seed = 11;
        const evo::FitnessFactory f = evo::simFitnessFactory(model, 1.6);
        const std::string key = evo::fitnessKey(model, 1.6);
        auto run = [&](int threads, uint64_t seed) {
            evo::EvolutionConfig k = c;
            k.threads = threads;
            k.seed = seed;
            evo::Evolution e(k, f, key);
            return evo::resultFingerprint(e.run());
        };
        const std::string one = run(1, 11);
        QCOMPARE(run(2, 11), one);
        QVERIFY(run(2, 12) != one);
    }
};

QTEST_APPLESS_MAIN(TestEvoMujoco)
#include "test_evo_mujoco.moc"
