// The gait safety check: the bundled hand tripod passes; a reference out of range, a jump too
// fast for the servo and a gait that tips the robot over each fail with the finding that says so.
#include "../common/engine_under_test.h"
#include "common/resources.h"
#include "evaluation/gait_evaluator.h"
#include "gait/gait_file.h"
#include "safety/gait_safety.h"
#include "safety/support_polygon.h"

#include <QTest>
#include <algorithm>

using namespace gs;

namespace {

/// A continuous gait at neutral everywhere, with `shape` writing the references of each step.
gait::Gait continuousGait(const std::string& name,
                          const std::function<void(int step, robot::JointArray&)>& shape) {
    gait::Gait g = gait::Gait::makeContinuous(16);
    g.name = name;
    for (int k = 0; k < g.steps; ++k)
        shape(k, g.refs_deg[k]);
    return g;
}

std::vector<safety::Finding> findingsOf(const safety::SafetyReport& r, const std::string& check,
                                        safety::Severity severity = safety::Severity::Error) {
    std::vector<safety::Finding> out;
    for (const auto& f : r.findings)
        if (f.check == check && f.severity == severity)
            out.push_back(f);
    return out;
}

QString describe(const safety::SafetyReport& r) {
    return QString::fromStdString(safety::reportText(r));
}

} // namespace

class TestSafety : public QObject {
    Q_OBJECT
    sim::SimModel model = test::modelUnderTest();

private slots:
    void handTripodPasses() {
        const gait::Gait g = gait::loadGait(resourcePath("gaits/hand-tripod.json"));
        const safety::SafetyReport r = safety::checkGait(g, model);
        QVERIFY2(r.passes(), qPrintable(describe(r)));
        qInfo("%s", qPrintable(describe(r)));
        QVERIFY2(r.minStabilityMargin_m > 0, qPrintable(describe(r)));
        QVERIFY(r.maxJointSpeed_deg_s > 0);
        QVERIFY2(r.maxTorque_nm > 0 && r.maxTorque_nm < 0.9 * 1.01, // touches it, briefly
                 qPrintable(QString::number(r.maxTorque_nm)));
        QCOMPARE(r.controlSteps, 16);
        const Json j = safety::reportToJson(r);
        QCOMPARE(j["passes"].get<bool>(), true);
        QCOMPARE(j["errors"].get<size_t>(), size_t{0});
    }

    void outOfRangeReferenceFails() {
        // Leg 1 coxa ramps 10 deg per step (slow enough) to 70 deg, beyond its +60 limit, and
        // back (the gait repeats).
        const gait::Gait g = continuousGait("coxa too far", [](int k, robot::JointArray& refs) {
            refs[robot::jointIndex(0, 0)] = std::min({10.0 * k, 70.0, 10.0 * (16 - k)});
        });
        const safety::SafetyReport r = safety::checkGait(g, model);
        QVERIFY2(!r.passes(), qPrintable(describe(r)));
        const auto range = findingsOf(r, safety::checks::kJointRange);
        QVERIFY2(range.size() == 1, qPrintable(describe(r)));
        QCOMPARE(range[0].joint, 0);
        QCOMPARE(range[0].leg, 0);
        QCOMPARE(range[0].step, 7); // the first of the worst
        QVERIFY2(QString::fromStdString(range[0].message).contains("6 step(s) out of range"),
                 range[0].message.c_str()); // steps 7, 8, 9 of both cycles
        QCOMPARE(range[0].value, 70.0);
        QCOMPARE(range[0].limit, 60.0);
        QVERIFY2(QString::fromStdString(range[0].message).contains("leg 1 coxa"),
                 range[0].message.c_str());
        QVERIFY(findingsOf(r, safety::checks::kJointSpeed).empty());
        const Json j = safety::findingToJson(range[0]);
        QCOMPARE(j["check"].get<std::string>(), std::string("joint_range"));
        QCOMPARE(j["severity"].get<std::string>(), std::string("error"));
        QCOMPARE(j["leg"].get<int>(), 1);
    }

    void tooFastJumpFails() {
        // Leg 2 femur jumps 55 deg in one control step (550 deg/s; the servo does 229 and
        // would need 2.4 control steps), and back four steps later.
        const gait::Gait g = continuousGait("femur jump", [](int k, robot::JointArray& refs) {
            refs[robot::jointIndex(1, 1)] = k >= 4 && k < 8 ? 55.0 : 0.0;
        });
        const safety::SafetyReport r = safety::checkGait(g, model);
        QVERIFY2(!r.passes(), qPrintable(describe(r)));
        const auto fast = findingsOf(r, safety::checks::kJointSpeed);
        QVERIFY2(fast.size() == 1, qPrintable(describe(r)));
        QCOMPARE(fast[0].joint, robot::jointIndex(1, 1));
        QCOMPARE(fast[0].step, 4);
        QVERIFY(qAbs(fast[0].value - 550.0) < 1e-6);
        QVERIFY(qAbs(fast[0].limit - 2 * 4.0 * 180.0 / M_PI) < 1e-6);
        QVERIFY(findingsOf(r, safety::checks::kJointRange).empty());
    }

    void gaitThatFallsFails() {
        // Every left leg (4, 5, 6) lifts its femur to +60 deg and curls the tibia: the robot
        // tips over to the left. Ramped, so neither range nor speed is at fault.
        const gait::Gait g = continuousGait("tip over", [](int k, robot::JointArray& refs) {
            for (int leg = 3; leg < 6; ++leg) {
                refs[robot::jointIndex(leg, 1)] = std::min(15.0 * k, 60.0);
                refs[robot::jointIndex(leg, 2)] = std::min(20.0 * k, 110.0);
            }
        });
        safety::SafetyOptions o;
        o.duration_s = 1.6; // one pass: the jump back to the start is not what is tested
        const safety::SafetyReport r = safety::checkGait(g, model, o);
        QVERIFY2(!r.passes(), qPrintable(describe(r)));
        const auto fall = findingsOf(r, safety::checks::kFall);
        QVERIFY2(fall.size() == 1, qPrintable(describe(r)));
        QVERIFY(fall[0].time_s > 0 && fall[0].step >= 0);
        // the same time and words as the simulation's own verdict
        const sim::RunResult run = evaluation::GaitEvaluator(model).evaluate(g, o.duration_s);
        QCOMPARE(fall[0].time_s, run.fellAt_s);
        QCOMPARE(fall[0].message, sim::fallReason(run, o.limits));
        QVERIFY2(fall[0].message.find("the robot fell at") == 0, fall[0].message.c_str());
        QVERIFY(findingsOf(r, safety::checks::kJointRange).empty());
        QVERIFY(findingsOf(r, safety::checks::kJointSpeed).empty());
        QVERIFY2(r.minStabilityMargin_m < 0, qPrintable(describe(r)));
    }

    void stabilityMarginGeometry() {
        const std::vector<Eigen::Vector2d> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        QCOMPARE(safety::stabilityMargin({0.5, 0.25}, square), 0.25);
        QCOMPARE(safety::stabilityMargin({1.5, 0.5}, square), -0.5);
        QCOMPARE(safety::stabilityMargin({0.5, 1.0}, {{0, 0}, {1, 0}}), -1.0);
        QVERIFY(std::isinf(safety::stabilityMargin({0, 0}, {})));
    }

    void cancelStopsTheCheck() {
        const gait::Gait g = gait::loadGait(resourcePath("gaits/hand-tripod.json"));
        safety::SafetyOptions o;
        double lastFraction = 0;
        o.progress = [&lastFraction](const Progress& p) {
            lastFraction = p.fraction;
            return p.fraction < 0.25;
        };
        const safety::SafetyReport r = safety::checkGait(g, model, o);
        QVERIFY(r.cancelled);
        QVERIFY(lastFraction >= 0.25 && lastFraction < 0.3);
        QVERIFY(!r.passes());
    }
};

QTEST_GUILESS_MAIN(TestSafety)
#include "test_safety.moc"
