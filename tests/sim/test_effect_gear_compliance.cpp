// gear_compliance: a series spring-damper between each servo's motor and its link.
#include "robot/leg_states.h"
#include "sim/parameters.h"
#include "sim/run.h"
#include "sim/simulator.h"

#include <QTest>
#include <cmath>

using namespace gs;

namespace {

sim::SimModel compliant(double stiffness, double damping) {
    sim::SimModel m = sim::defaultModel();
    sim::setEffectEnabled(m, "gear_compliance", true);
    sim::setParameter(m, "gear_compliance.stiffness_nm_per_rad", stiffness);
    sim::setParameter(m, "gear_compliance.damping_nms_per_rad", damping);
    return m;
}

/// The tripod of states 1 and 4 (as in test_sim).
sim::ReferenceSchedule tripod(const robot::LegStateTable& table) {
    return [&table](int i) {
        const int a = i % 2 == 0 ? 1 : 4;
        const int b = robot::phaseShift(a);
        return robot::referencesForStates(table, {a, b, a, b, a, b});
    };
}

/// The joint angles after settling on the stand in the neutral pose, and their torques.
std::pair<robot::JointArray, robot::JointArray> settledOnStand(const sim::SimModel& m) {
    sim::Simulator s(m, sim::Setup::Stand, 1.0);
    return {s.sensors().q_rad, s.sensors().torque_nm};
}

} // namespace

class TestGearCompliance : public QObject {
    Q_OBJECT
private slots:
    void modelFileRoundTrip() {
        const std::string text = R"({"format": "gaitstudio-model", "version": 1,
            "effects": {"gear_compliance": {"stiffness_nm_per_rad": 7.5,
                        "damping_nms_per_rad": 0.01, "joints": ["leg2_femur", "leg3_tibia"]}}})";
        const sim::SimModel m = sim::parseModel(text, "gear.json");
        QVERIFY(sim::effectEnabled(m, "gear_compliance"));
        QCOMPARE(sim::getParameter(m, "gear_compliance.stiffness_nm_per_rad"), 7.5);
        QCOMPARE(sim::effectSettings(m, "gear_compliance").joints, (std::vector<int>{4, 8}));
        const sim::SimModel back = sim::parseModel(sim::modelToJson(m), "back.json");
        QCOMPARE(sim::modelToJson(back), sim::modelToJson(m));
        // Off, it is not written: models without it keep their file text and modelKey().
        QVERIFY(sim::modelToJson(sim::defaultModel()).find("gear_compliance") == std::string::npos);
        try {
            sim::parseModel(R"({"format": "gaitstudio-model", "version": 1, "effects":
                {"gear_compliance": {"stiffness_nm_per_rad": -1}}})",
                            "bad.json");
            QFAIL("a negative stiffness was accepted");
        } catch (const std::exception& e) {
            QVERIFY(std::string(e.what()).find("effects.gear_compliance.stiffness_nm_per_rad") !=
                    std::string::npos);
        }
    }

    /// Static: on the stand the leg's weight winds each gear by its torque over K, the link
    /// sags by that much from the motor angle (which the servo holds at the reference).
    void linkSagsByTorqueOverStiffness() {
        const double k = 5.0;
        const auto [q, tau] = settledOnStand(compliant(k, 0.05));
        const auto [q0, tau0] = settledOnStand(sim::defaultModel());
        int checked = 0;
        for (int j = 0; j < robot::kJoints; ++j) {
            if (std::abs(tau[j]) < 0.05)
                continue; // an unloaded joint (a coxa) barely moves
            ++checked;
            const double sag = std::abs(q[j] - q0[j]);
            const double expected = std::abs(tau[j]) / k;
            QVERIFY2(std::abs(sag - expected) < 0.15 * expected + 1e-4,
                     (sim::jointName(j) + ": sag " + std::to_string(sag) + " rad, torque/K " +
                      std::to_string(expected))
                         .c_str());
        }
        QVERIFY(checked >= 6);
    }

    /// Stiff, it is the rigid servo; soft, it walks differently; stable at the 1 ms step from
    /// the softest to the stiffest gear, with and without damping.
    void stableAndConvergesToTheRigidServo() {
        const auto table = robot::makeLegStateTable(sim::defaultModel().robot);
        auto walk = [&](const sim::SimModel& m) {
            sim::Simulator s(m, sim::Setup::Floor);
            return sim::runSchedule(s, tripod(table), sim::RunOptions{});
        };
        const sim::RunResult rigid = walk(sim::defaultModel());
        for (double k : {1.0, 1000.0})
            for (double d : {0.0, 1.0}) {
                const sim::RunResult r = walk(compliant(k, d));
                QVERIFY2(!r.blewUp,
                         ("K " + std::to_string(k) + ", D " + std::to_string(d)).c_str());
            }
        const sim::RunResult stiff = walk(compliant(1000.0, 0.5));
        QVERIFY(std::abs(stiff.distance_m - rigid.distance_m) < 0.1 * std::abs(rigid.distance_m));
        const sim::RunResult soft = walk(compliant(3.0, 0.01));
        QVERIFY(std::abs(soft.distance_m - rigid.distance_m) > 0.01);
    }

    /// Under a step the soft, lightly damped gear rings: the link overshoots the reference,
    /// which the rigid velocity servo of eq. 1 never does.
    void lightlyDampedGearOvershoots() {
        auto peak = [](const sim::SimModel& m) {
            sim::Simulator s(m, sim::Setup::Stand, 0.5);
            robot::JointArray refs{};
            refs[0] = 20.0; // leg 1 coxa: no gravity load about its axis
            s.setReferences(refs);
            double most = 0;
            for (int i = 0; i < 1000; ++i) {
                s.step();
                most = std::max(most, s.sensors().q_rad[0] * 180.0 / M_PI);
            }
            return most;
        };
        QVERIFY(peak(sim::defaultModel()) < 20.05);
        QVERIFY(peak(compliant(1.0, 0.0)) > 20.2);
    }
};

QTEST_APPLESS_MAIN(TestGearCompliance)
#include "test_effect_gear_compliance.moc"
