// The ODE model: settling on point feet, servo response, determinism, effects, bad models.
#include "../common/engine_under_test.h"
#include "common/error.h"
#include "robot/leg_states.h"
#include "sim/effects/registry.h"
#include "sim/parameters.h"
#include "sim/run.h"

#include <QTest>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <thread>

using namespace gs;

namespace {

sim::ReferenceSchedule tripod(const robot::LegStateTable& table, std::vector<int> cycle) {
    return [&table, cycle](int i) {
        const int a = cycle[i % cycle.size()];
        const int b = robot::phaseShift(a);
        return robot::referencesForStates(table, {a, b, a, b, a, b});
    };
}

sim::SimModel testModel() {
    return test::modelUnderTest();
}

robot::JointArray zero() {
    return robot::JointArray{};
}

uint64_t hashTrace(const sim::RunResult& r) {
    uint64_t h = 1469598103934665603ULL;
    auto mix = [&](double v) {
        uint64_t bits;
        std::memcpy(&bits, &v, sizeof bits);
        h = (h ^ bits) * 1099511628211ULL;
    };
    for (const auto& s : r.trace) {
        for (double q : s.q_deg)
            mix(q);
        mix(s.trunk_m.x());
        mix(s.trunk_m.y());
        mix(s.trunk_m.z());
    }
    mix(r.distance_m);
    return h;
}

} // namespace

class TestSim : public QObject {
    Q_OBJECT
private slots:
    void settlesOnPointFeet() {
        sim::Simulator s(testModel(), sim::Setup::Floor);
        // spec: foot 0.0456 m below the hip; the data sets' trunk rests at 0.0456 m.
        QVERIFY2(std::abs(s.sensors().trunkPos_m.z() - 0.0456) < 0.0005,
                 qPrintable(QString::number(s.sensors().trunkPos_m.z())));
        for (int leg = 0; leg < 6; ++leg)
            QVERIFY(s.sensors().footContact[leg]);
        QVERIFY(!s.sensors().trunkTouchesFloor);
    }

    void coxaStepFollowsEq1() {
        // Stand, leg 1 coxa 0 → -45 deg: speed clamped at ω_max = 4 rad/s, then k = 8 1/s.
        sim::Simulator s(testModel(), sim::Setup::Stand);
        sim::RunOptions o;
        o.duration_s = 1.0;
        o.samplePeriod_s = 0.01;
        auto r = sim::runSchedule(
            s,
            [](int) {
                robot::JointArray a{};
                a[0] = -45;
                return a;
            },
            o);
        QCOMPARE(r.trace.size(), size_t(101));
        const double after50ms = r.trace[5].q_deg[0];
        QVERIFY2(std::abs(after50ms + 4.0 * 0.05 * 180 / M_PI) < 1.0,
                 qPrintable(QString::number(after50ms)));
        QVERIFY(std::abs(r.trace.back().q_deg[0] + 45) < 0.2);
        // the foot swings backwards (-y) and stays at its height
        QVERIFY(r.trace.back().foot_trunk_m[0].y() < 0.02);
        QVERIFY(std::abs(r.trace.back().foot_trunk_m[0].z() + 0.0456) < 0.001);
    }

    void deterministicAndResettable() {
        const sim::SimModel model = testModel();
        const auto table = robot::makeLegStateTable(model.robot);
        sim::RunOptions o;
        o.samplePeriod_s = 0.01;
        sim::Simulator a(model, sim::Setup::Floor);
        const uint64_t first = hashTrace(sim::runSchedule(a, tripod(table, {1, 4}), o));
        const uint64_t again = hashTrace(sim::runSchedule(a, tripod(table, {1, 4}), o));
        QCOMPARE(again, first);
        uint64_t inThread = 0;
        std::thread t([&] {
            sim::Simulator b(model, sim::Setup::Floor);
            inThread = hashTrace(sim::runSchedule(b, tripod(table, {1, 4}), o));
        });
        sim::Simulator c(model, sim::Setup::Floor);
        const uint64_t concurrent = hashTrace(sim::runSchedule(c, tripod(table, {1, 4}), o));
        t.join();
        QCOMPARE(inThread, first);
        QCOMPARE(concurrent, first);
    }

    void tripodWalksForward() {
        const sim::SimModel model = sim::defaultModel();
        const auto table = robot::makeLegStateTable(model.robot);
        sim::Simulator s(model, sim::Setup::Floor);
        sim::RunOptions o;
        o.duration_s = 3.2;
        auto r = sim::runSchedule(s, tripod(table, {0, 1, 2, 3, 4, 5}), o);
        // baseline-example/exp8.csv (separate simulator, same model): 0.333 m in 3.2 s
        QVERIFY2(std::abs(r.distance_m - 0.333) < 0.015, qPrintable(QString::number(r.distance_m)));
        QVERIFY(r.feasible);
        QVERIFY(!r.fell);
        QVERIFY(r.maxTorque_nm <= 0.9 * 1.01); // motor limit (read back through the constraint)
    }

    void standingStillIsFeasible() {
        sim::Simulator s(testModel(), sim::Setup::Floor);
        sim::RunOptions o;
        auto r = sim::runSchedule(
            s, [](int) { return zero(); }, o);
        QVERIFY(r.feasible);
        QVERIFY(std::abs(r.distance_m) < 0.001);
        QCOMPARE(r.minSupportLegs, 6);
    }

    void theLastControlStepIsJudgedToo() {
        const sim::SimModel model = testModel();
        const auto table = robot::makeLegStateTable(model.robot);
        for (int lifted : {7, 15}) { // a middle control step, and the last of 16
            sim::Simulator s(model, sim::Setup::Floor);
            sim::RunOptions o;           // 1.6 s: control steps 0..15
            o.limits.minSupportLegs = 4; // so that lifting one tripod is a shortfall
            auto r = sim::runSchedule(
                s,
                [&](int i) {
                    // legs 1, 3, 5 swing up in one control step only
                    return i == lifted ? robot::referencesForStates(table, {3, 0, 3, 0, 3, 0})
                                       : zero();
                },
                o);
            QVERIFY2(r.minSupportLegs <= 3,
                     qPrintable(
                         QString("lifted in step %1: %2 legs").arg(lifted).arg(r.minSupportLegs)));
            QVERIFY(!r.feasible);
            bool named = false;
            for (const std::string& why : r.reasons)
                named = named || why.find("legs on the ground") != std::string::npos;
            QVERIFY(named);
        }
    }

    void warningsTellWhatWasRoundedOrNearlyReached() {
        const sim::SimModel model = sim::defaultModel();
        const auto table = robot::makeLegStateTable(model.robot);
        auto has = [](const sim::RunResult& r, const char* text) {
            for (const std::string& w : r.warnings)
                if (w.find(text) != std::string::npos)
                    return true;
            return false;
        };
        sim::Simulator s(model, sim::Setup::Floor);
        sim::RunOptions o; // Ts = 1.6 s, 16 whole control steps
        const auto plain = sim::runSchedule(s, tripod(table, {0, 1, 2, 3, 4, 5}), o);
        QVERIFY2(plain.warnings.empty(), plain.warnings.empty() ? "" : plain.warnings[0].c_str());
        QVERIFY(plain.maxTilt_deg > 0 && plain.maxTilt_deg < 10);

        o.duration_s = 1.6505; // not whole steps, and ends inside control step 17
        o.samplePeriod_s = 0.0015;
        const auto cut = sim::runSchedule(s, tripod(table, {0, 1, 2, 3, 4, 5}), o);
        QVERIFY(has(cut, "not a whole number of 0.001 s steps"));
        QVERIFY(has(cut, "ends inside control step 17"));
        QVERIFY(has(cut, "rounded to 0.002 s"));
        QVERIFY(cut.feasible); // warnings do not make a run infeasible

        // A tilt close to the fall limit: the limit lowered just above what the tripod reaches.
        sim::RunOptions tight;
        tight.limits.maxTilt_deg = plain.maxTilt_deg * 1.1;
        const auto tilted = sim::runSchedule(s, tripod(table, {0, 1, 2, 3, 4, 5}), tight);
        QVERIFY(!tilted.fell);
        QVERIFY(has(tilted, "near the fall limit"));
    }

    void zeroOrNegativeDurationIsRefused() {
        sim::Simulator s(testModel(), sim::Setup::Floor);
        for (double d : {0.0, -1.0, std::nan("")}) {
            sim::RunOptions o;
            o.duration_s = d;
            try {
                sim::runSchedule(
                    s, [](int) { return zero(); }, o);
                QFAIL("no error");
            } catch (const InputError& e) {
                QVERIFY(std::string(e.what()).find("duration") != std::string::npos);
            }
        }
    }

    void effectsDrivingOneJointCannotActTogether() {
        sim::SimModel m = sim::defaultModel();
        sim::setEffectEnabled(m, "backlash", true); // every joint
        QCOMPARE(sim::jointDrivenTwice(m), -1);
        QVERIFY(!sim::canActTogether(m, "gear_compliance"));
        QVERIFY(sim::canActTogether(m, "latency"));         // acts on the command, not the drive
        sim::effectSettings(m, "backlash").joints = {4, 5}; // leg2 femur and tibia
        sim::effectSettings(m, "gear_compliance").joints = {1, 2};
        QVERIFY(sim::canActTogether(m, "gear_compliance"));
        sim::effectSettings(m, "gear_compliance").joints = {2, 5};
        QVERIFY(!sim::canActTogether(m, "gear_compliance"));
        sim::setEffectEnabled(m, "gear_compliance", true);
        QCOMPARE(sim::jointDrivenTwice(m), 5);
        try { // the simulator refuses what jointDrivenTwice names
            sim::Simulator s(m, sim::Setup::Stand);
            QFAIL("no error");
        } catch (const InputError& e) {
            QVERIFY2(std::string(e.what()).find("leg2_tibia") != std::string::npos, e.what());
        }
    }

    void lyingDownIsAFall() {
        sim::Simulator s(testModel(), sim::Setup::Floor);
        sim::RunOptions o;
        // all femurs up and tibias unfolded: the trunk drops onto the floor
        auto r = sim::runSchedule(
            s,
            [](int) {
                robot::JointArray a{};
                for (int leg = 0; leg < 6; ++leg) {
                    a[leg * 3 + 1] = 50;
                    a[leg * 3 + 2] = 100;
                }
                return a;
            },
            o);
        QVERIFY(r.fell);
        QVERIFY(!r.feasible);
        QVERIFY(!r.reasons.empty());
        // it lies on the floor from the moment it drops to the end, and the reason says so
        QVERIFY2(r.fellAt_s > 0 && r.fellAt_s < 1.0, qPrintable(QString::number(r.fellAt_s)));
        QVERIFY2(std::abs(r.trunkContact_s - (o.duration_s - r.fellAt_s)) < 0.2,
                 qPrintable(QString::number(r.trunkContact_s)));
        QVERIFY2(r.reasons.front().find("the trunk touched the floor") != std::string::npos,
                 r.reasons.front().c_str());
    }

    void backlashDelaysTheLink() {
        sim::SimModel model = sim::defaultModel();
        sim::setEffectEnabled(model, "backlash", true);
        sim::setParameter(model, "backlash.width_deg", 4.0);
        sim::Simulator withBacklash(model, sim::Setup::Stand);
        sim::Simulator base(sim::defaultModel(), sim::Setup::Stand);
        sim::RunOptions o;
        o.duration_s = 1.0;
        o.samplePeriod_s = 0.01;
        // femur step down: gravity keeps the link on one face; the step up reverses it
        auto sched = [](int i) {
            robot::JointArray a{};
            a[1] = i < 5 ? -20 : 10;
            return a;
        };
        auto rb = sim::runSchedule(withBacklash, sched, o);
        auto r0 = sim::runSchedule(base, sched, o);
        double maxDiff = 0;
        for (size_t i = 0; i < rb.trace.size(); ++i)
            maxDiff = std::max(maxDiff, std::abs(rb.trace[i].q_deg[1] - r0.trace[i].q_deg[1]));
        QVERIFY2(maxDiff > 1.0 && maxDiff < 6.0, qPrintable(QString::number(maxDiff)));
    }

    void latencyShiftsTheResponse() {
        sim::SimModel model = testModel();
        sim::setEffectEnabled(model, "latency", true);
        sim::setParameter(model, "latency.delay_ms", 50);
        sim::Simulator s(model, sim::Setup::Stand);
        sim::RunOptions o;
        o.duration_s = 0.5;
        o.samplePeriod_s = 0.01;
        auto r = sim::runSchedule(
            s,
            [](int) {
                robot::JointArray a{};
                a[0] = -30;
                return a;
            },
            o);
        QVERIFY(std::abs(r.trace[4].q_deg[0]) < 0.01); // nothing moves for 50 ms
        QVERIFY(std::abs(r.trace[10].q_deg[0]) > 5);
    }

    void modelFileRoundTripAndErrors() {
        sim::SimModel m = sim::defaultModel();
        sim::setEffectEnabled(m, "weak_servo", true);
        sim::setEffectJoint(m, "weak_servo", 7);
        sim::setParameter(m, "weak_servo.torque_nm", 0.3);
        m.base.servoGain_per_s = 11.5;
        const sim::SimModel back = sim::parseModel(sim::modelToJson(m), "m.json");
        QCOMPARE(sim::modelKey(back), sim::modelKey(m));
        QVERIFY(sim::modelKey(back) != sim::modelKey(sim::defaultModel()));
        auto expectError = [](const std::string& text, const QString& key) {
            try {
                sim::parseModel(text, "bad-model.json");
                QFAIL("accepted a broken model");
            } catch (const InputError& e) {
                QVERIFY2(QString(e.what()).contains("bad-model.json"), e.what());
                QVERIFY2(QString(e.what()).contains(key), e.what());
            }
        };
        expectError(R"({"format":"gaitstudio-model","version":1,"base":{"k":-3}})", "base.k");
        expectError(R"({"format":"gaitstudio-model","version":1,"effects":{"magic":{}}})",
                    "effects.magic");
        expectError(
            R"({"format":"gaitstudio-model","version":1,"effects":{"backlash":{"width_deg":99}}})",
            "effects.backlash.width_deg");
        expectError(
            R"({"format":"gaitstudio-model","version":1,"effects":{"weak_servo":{"joint":"leg9_knee"}}})",
            "effects.weak_servo.joint");
        expectError(R"({"format":"gaitstudio-model","version":2})", "version");
    }

    void parameterTableCoversEveryEffect() {
        sim::SimModel m = sim::defaultModel();
        for (const auto& e : sim::allEffects()) {
            QVERIFY(!sim::effectEnabled(m, e.name));
            for (const auto& p : e.parameters) {
                const auto& info = sim::parameterInfo(p);
                QCOMPARE(QString::fromStdString(info.effect), QString::fromStdString(e.name));
                QVERIFY(info.min < info.max);
                QVERIFY(info.defaultValue >= info.min && info.defaultValue <= info.max);
                sim::setParameter(m, p, info.defaultValue);
                QCOMPARE(sim::getParameter(m, p), info.defaultValue);
            }
        }
        QCOMPARE(sim::baseParameterNames().size(), size_t(6));
    }
};

QTEST_APPLESS_MAIN(TestSim)
#include "test_sim.moc"
