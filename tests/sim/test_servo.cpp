// The DC-motor servo law and bam's six friction models (core/sim/servo), as pure functions:
// duty and torque in known operating points, each model's budget term by term, stick/slip.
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
        for (const auto& s : frictionParameterSpecs()) {
            QVERIFY2(s.min <= s.defaultValue && s.defaultValue <= s.max, s.name.c_str());
            FrictionParams f;
            QCOMPARE(frictionParameter(f, s.name), s.defaultValue);
            frictionParameter(f, s.name) = 0.123;
            QCOMPARE(frictionParameter(f, s.name), 0.123);
        }
        QVERIFY_THROWS_EXCEPTION(std::out_of_range, dcMotorParameter(p, "kv"));
        FrictionParams f;
        QVERIFY_THROWS_EXCEPTION(std::out_of_range, frictionParameter(f, "mu"));
    }

    void modelNamesAndParameters() {
        QCOMPARE(parseFrictionModel("m4"), std::optional(FrictionModel::M4));
        QCOMPARE(parseFrictionModel("M6"), std::optional(FrictionModel::M6));
        QVERIFY(!parseFrictionModel("m7"));
        QCOMPARE(frictionModelName(FrictionModel::M5), std::string("m5"));
        QCOMPARE(frictionParameterNames(FrictionModel::M1),
                 (std::vector<std::string>{"friction_base", "friction_viscous"}));
        QCOMPARE(
            frictionParameterNames(FrictionModel::M3),
            (std::vector<std::string>{"friction_base", "load_friction_base", "friction_viscous"}));
        // The eleven friction parameters the data README lists for the authors' M6 fit.
        const std::vector<std::string> m6 = frictionParameterNames(FrictionModel::M6);
        QCOMPARE(m6.size(), size_t(11));
        for (const char* n :
             {"friction_base", "friction_stribeck", "load_friction_motor", "load_friction_external",
              "load_friction_motor_stribeck", "load_friction_external_stribeck",
              "load_friction_motor_quad", "load_friction_external_quad", "dtheta_stribeck", "alpha",
              "friction_viscous"})
            QVERIFY2(std::find(m6.begin(), m6.end(), n) != m6.end(), n);
    }

    void m1IsCoulombPlusViscous() {
        FrictionParams p;
        p.base_nm = 0.05;
        p.viscous_nms_per_rad = 0.06;
        for (double tm : {-2.0, 0.0, 1.0})
            for (double w : {0.0, 3.0}) {
                const FrictionBudget b = frictionBudget(FrictionModel::M1, p, tm, 0.3, w);
                QCOMPARE(b.coulomb_nm, 0.05);
                QCOMPARE(b.viscous_nms_per_rad, 0.06);
            }
    }

    void stribeckAddsFrictionAtRestOnly() {
        FrictionParams p;
        p.base_nm = 0.05;
        p.stribeck_nm = 0.08;
        p.stribeckSpeed_rad_s = 0.1;
        p.stribeckAlpha = 1.3;
        QVERIFY(near(frictionBudget(FrictionModel::M2, p, 0, 0, 0).coulomb_nm, 0.13));
        const double at = frictionBudget(FrictionModel::M2, p, 0, 0, 0.1).coulomb_nm;
        QVERIFY(near(at, 0.05 + 0.08 * std::exp(-1.0)));
        QVERIFY(near(frictionBudget(FrictionModel::M2, p, 0, 0, -5).coulomb_nm, 0.05, 1e-9));
    }

    void loadDependentTerms() {
        FrictionParams p;
        p.base_nm = 0.01;
        p.loadBase = 0.2;
        p.stribeck_nm = 0.0;
        p.loadStribeck = 0.1;
        p.stribeckSpeed_rad_s = 0.2;
        // M3: mu |tau_e - tau_m| whatever the speed
        QVERIFY(near(frictionBudget(FrictionModel::M3, p, 1.0, -0.5, 2.0).coulomb_nm,
                     0.01 + 0.2 * 1.5));
        // M4 at rest adds mu_s |tau_e - tau_m|
        QVERIFY(near(frictionBudget(FrictionModel::M4, p, 1.0, -0.5, 0.0).coulomb_nm,
                     0.01 + 0.2 * 1.5 + 0.1 * 1.5));
    }

    void m5DriveAndBackDriveDiffer() {
        FrictionParams p;
        p.base_nm = 0.0;
        p.stribeck_nm = 0.0;
        p.loadMotor = 0.3;
        p.loadExternal = 0.05;
        p.loadMotorStribeck = 0.0;
        p.loadExternalStribeck = 0.0;
        // the same 1 N m through the gearbox: from the motor side vs from the load side
        const double drive = frictionBudget(FrictionModel::M5, p, 1.0, 0.0, 1.0).coulomb_nm;
        const double back = frictionBudget(FrictionModel::M5, p, 0.0, 1.0, 1.0).coulomb_nm;
        QVERIFY(near(drive, 0.3));
        QVERIFY(near(back, 0.05));
        // |mu_e te - mu_m tm|: holding a load (te = -tm) sums both
        QVERIFY(near(frictionBudget(FrictionModel::M5, p, 1.0, -1.0, 1.0).coulomb_nm, 0.35));
    }

    void m6QuadraticOnlyWhenTorquesOppose() {
        FrictionParams p;
        p.base_nm = p.stribeck_nm = 0;
        p.loadMotor = p.loadExternal = p.loadMotorStribeck = p.loadExternalStribeck = 0;
        p.loadMotorQuad_per_nm = 0.01;
        p.loadExternalQuad_per_nm = 0.002;
        p.stribeckSpeed_rad_s = 0.1;
        // at rest (s = 1), motor winning against the load: q_e te^2
        QVERIFY(near(frictionBudget(FrictionModel::M6, p, 2.0, -1.0, 0).coulomb_nm, 0.002));
        // the load winning: q_m tm^2
        QVERIFY(near(frictionBudget(FrictionModel::M6, p, 1.0, -2.0, 0).coulomb_nm, 0.01));
        // same signs: no quadratic term; and it fades with speed like the Stribeck term
        QCOMPARE(frictionBudget(FrictionModel::M6, p, 1.0, 2.0, 0).coulomb_nm, 0.0);
        QVERIFY(frictionBudget(FrictionModel::M6, p, 2.0, -1.0, 1.0).coulomb_nm < 1e-6);
        // M5 has no quadratic term
        QCOMPARE(frictionBudget(FrictionModel::M5, p, 2.0, -1.0, 0).coulomb_nm, 0.0);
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
