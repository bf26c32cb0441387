// The servo friction family (core/sim/effects/servo_friction): bam's M1-M6 as sets of
// effects, each term of the budget as the paper writes it, the bench file's `effects` object
// and bam's legacy `friction` object, and that the robot's model refuses them.
#include "common/error.h"
#include "sim/bench_model.h"
#include "sim/effects/registry.h"
#include "sim/effects/servo_friction.h"
#include "sim/model.h"

#include <QTest>
#include <cmath>
#include <map>

using namespace gs;
using namespace gs::sim;

namespace {

bool near(double a, double b, double tol = 1e-12) {
    return std::abs(a - b) <= tol * std::max(1.0, std::abs(b));
}

/// The budget of bam's model `m` with the given parameters (by bam's names; the rest at their
/// defaults), at motor torque tm, external torque te and speed w.
FrictionContext budget(int m, const std::map<std::string, double>& values, double tm, double te,
                       double w) {
    BenchModel model;
    for (const Effect* e : benchEffects())
        benchEffectSettings(model, e->name()).enabled = false;
    for (const Effect* e : bamFrictionModel(m)) {
        EffectSettings& s = benchEffectSettings(model, e->name());
        s.enabled = true;
        const auto& params = e->description().parameters;
        for (size_t i = 0; i < params.size(); ++i)
            if (values.count(params[i].key))
                s.values[i] = values.at(params[i].key);
    }
    FrictionContext c;
    c.motorTorque_nm = tm;
    c.externalTorque_nm = te;
    c.omega_rad_s = w;
    for (const Effect* e : enabledBenchEffects(model))
        e->instantiate(benchEffectSettings(model, e->name()), 0.0)->friction(c);
    return c;
}

} // namespace

class TestEffectServoFriction : public QObject {
    Q_OBJECT

private slots:
    void bamModelsAreSetsOfEffects() {
        QCOMPARE(bamFrictionModel(1).size(), size_t(1));
        QCOMPARE(bamFrictionModel(4).size(), size_t(4));
        QCOMPARE(parseBamFrictionModel("M6"), std::optional<int>(6));
        QVERIFY(!parseBamFrictionModel("m7"));
        // The eleven friction parameters the data README lists for the authors' M6 fit.
        size_t n = 0;
        for (const Effect* e : bamFrictionModel(6))
            n += e->description().parameters.size();
        QCOMPARE(n, size_t(11));
        for (int m = 1; m <= 6; ++m) {
            BenchModel model;
            for (const Effect* e : benchEffects())
                benchEffectSettings(model, e->name()).enabled = false;
            for (const Effect* e : bamFrictionModel(m))
                benchEffectSettings(model, e->name()).enabled = true;
            QCOMPARE(bamFrictionName(model), "m" + std::to_string(m));
        }
        BenchModel custom;
        benchEffectSettings(custom, "load_friction").enabled = true;
        QCOMPARE(bamFrictionName(custom), std::string("m3"));
        benchEffectSettings(custom, "stribeck").enabled = true; // M4 without load_stribeck
        QCOMPARE(bamFrictionName(custom), std::string("custom"));
        QCOMPARE(benchEffectList(custom), std::string("coulomb_viscous+stribeck+load_friction"));
        // The bench carries its own effects and the robot effect with a bench form (backlash).
        for (const Effect* e : benchEffects())
            QVERIFY(e->onBench());
        for (const Effect* e : bamFrictionModel(6))
            QVERIFY(e->description().diagnosis.setups == Setups::Bench);
    }

    void m1IsCoulombPlusViscous() {
        for (double tm : {-2.0, 0.0, 1.0})
            for (double w : {0.0, 3.0}) {
                const FrictionContext b =
                    budget(1, {{"friction_base", 0.05}, {"friction_viscous", 0.06}}, tm, 0.3, w);
                QCOMPARE(b.coulomb_nm, 0.05);
                QCOMPARE(b.viscous_nms_per_rad, 0.06);
            }
    }

    void stribeckAddsFrictionAtRestOnly() {
        const std::map<std::string, double> p = {{"friction_base", 0.05},
                                                 {"friction_stribeck", 0.08},
                                                 {"dtheta_stribeck", 0.1},
                                                 {"alpha", 1.3}};
        QVERIFY(near(budget(2, p, 0, 0, 0).coulomb_nm, 0.13));
        QVERIFY(near(budget(2, p, 0, 0, 0.1).coulomb_nm, 0.05 + 0.08 * std::exp(-1.0)));
        QVERIFY(near(budget(2, p, 0, 0, -5).coulomb_nm, 0.05, 1e-9));
    }

    void loadDependentTerms() {
        const std::map<std::string, double> p = {{"friction_base", 0.01},
                                                 {"load_friction_base", 0.2},
                                                 {"friction_stribeck", 0.0},
                                                 {"load_friction_stribeck", 0.1},
                                                 {"dtheta_stribeck", 0.2}};
        // M3: mu |tau_e - tau_m| whatever the speed
        QVERIFY(near(budget(3, p, 1.0, -0.5, 2.0).coulomb_nm, 0.01 + 0.2 * 1.5));
        // M4 at rest adds mu_s |tau_e - tau_m|
        QVERIFY(near(budget(4, p, 1.0, -0.5, 0.0).coulomb_nm, 0.01 + 0.2 * 1.5 + 0.1 * 1.5));
    }

    void m5DriveAndBackDriveDiffer() {
        const std::map<std::string, double> p = {{"friction_base", 0.0},
                                                 {"friction_stribeck", 0.0},
                                                 {"load_friction_motor", 0.3},
                                                 {"load_friction_external", 0.05},
                                                 {"load_friction_motor_stribeck", 0.0},
                                                 {"load_friction_external_stribeck", 0.0}};
        QVERIFY(near(budget(5, p, 1.0, 0.0, 1.0).coulomb_nm, 0.3));  // from the motor side
        QVERIFY(near(budget(5, p, 0.0, 1.0, 1.0).coulomb_nm, 0.05)); // from the load side
        // |mu_e te - mu_m tm|: holding a load (te = -tm) sums both
        QVERIFY(near(budget(5, p, 1.0, -1.0, 1.0).coulomb_nm, 0.35));
    }

    void m6QuadraticOnlyWhenTorquesOppose() {
        const std::map<std::string, double> p = {{"friction_base", 0.0},
                                                 {"friction_stribeck", 0.0},
                                                 {"load_friction_motor", 0.0},
                                                 {"load_friction_external", 0.0},
                                                 {"load_friction_motor_stribeck", 0.0},
                                                 {"load_friction_external_stribeck", 0.0},
                                                 {"load_friction_motor_quad", 0.01},
                                                 {"load_friction_external_quad", 0.002},
                                                 {"dtheta_stribeck", 0.1}};
        QVERIFY(near(budget(6, p, 2.0, -1.0, 0).coulomb_nm, 0.002)); // motor wins: q_e te^2
        QVERIFY(near(budget(6, p, 1.0, -2.0, 0).coulomb_nm, 0.01));  // load wins: q_m tm^2
        QCOMPARE(budget(6, p, 1.0, 2.0, 0).coulomb_nm, 0.0);         // same signs: none
        QVERIFY(budget(6, p, 2.0, -1.0, 1.0).coulomb_nm < 1e-6);     // fades with speed
        QCOMPARE(budget(5, p, 2.0, -1.0, 0).coulomb_nm, 0.0);        // M5 has no quadratic term
    }

    void benchFileRoundTripAndLegacyFriction() {
        const BenchModel published = loadBenchModel(
            std::string(GS_SOURCE_DIR) + "/resources/examples/bench/sts3215-m6-published.json");
        QCOMPARE(bamFrictionName(published), std::string("m6"));
        const BenchModel back = parseBenchModel(benchModelToJson(published), "x.json");
        QCOMPARE(benchEffectList(back), benchEffectList(published));
        for (const Effect* e : benchEffects()) {
            BenchModel a = published, b = back;
            QVERIFY(benchEffectSettings(a, e->name()).values ==
                    benchEffectSettings(b, e->name()).values);
        }
        // bam's layout names its model and parameters; a parameter outside its bounds is named
        const std::string legacy =
            R"({"format":"gaitstudio-bench-robot","version":1,"id":"b","pendulum":{"arms":[{"length_m":0.1,"mass_kg":0.03}]},)"
            R"("servo":{"model":"dc_motor"},"friction":{"model":"m3","load_friction_base":0.3}})";
        BenchModel m3 = parseBenchModel(legacy, "b.json");
        QCOMPARE(bamFrictionName(m3), std::string("m3"));
        QCOMPARE(benchEffectSettings(m3, "load_friction").values[0], 0.3);
        std::string bad = legacy;
        bad.replace(bad.find("0.3"), 3, "1.5");
        QVERIFY_THROWS_EXCEPTION(InputError, parseBenchModel(bad, "b.json"));
    }

    void robotModelRefusesABenchEffect() {
        try {
            parseModel(
                R"({"format":"gaitstudio-model","version":1,"effects":{"stribeck":{"enabled":true}}})",
                "r.json");
            QFAIL("accepted");
        } catch (const InputError& e) {
            QVERIFY2(std::string(e.what()).find("effects.stribeck") != std::string::npos, e.what());
        }
    }
};

QTEST_APPLESS_MAIN(TestEffectServoFriction)
#include "test_effect_servo_friction.moc"
