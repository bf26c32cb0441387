// The pendulum bench in ODE (core/sim/bench_simulator): the bundled bench file, the load it
// gives against the data authors' figures, free swing physics, friction sticking, a servo
// holding a goal, and bad bench files.
#include "common/error.h"
#include "sim/bench_model.h"
#include "sim/bench_simulator.h"

#include <QTest>
#include <cmath>
#include <numbers>

using namespace gs;
using namespace gs::sim;

namespace {

BenchModel frictionless() {
    BenchModel m = loadDefaultBenchModel();
    m.effects = defaultBenchEffects(); // Coulomb + viscous only (bam's M1), both 0
    benchEffectSettings(m, "coulomb_viscous").values = {0.0, 0.0};
    m.qOffset_rad = 0;
    return m;
}

void expectError(const std::string& text, const std::vector<std::string>& mustName) {
    try {
        parseBenchModel(text, "bench.json");
        QFAIL("accepted");
    } catch (const InputError& e) {
        const std::string msg = e.what();
        for (const auto& s : mustName)
            QVERIFY2(msg.find(s) != std::string::npos, (msg + " (expected " + s + ")").c_str());
    }
}

} // namespace

class TestBenchSim : public QObject {
    Q_OBJECT

private slots:
    void bundledBenchMatchesTheAuthorsLoadFigures() {
        const BenchModel m = loadDefaultBenchModel();
        QCOMPARE(m.robot.id, std::string("sts3215-bench"));
        QCOMPARE(bamFrictionName(m), std::string("m1"));
        // README: 0.535 kg at 0.100 m: 0.006745 kg m^2, -0.5422 N m; 1.168 kg at 0.150 m:
        // 0.029472 kg m^2, -1.7549 N m.
        const PendulumLoad a = pendulumLoad(m, 0.535, 0.1);
        QVERIFY2(std::abs(a.inertia_kgm2 / 0.006745 - 1) < 0.002,
                 std::to_string(a.inertia_kgm2).c_str());
        QVERIFY2(std::abs(a.gravityMoment_nm / 0.5422 - 1) < 0.002,
                 std::to_string(a.gravityMoment_nm).c_str());
        const PendulumLoad b = pendulumLoad(m, 1.1682, 0.15);
        QVERIFY2(std::abs(b.inertia_kgm2 / 0.029472 - 1) < 0.002,
                 std::to_string(b.inertia_kgm2).c_str());
        QVERIFY2(std::abs(b.gravityMoment_nm / 1.7549 - 1) < 0.002,
                 std::to_string(b.gravityMoment_nm).c_str());
        // the saved text reads back to the same model
        const BenchModel again = parseBenchModel(benchModelToJson(m), "again.json");
        QCOMPARE(benchModelToJson(again), benchModelToJson(m));
    }

    void freeSwingHasThePendulumPeriod() {
        const BenchModel m = frictionless();
        BenchSimulator s(m, 0.535, 0.1);
        s.reset(0.05, 0.0);
        const double period =
            2 * std::numbers::pi *
            std::sqrt(s.totalInertia_kgm2() / s.load().gravityMoment_nm); // small angles
        // count zero crossings from above over 5 periods, stepping at 1 ms
        BenchStepInput off;
        off.torqueEnabled = false;
        double prev = s.angle_rad(), t = 0, first = -1, last = -1;
        int crossings = 0;
        while (t < 5.2 * period) {
            s.step(off, 0.001);
            t += 0.001;
            const double q = s.angle_rad();
            if (prev > 0 && q <= 0) {
                if (first < 0)
                    first = t;
                last = t;
                ++crossings;
            }
            prev = q;
        }
        QVERIFY(crossings >= 5);
        const double measured = (last - first) / (crossings - 1);
        QVERIFY2(std::abs(measured / period - 1) < 0.01,
                 (std::to_string(measured) + " vs " + std::to_string(period)).c_str());
        QVERIFY(std::abs(s.angle_rad()) < 0.051); // no energy gained
    }

    void coulombFrictionHoldsATiltedPendulum() {
        BenchModel m = frictionless();
        benchEffectSettings(m, "coulomb_viscous").values[0] = 0.1;
        BenchSimulator s(m, 0.535, 0.1);
        const double held = std::asin(0.09 / s.load().gravityMoment_nm); // gravity 0.09 < 0.1
        s.reset(held, 0.0);
        BenchStepInput off;
        off.torqueEnabled = false;
        for (int i = 0; i < 400; ++i)
            s.step(off, 0.005);
        QVERIFY2(std::abs(s.angle_rad() - held) < 1e-6, std::to_string(s.angle_rad()).c_str());
        // beyond the friction it falls
        const double falls = std::asin(0.2 / s.load().gravityMoment_nm);
        s.reset(falls, 0.0);
        for (int i = 0; i < 100; ++i)
            s.step(off, 0.005);
        QVERIFY(s.angle_rad() < falls - 0.1);
    }

    void servoHoldsAgainstGravityWithTheExpectedError() {
        BenchModel m = frictionless();
        benchEffectSettings(m, "coulomb_viscous").values[1] = 0.2; // settles
        BenchSimulator s(m, 1.1682, 0.15);
        s.reset(0.0, 0.0);
        BenchStepInput in{0.8, true, 16, 15.0};
        for (int i = 0; i < 2000; ++i)
            s.step(in, 0.005);
        // at rest: kt V duty / R = G sin q, duty = kp g (goal - q)
        const double q = s.angle_rad();
        const double motor =
            servo::motorTorque(m.motor, servo::dutyCycle(m.motor, 16, 0.8 - q), 15.0, 0.0, true);
        QVERIFY2(std::abs(motor - s.load().gravityMoment_nm * std::sin(q)) < 1e-3,
                 std::to_string(q).c_str());
        QVERIFY(q > 0.5 && q < 0.8);
        QVERIFY(std::abs(s.rate_rad_s()) < 1e-4);
    }

    void backlashIsLostMotionBetweenMotorAndPendulum() {
        BenchModel plain = frictionless();
        benchEffectSettings(plain, "coulomb_viscous").values[1] = 0.2;
        BenchModel gear = plain;
        EffectSettings& b = benchEffectSettings(gear, "backlash");
        b.enabled = true;
        b.values[0] = 4.0; // deg, full width
        const double half = 2.0 * std::numbers::pi / 180;
        BenchSimulator a(plain, 1.1682, 0.15), g(gear, 1.1682, 0.15);
        a.reset(0.0, 0.0);
        g.reset(0.0, 0.0);
        QCOMPARE(g.gearContact(), 0);
        const BenchStepInput in{0.8, true, 16, 15.0};
        for (int i = 0; i < 4; ++i) {
            a.step(in, 0.005);
            g.step(in, 0.005);
        }
        // the motor crosses the band before it moves the pendulum
        QVERIFY2(g.angle_rad() < 0.5 * a.angle_rad(),
                 (std::to_string(g.angle_rad()) + " vs " + std::to_string(a.angle_rad())).c_str());
        for (int i = 0; i < 60; ++i)
            g.step(in, 0.005);
        // lifting: the face below the pendulum drives it, half a band ahead of it
        QCOMPARE(g.gearContact(), -1);
        QVERIFY(std::abs(g.motorSideAngle_rad() - g.angle_rad() - half) < 1e-9);
        for (int i = 0; i < 2000; ++i) {
            a.step(in, 0.005);
            g.step(in, 0.005);
        }
        // at rest the encoder (on the pendulum) sees the same equilibrium, the face still on
        QVERIFY2(std::abs(g.angle_rad() - a.angle_rad()) < 2e-3,
                 (std::to_string(g.angle_rad()) + " vs " + std::to_string(a.angle_rad())).c_str());
        QCOMPARE(g.gearContact(), -1);
        // a band of width 0 is no gear: the same run as without backlash
        b.values[0] = 0.0;
        BenchSimulator z(gear, 1.1682, 0.15), p(plain, 1.1682, 0.15);
        z.reset(0.1, 0.0);
        p.reset(0.1, 0.0);
        for (int i = 0; i < 200; ++i) {
            z.step(in, 0.005);
            p.step(in, 0.005);
        }
        QCOMPARE(z.angle_rad(), p.angle_rad());
    }

    void velocityServoIsThePapersEquationOne() {
        BenchModel m = frictionless();
        m.servoLaw = BenchServo::Velocity;
        m.motor.armature_kgm2 = 1e-5;
        m.velocityServo = {8.0, 4.0, 20.0};
        BenchSimulator s(m, 0.535, 0.1);
        s.reset(0.0, 0.0);
        s.step({1.0, true, 0, 12}, 0.005); // w = min(k * 1 rad, w_max) = 4 rad/s
        QVERIFY2(std::abs(s.rate_rad_s() - 4.0) < 1e-3, std::to_string(s.rate_rad_s()).c_str());
        for (int i = 0; i < 400; ++i)
            s.step({1.0, true, 0, 12}, 0.005);
        QVERIFY2(std::abs(s.angle_rad() - 1.0) < 1e-3, std::to_string(s.angle_rad()).c_str());
        // a torque limit below the gravity torque cannot hold the arm up
        m.velocityServo.torqueLimit_nm = 0.2;
        BenchSimulator weak(m, 0.535, 0.1);
        weak.reset(1.0, 0.0);
        for (int i = 0; i < 200; ++i)
            weak.step({1.0, true, 0, 12}, 0.005);
        QVERIFY(weak.angle_rad() < 0.5);
        QVERIFY(std::asin(0.2 / weak.load().gravityMoment_nm) < 0.5);
    }

    void sameInputsSameAngles() {
        const BenchModel m = loadDefaultBenchModel();
        BenchSimulator a(m, 0.535, 0.1), b(m, 0.535, 0.1);
        a.reset(0.1, 0.0);
        b.reset(0.1, 0.0);
        for (int i = 0; i < 300; ++i) {
            BenchStepInput in{i < 150 ? 1.0 : -0.5, i < 250, 32, 15.0};
            a.step(in, 0.005);
            b.step(in, 0.005);
        }
        QCOMPARE(a.angle_rad(), b.angle_rad());
    }

    void badBenchFilesAreNamed() {
        const std::string good = benchModelToJson(loadDefaultBenchModel());
        auto replaced = [&](const std::string& from, const std::string& to) {
            std::string s = good;
            const size_t at = s.find(from);
            if (at == std::string::npos)
                qFatal("test text not found: %s", from.c_str());
            return s.replace(at, from.size(), to);
        };
        expectError(replaced("\"coulomb_viscous\"", "\"stiction\""),
                    {"bench.json", "effects.stiction", "not an effect of the bench"});
        expectError(replaced("\"coulomb_viscous\"", "\"weak_servo\""),
                    {"bench.json", "effects.weak_servo", "not an effect of the bench"});
        expectError(replaced("\"friction_base\": 0.05283", "\"friction_base\": 0.9"),
                    {"bench.json", "effects.coulomb_viscous.friction_base"});
        expectError(replaced("\"effects\": {", "\"friction\": {\"model\": \"m1\"}, \"effects\": {"),
                    {"bench.json", "friction", "not both"});
        expectError(replaced("\"model\": \"dc_motor\"", "\"model\": \"stepper\""),
                    {"servo.model", "stepper"});
        expectError(replaced("\"kt\": 3.607", "\"kt\": -1"), {"servo.kt", "-1"});
        expectError(replaced("\"kt\": 3.607", "\"kv\": 3.607"), {"servo.kv", "unknown key"});
        expectError(replaced("\"supply\": \"nominal\"", "\"supply\": \"battery\""),
                    {"servo.supply", "battery"});
        expectError(replaced("\"format\": \"gaitstudio-bench-robot\"", "\"format\": \"x\""),
                    {"format"});
        QVERIFY_THROWS_EXCEPTION(InputError, pendulumLoad(loadDefaultBenchModel(), 0.5, 0.2));
        try {
            pendulumLoad(loadDefaultBenchModel(), 0.5, 0.2);
        } catch (const InputError& e) {
            QVERIFY2(std::string(e.what()).find("pendulum.arms") != std::string::npos, e.what());
        }
    }
};

QTEST_APPLESS_MAIN(TestBenchSim)
#include "test_bench_sim.moc"
