// The default robot is exactly the spec's Ragno v1: geometry, neutral pose, leg states.
#include "common/error.h"
#include "robot/leg_states.h"

#include <QTest>
#include <cmath>

using namespace gs::robot;

class TestRobot : public QObject {
    Q_OBJECT
private slots:
    void bundledFileMatchesSpec() {
        const RobotDescription r = loadDefaultRobot();
        QCOMPARE(QString::fromStdString(r.id), QString("ragno-v1"));
        QCOMPARE(r.trunkSize_m.x(), 0.12);
        QCOMPARE(r.trunkSize_m.y(), 0.22);
        QCOMPARE(r.trunkSize_m.z(), 0.05);
        QVERIFY(std::abs(r.totalMass_kg() - 2.15) < 1e-9); // paper: 2.15 kg
        QCOMPARE(r.coxa.length_m, 0.030);
        QCOMPARE(r.femur.length_m, 0.070);
        QCOMPARE(r.tibia.length_m, 0.100);
        QCOMPARE(r.servo.torque_limit_nm, 0.9);
        QCOMPARE(r.simStep_s, 0.001);
        QCOMPARE(r.controlPeriod_s, 0.1);
        const double ys[3] = {0.09, 0.0, -0.09};
        for (int leg = 0; leg < kLegs; ++leg) {
            QCOMPARE(r.legs[leg].hip_m.x(), leg < 3 ? 0.06 : -0.06);
            QCOMPARE(r.legs[leg].hip_m.y(), ys[leg % 3]);
        }
        const RobotDescription code = ragnoV1();
        QCOMPARE(QString::fromStdString(robotToJson(r)).remove(r.sourceFile.c_str()),
                 QString::fromStdString(robotToJson(code)));
    }

    void neutralFootIsSpecPoint() {
        // Spec: at the neutral pose the foot tip is 0.110 m radially out from the hip and
        // 0.0456 m below it.
        const RobotDescription r = loadDefaultRobot();
        for (int leg = 0; leg < kLegs; ++leg) {
            const Eigen::Vector3d f = footPosition(r, leg, LegAngles::Zero());
            const Eigen::Vector3d d = f - r.legs[leg].hip_m;
            QVERIFY2(std::abs(std::abs(d.x()) - 0.110) < 0.0006, "radial reach");
            QVERIFY(std::abs(d.y()) < 1e-12);
            QVERIFY(std::abs(d.z() + 0.0456) < 0.0001);
            QVERIFY(d.x() * r.legs[leg].side > 0);
        }
    }

    void signsAreTheSpecs() {
        const RobotDescription r = loadDefaultRobot();
        const double a = 10 * M_PI / 180;
        for (int leg = 0; leg < kLegs; ++leg) {
            const Eigen::Vector3d n = footPosition(r, leg, LegAngles::Zero());
            // coxa positive swings the foot forward (+y) on every leg
            QVERIFY(footPosition(r, leg, LegAngles(a, 0, 0)).y() > n.y() + 0.01);
            // femur positive lifts the knee (and the foot)
            QVERIFY(legPoints(r, leg, LegAngles(0, a, 0))[2].z() >
                    legPoints(r, leg, LegAngles::Zero())[2].z());
            // tibia positive unfolds: foot outward and up
            const Eigen::Vector3d t = footPosition(r, leg, LegAngles(0, 0, a));
            QVERIFY(t.z() > n.z());
            QVERIFY(std::abs(t.x()) > std::abs(n.x()));
        }
    }

    void legStateReferences() {
        // Values of the paper's six states for Ls = 50 mm, lift 30 mm (also the references of
        // the shared data sets, e.g. baseline-example/exp8.csv).
        const RobotDescription r = loadDefaultRobot();
        const LegStateTable t = makeLegStateTable(r);
        const double expected[6][3] = {
            {0, 0, 0},           {-12.759, -0.813, 2.082}, {-12.759, 24.339, -6.539},
            {0, 25.954, -8.815}, {12.759, 24.339, -6.539}, {12.759, -0.813, 2.082}};
        for (int leg = 0; leg < kLegs; ++leg)
            for (int s = 0; s < 6; ++s)
                for (int j = 0; j < 3; ++j)
                    QVERIFY2(std::abs(t[leg][s][j] - expected[s][j]) < 0.0015,
                             qPrintable(QString("leg %1 state %2 joint %3: %4")
                                            .arg(leg + 1)
                                            .arg(s)
                                            .arg(j + 1)
                                            .arg(t[leg][s][j])));
        // foot targets: ±25 mm along y, transfer states 30 mm up
        const Eigen::Vector3d n = legStateFootTarget(r, 0, 0);
        QVERIFY((legStateFootTarget(r, 0, 5) - n - Eigen::Vector3d(0, 0.025, 0)).norm() < 1e-12);
        QVERIFY((legStateFootTarget(r, 0, 2) - n - Eigen::Vector3d(0, -0.025, 0.03)).norm() <
                1e-12);
    }

    void phaseShiftIsEq6() {
        const int expected[6] = {3, 4, 5, 0, 1, 2};
        for (int s = 0; s < 6; ++s)
            QCOMPARE(phaseShift(s), expected[s]);
    }

    void ikInvertsFk() {
        const RobotDescription r = loadDefaultRobot();
        for (int leg = 0; leg < kLegs; ++leg)
            for (double c : {-0.4, 0.0, 0.3})
                for (double f : {-0.3, 0.0, 0.5})
                    for (double t : {-0.2, 0.0, 0.8}) {
                        const LegAngles a(c, f, t);
                        const LegAngles back = inverseKinematics(r, leg, footPosition(r, leg, a));
                        QVERIFY((back - a).norm() < 1e-9);
                    }
    }

    void unreachableTargetIsAnError() {
        const RobotDescription r = loadDefaultRobot();
        try {
            inverseKinematics(r, 1, Eigen::Vector3d(0.5, 0, 0));
            QFAIL("expected IkError");
        } catch (const IkError& e) {
            QVERIFY(QString(e.what()).contains("leg 2"));
            QVERIFY(QString(e.what()).contains("out of reach"));
        }
        QVERIFY_THROWS_EXCEPTION(IkError, inverseKinematics(r, 0, Eigen::Vector3d(NAN, 0, 0)));
        QVERIFY_THROWS_EXCEPTION(IkError, legStateReferences_deg(r, 0, 7));
    }

    void brokenRobotFilesNameTheKey() {
        const std::string good = robotToJson(ragnoV1());
        auto expectError = [&](const std::string& from, const std::string& to,
                               const QString& mustContain) {
            std::string text = good;
            const auto pos = text.find(from);
            QVERIFY2(pos != std::string::npos, from.c_str());
            text.replace(pos, from.size(), to);
            try {
                parseRobot(text, "broken.json");
                QFAIL(qPrintable("accepted: " + mustContain));
            } catch (const gs::InputError& e) {
                QVERIFY2(QString(e.what()).contains("broken.json"), e.what());
                QVERIFY2(QString(e.what()).contains(mustContain), e.what());
            }
        };
        expectError("\"mass_kg\": 1.01", "\"mass_kg\": -1.01", "trunk.mass_kg");
        expectError("\"side\": \"right\"", "\"side\": \"up\"", "legs[0].side");
        expectError("\"format\": \"gaitstudio-robot\"", "\"format\": \"x\"", "format");
        expectError("\"version\": 1", "\"version\": 7", "version");
        expectError("\"section_m\": 0.02", "\"section_m\": \"wide\"", "links.section_m");
        expectError("\"torque_limit_nm\": 0.9", "\"torque_limit_nm\": 0", "servo.torque_limit_nm");
        expectError("0.06,\n        0.09", "-0.06,\n        0.09", "legs[0].hip_m");
        QVERIFY_THROWS_EXCEPTION(gs::InputError, parseRobot("{ not json", "x.json"));
        QVERIFY_THROWS_EXCEPTION(gs::InputError, loadRobot("/nonexistent/robot.json"));
    }
};

QTEST_APPLESS_MAIN(TestRobot)
#include "test_robot.moc"
