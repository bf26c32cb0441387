// The DC-motor servo law and the friction budget's stick/slip (core/sim/servo), as pure
// functions: duty and torque in known operating points. bam's friction terms are effects:
// tests/sim/test_effect_servo_friction.cpp.
#include "sim/servo/dc_motor.h"
#include "sim/servo/friction.h"

#include <QTest>
#include <cmath>

using namespace gs::sim::servo;

namespace {

bool near(double a, double b, double tol = 1e-12) {
    return std::abs(a - b) <= tol * std::max(1.0, std::abs(b));
}

} // namespace

class TestServo : public QObject {
    Q_OBJECT

private slots:
    void dutyIsTheFirmwaresPController() {
        DcMotorParams p;
        QVERIFY(near(dutyCycle(p, 32, 0.1), 32 * 0.16489 * 0.1));
        QVERIFY(near(dutyCycle(p, 8, -0.2), 8 * 0.16489 * -0.2));
        QCOMPARE(dutyCycle(p, 32, 0.5), 1.0); // saturated
        QCOMPARE(dutyCycle(p, 32, -0.5), -1.0);
        p.maxDuty = 0.9;
        QCOMPARE(dutyCycle(p, 32, 0.5), 0.9);
        QCOMPARE(dutyCycle(p, 0, 0.5), 0.0);
    }

    void torqueFromVoltageResistanceAndBackEmf() {
        DcMotorParams p;
        p.kt_nm_per_a = 2.0;
        p.resistance_ohm = 4.0;
        // stall: kt V d / R
        QVERIFY(near(motorTorque(p, 0.5, 12.0, 0.0, true), 2.0 * 6.0 / 4.0));
        // at the no-load speed duty V / kt the back-EMF cancels the drive
        QVERIFY(near(motorTorque(p, 0.5, 12.0, 3.0, true), 0.0));
        // faster than that the motor brakes
        QVERIFY(motorTorque(p, 0.5, 12.0, 4.0, true) < 0);
        // zero duty at speed: pure back-EMF braking -kt^2 w / R
        QVERIFY(near(motorTorque(p, 0.0, 12.0, 1.5, true), -2.0 * 2.0 * 1.5 / 4.0));
        // torque off: the bridge is open, no braking at any speed
        QCOMPARE(motorTorque(p, 0.7, 12.0, 5.0, false), 0.0);
        QCOMPARE(motorTorque(p, 0.0, 12.0, -5.0, false), 0.0);
    }

    void gearRatioScalesTheMotorConstant() {
        DcMotorParams direct;
        direct.kt_nm_per_a = 3.0;
        direct.gearRatio = 1;
        DcMotorParams geared = direct;
        geared.kt_nm_per_a = 0.01;
        geared.gearRatio = 300;
        QVERIFY(near(outputTorqueConstant(geared), 3.0));
        for (double w : {-2.0, 0.0, 1.0})
            QVERIFY(near(motorTorque(geared, 0.3, 12, w, true),
                         motorTorque(direct, 0.3, 12, w, true), 1e-9));
    }

    void specsHaveDefaultsInsideTheirBounds() {
        DcMotorParams p;
        for (const auto& s : dcMotorParameterSpecs()) {
            QVERIFY2(s.min <= s.defaultValue && s.defaultValue <= s.max, s.name.c_str());
            QVERIFY2(!s.unit.empty(), s.name.c_str());
            QCOMPARE(dcMotorParameter(p, s.name), s.defaultValue);
        }
        QVERIFY_THROWS_EXCEPTION(std::out_of_range, dcMotorParameter(p, "kv"));
    }

    void frictionSticksOrOpposes() {
        FrictionBudget b{0.1, 0.05};
        // it can stop the joint: exactly the stopping torque, opposite
        QCOMPARE(frictionTorque(b, 0.0, 0.04), -0.04);
        QCOMPARE(frictionTorque(b, 0.0, -0.07), 0.07);
        // it cannot: the whole budget (Coulomb + viscous at this speed) against tau_stop
        QVERIFY(near(frictionTorque(b, 2.0, 5.0), -(0.1 + 0.05 * 2.0)));
        QVERIFY(near(frictionTorque(b, -2.0, -5.0), 0.1 + 0.05 * 2.0));
        QCOMPARE(frictionTorque(b, 0.0, 0.0), 0.0);
    }
};

QTEST_APPLESS_MAIN(TestServo)
#include "test_servo.moc"
