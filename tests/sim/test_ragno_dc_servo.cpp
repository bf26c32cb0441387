// A DC-motor servo on Ragno's joints (SimModel::servos, docs/model-format.md `servo`): the
// model file, the torque scaling, a joint moved to its reference, the torque limit, and the
// default model untouched.
#include "common/error.h"
#include "sim/effects/registry.h"
#include "sim/model.h"
#include "sim/run.h"
#include "sim/servo/joint_servo.h"

#include <QTest>
#include <cmath>

using namespace gs;

namespace {

// The servo identified on the bench (a DC motor and Coulomb + viscous friction).
std::string dcModelText(const std::string& servoExtra, const std::string& effects = "") {
    return R"({"format": "gaitstudio-model", "version": 1, "name": "dc",
      "servo": {"model": "dc_motor", "kt": 2.6, "R": 5.2, "armature": 0.02, "kp": 32,
                "supply_v": 15)" +
           servoExtra + R"(},
      "effects": {)" +
           effects + "}}";
}

sim::SimModel dcModel(const std::string& servoExtra, const std::string& effects = "") {
    return sim::parseModel(dcModelText(servoExtra, effects), "dc.json");
}

struct StepResult {
    double final_deg = 0;
    double maxTorque_nm = 0;
};

/// Leg 1 alone on the stand, one joint stepped from neutral to `ref_deg`.
StepResult stepJoint(const sim::SimModel& m, int joint, double ref_deg, double duration_s) {
    sim::LegMask legs{};
    legs[static_cast<size_t>(joint / 3)] = true;
    sim::Simulator s(m, sim::Setup::Stand, 0.2, legs);
    robot::JointArray refs{};
    refs[static_cast<size_t>(joint)] = ref_deg;
    s.setReferences(refs);
    StepResult r;
    const long steps = std::lround(duration_s / s.step_s());
    for (long i = 0; i < steps; ++i) {
        s.step();
        r.maxTorque_nm = std::max(r.maxTorque_nm, std::abs(s.sensors().torque_nm[joint]));
    }
    r.final_deg = s.sensors().qMeasured_deg[joint];
    return r;
}

} // namespace

class TestRagnoDcServo : public QObject {
    Q_OBJECT
private slots:
    void scalingKeepsTheSpeedAndSetsTheStallTorque() {
        sim::servo::DcJointServo s;
        s.motor.kt_nm_per_a = 2.6;
        s.motor.resistance_ohm = 5.2;
        s.supply_v = 15;
        QVERIFY(std::abs(sim::servo::stallTorque_nm(s.motor, s.supply_v) - 7.5) < 1e-12);
        s.scaleToTorque_nm = 0.9;
        const sim::servo::DcJointServo t = sim::servo::scaledServo(s);
        QVERIFY(std::abs(sim::servo::stallTorque_nm(t.motor, t.supply_v) - 0.9) < 1e-12);
        QVERIFY(std::abs(t.supply_v / t.motor.kt_nm_per_a - 15 / 2.6) < 1e-12); // no-load speed
        QVERIFY(std::abs(t.motor.armature_kgm2 - s.motor.armature_kgm2 * 0.9 / 7.5) < 1e-15);
        // full duty at rest gives the stall torque, the limit clamps, back-EMF lowers it
        QVERIFY(std::abs(sim::servo::jointServoTorque(t, 1.0, 0.0, 10.0) - 0.9) < 1e-12);
        QVERIFY(std::abs(sim::servo::jointServoTorque(s, 1.0, 0.0, 0.9) - 0.9) < 1e-12);
        QVERIFY(sim::servo::jointServoTorque(t, 1.0, 2.0, 10.0) <
                0.9 * (1 - 2.0 * 2.6 / 15) + 0.01);
    }

    void modelFileReadsAndWritesTheServo() {
        const sim::SimModel m =
            dcModel(R"(, "scale_to_torque_nm": 0.9, "joints": ["leg1_femur", "leg4_femur"])",
                    R"("coulomb_viscous": {"friction_base": 0.05, "friction_viscous": 0.05})");
        QVERIFY(m.servos.dcMotor);
        QVERIFY(m.servos.isDc(1) && m.servos.isDc(10) && !m.servos.isDc(0));
        QVERIFY(std::abs(sim::servoTorqueLimit_nm(m, 1) - 0.9) < 1e-12);
        QCOMPARE(sim::servoTorqueLimit_nm(m, 0), m.robot.servo.torque_limit_nm);
        const sim::SimModel back = sim::parseModel(sim::modelToJson(m), "back.json");
        QCOMPARE(sim::modelToJson(back), sim::modelToJson(m));
        QCOMPARE(back.servos.joints, m.servos.joints);
        QCOMPARE(back.servos.dc.scaleToTorque_nm, 0.9);
        QVERIFY(sim::modelKey(back) != sim::modelKey(sim::defaultModel()));
        // the paper's servo (the default) writes no `servo` key: older models keep their key
        QVERIFY(sim::modelToJson(sim::defaultModel()).find("\"servo\": {\n    \"model\"") ==
                std::string::npos);
        QVERIFY(!sim::parseModel(sim::modelToJson(sim::defaultModel()), "d.json").servos.dcMotor);
    }

    void badServoKeysAreNamed() {
        const std::pair<std::string, std::string> cases[] = {
            {dcModelText(R"(, "error_gain": 5)"), "servo.error_gain"},
            {dcModelText(R"(, "volts": 12)"), "servo.volts"},
            {dcModelText(R"(, "joints": ["leg7_coxa"])"), "servo.joints"},
            {dcModelText(R"(, "scale_to_torque_nm": -1)"), "servo.scale_to_torque_nm"},
            {dcModelText("", R"("load_friction": {})"), "effects.load_friction"},
            {R"({"format": "gaitstudio-model", "version": 1,
                 "effects": {"coulomb_viscous": {}}})",
             "effects.coulomb_viscous"},
            {R"({"format": "gaitstudio-model", "version": 1,
                 "servo": {"model": "velocity", "kt": 2}})",
             "servo.kt"},
        };
        for (const auto& [text, key] : cases) {
            try {
                sim::parseModel(text, "bad.json");
                QFAIL(qPrintable(QString::fromStdString("accepted: " + key)));
            } catch (const InputError& e) {
                QVERIFY2(std::string(e.what()).find(key) != std::string::npos, e.what());
            }
        }
        // an effect that drives the joint cannot share it with the DC servo
        sim::SimModel m = dcModel("");
        sim::effectSettings(m, "backlash").enabled = true;
        QVERIFY_THROWS_EXCEPTION(InputError, sim::Simulator(m, sim::Setup::Stand));
    }

    void movesAJointToItsReference() {
        const sim::SimModel m =
            dcModel(R"(, "scale_to_torque_nm": 0.9)",
                    R"("coulomb_viscous": {"friction_base": 0.02, "friction_viscous": 0.02})");
        const StepResult coxa = stepJoint(m, 0, -25.0, 1.5);
        QVERIFY2(std::abs(coxa.final_deg + 25.0) < 1.0,
                 qPrintable(QString::number(coxa.final_deg)));
        const StepResult tibia = stepJoint(m, 2, 20.0, 1.5);
        QVERIFY2(std::abs(tibia.final_deg - 20.0) < 1.5,
                 qPrintable(QString::number(tibia.final_deg)));
    }

    void resetReplaysBitIdentically() {
        // the evolution reuses one simulator per thread: a run after another must equal a run
        // on a fresh one
        const sim::SimModel m = dcModel(R"(, "scale_to_torque_nm": 0.9)",
                                        R"("coulomb_viscous": {"friction_base": 0.08})");
        const sim::ReferenceSchedule sway = [](int i) {
            robot::JointArray a{};
            for (int j = 0; j < robot::kJoints; ++j)
                a[static_cast<size_t>(j)] = (i % 4 < 2 ? 12.0 : -12.0) * ((j % 3) == 1 ? 1 : 0.5);
            return a;
        };
        sim::RunOptions o;
        o.duration_s = 0.6;
        sim::Simulator fresh(m, sim::Setup::Floor);
        const sim::RunResult a = sim::runSchedule(fresh, sway, o);
        const sim::RunResult b = sim::runSchedule(fresh, sway, o);
        sim::Simulator other(m, sim::Setup::Floor);
        const sim::RunResult c = sim::runSchedule(other, sway, o);
        QCOMPARE(a.distance_m, c.distance_m);
        QCOMPARE(b.distance_m, c.distance_m);
        QCOMPARE(b.maxTorque_nm, c.maxTorque_nm);
        QCOMPARE(b.fell, c.fell);
    }

    void respectsTheScaledTorqueLimit() {
        // a large step saturates the duty: the torque reaches the scaled stall torque, no more
        // (the readout adds the hinge constraint's axial residue, ~1e-4 N m)
        const StepResult scaled =
            stepJoint(dcModel(R"(, "scale_to_torque_nm": 0.9)"), 1, 60.0, 0.5);
        QVERIFY2(scaled.maxTorque_nm <= 0.9 * 1.002 && scaled.maxTorque_nm > 0.85,
                 qPrintable(QString::number(scaled.maxTorque_nm)));
        const StepResult weaker =
            stepJoint(dcModel(R"(, "scale_to_torque_nm": 0.4)"), 1, 60.0, 0.5);
        QVERIFY2(weaker.maxTorque_nm <= 0.4 * 1.002 && weaker.maxTorque_nm > 0.38,
                 qPrintable(QString::number(weaker.maxTorque_nm)));
        // unscaled, the identified servo's stall torque (7.5 N m) is far above Ragno's 0.9
        const StepResult raw = stepJoint(dcModel(""), 1, 60.0, 0.5);
        QVERIFY2(raw.maxTorque_nm > 2.0, qPrintable(QString::number(raw.maxTorque_nm)));
    }
};

QTEST_GUILESS_MAIN(TestRagnoDcServo)
#include "test_ragno_dc_servo.moc"
