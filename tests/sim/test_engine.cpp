// The engine interface (sim/engine.h): the engine travels with the model (model file, key),
// an engine this build lacks is refused with a clear message, and, with the MuJoCo engine
// built, the engine-specific behaviour: the hand tripod walks within 10 % of ODE's speed,
// effects without a MuJoCo counterpart are refused, others act, reset is bit-identical.
#include "common/error.h"
#include "common/resources.h"
#include "evaluation/gait_evaluator.h"
#include "gait/gait_file.h"
#include "sim/effects/registry.h"
#include "sim/engine.h"
#include "sim/simulator.h"

#include <QTest>
#include <cmath>

using namespace gs;

namespace {

sim::SimModel mujocoModel() {
    sim::SimModel m = sim::defaultModel();
    m.engine = sim::Engine::Mujoco;
    return m;
}

double tripodSpeed(const sim::SimModel& model) {
    evaluation::GaitEvaluator evaluator(model);
    return evaluator.evaluate(gait::loadGait(resourcePath("gaits/hand-tripod.json"))).speed_mps;
}

} // namespace

class TestEngine : public QObject {
    Q_OBJECT
private slots:
    void engineTravelsWithTheModel() {
        const sim::SimModel ode = sim::defaultModel();
        QCOMPARE(ode.engine, sim::Engine::Ode);
        QVERIFY(sim::modelToJson(ode).find("\"engine\"") == std::string::npos);
        const sim::SimModel mj = mujocoModel();
        QVERIFY(sim::modelKey(mj) != sim::modelKey(ode));
        const sim::SimModel back = sim::parseModel(sim::modelToJson(mj), "mj.json");
        QCOMPARE(back.engine, sim::Engine::Mujoco);
        QCOMPARE(sim::modelKey(back), sim::modelKey(mj));
        std::string text = sim::modelToJson(ode);
        text.insert(text.rfind('}'), ",\"engine\": \"bullet\"");
        try {
            sim::parseModel(text, "bad.json");
            QFAIL("an unknown engine was accepted");
        } catch (const InputError& e) {
            QVERIFY(std::string(e.what()).find("engine") != std::string::npos);
        }
    }

    void missingEngineIsRefusedClearly() {
        if (sim::engineAvailable(sim::Engine::Mujoco))
            QSKIP("this build has the MuJoCo engine");
        try {
            sim::Simulator s(mujocoModel(), sim::Setup::Floor);
            QFAIL("a missing engine was accepted");
        } catch (const InputError& e) {
            QVERIFY(std::string(e.what()).find("MuJoCo") != std::string::npos);
        }
    }

    void tripodSpeedAgreesWithOde() {
        if (!sim::engineAvailable(sim::Engine::Mujoco))
            QSKIP("built without MuJoCo");
        const double ode = tripodSpeed(sim::defaultModel());
        const double mj = tripodSpeed(mujocoModel());
        QVERIFY2(std::abs(mj / ode - 1.0) < 0.10,
                 qPrintable(QString("ODE %1 m/s, MuJoCo %2 m/s").arg(ode).arg(mj)));
    }

    void resetIsBitIdenticalAndBoxesMatch() {
        if (!sim::engineAvailable(sim::Engine::Mujoco))
            QSKIP("built without MuJoCo");
        sim::Simulator s(mujocoModel(), sim::Setup::Floor);
        sim::Simulator ode(sim::defaultModel(), sim::Setup::Floor);
        QCOMPARE(s.boxes().size(), ode.boxes().size());
        QCOMPARE(s.engine(), sim::Engine::Mujoco);
        robot::JointArray refs{};
        refs[1] = 20;
        auto run = [&] {
            s.reset();
            s.setReferences(refs);
            for (int i = 0; i < 300; ++i)
                s.step();
            return s.sensors();
        };
        const sim::SensorFrame a = run();
        const sim::SensorFrame b = run();
        QCOMPARE(a.q_rad, b.q_rad);
        QCOMPARE(a.trunkPos_m, b.trunkPos_m);
        QVERIFY(std::abs(a.q_rad[1] - 20 * M_PI / 180) < 0.05); // the servo reached it
        QVERIFY(!s.blewUp());
        QCOMPARE(a.footContact[3], true);
    }

    void effectsWithoutCounterpartAreRefused() {
        if (!sim::engineAvailable(sim::Engine::Mujoco))
            QSKIP("built without MuJoCo");
        QVERIFY(sim::engineCannotExpress(sim::defaultModel(), "backlash").empty());
        QVERIFY(sim::engineCannotExpress(mujocoModel(), "latency").empty());
        QVERIFY(sim::engineCannotExpress(mujocoModel(), "joint_friction").empty());
        for (const char* name : {"backlash", "gear_compliance"}) {
            QVERIFY(!sim::engineCannotExpress(mujocoModel(), name).empty());
            sim::SimModel m = mujocoModel();
            sim::effectSettings(m, name).enabled = true;
            try {
                sim::Simulator s(m, sim::Setup::Stand);
                QFAIL(qPrintable(QString("%1 was accepted").arg(name)));
            } catch (const InputError& e) {
                QVERIFY(std::string(e.what()).find(name) != std::string::npos);
            }
        }
    }

    void counterpartsAct() {
        if (!sim::engineAvailable(sim::Engine::Mujoco))
            QSKIP("built without MuJoCo");
        sim::SimModel payload = mujocoModel();
        sim::effectSettings(payload, "payload").enabled = true;
        sim::Simulator withPayload(payload, sim::Setup::Floor);
        const auto boxes = withPayload.boxes();
        QCOMPARE(boxes.back().part, 3);
        QVERIFY(boxes.back().mass_kg > 0);
        const double plain = tripodSpeed(mujocoModel());
        sim::SimModel slippery = mujocoModel();
        sim::effectSettings(slippery, "foot_friction").enabled = true;
        sim::effectSettings(slippery, "foot_friction").values[0] = 0.1;
        QVERIFY(std::abs(tripodSpeed(slippery) - plain) > 0.005);
        sim::SimModel soft = mujocoModel();
        sim::effectSettings(soft, "soft_floor").enabled = true;
        sim::Simulator softSim(soft, sim::Setup::Floor);
        sim::Simulator hard(mujocoModel(), sim::Setup::Floor);
        QVERIFY(softSim.sensors().trunkPos_m.z() < hard.sensors().trunkPos_m.z() - 1e-4);
    }
};

QTEST_APPLESS_MAIN(TestEngine)
#include "test_engine.moc"
