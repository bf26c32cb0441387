// Diagnosis on every measured channel (DiagnoseOptions::allChannels): a payload carried at an
// offset, which the scored end positions barely show, is named from the joint angles, trunk
// attitude and IMU of the floor experiments, with its offset; a sensor offset, which only its
// own joint's measured angle shows, is named with its joint and size, and the loop
// (ident::diagnoseLoop) closes at `none`.
#include "../common/engine_under_test.h"
#include "ident/diagnose.h"
#include "ident/diagnose_loop.h"
#include "ident/synthesize.h"
#include "sim/engine.h"
#include "sim/parameters.h"

#include <QTest>
#include <algorithm>
#include <cmath>

using namespace gs;

class TestDiagnoseChannels : public QObject {
    Q_OBJECT
private slots:
    void payloadOffsetIsNamedOnEveryChannel() {
        sim::SimModel truth = sim::defaultModel();
        sim::setEffectEnabled(truth, "payload", true);
        sim::setParameter(truth, "payload.mass_kg", 0.4);
        sim::setParameter(truth, "payload.y_m", 0.05);
        ident::SynthesizeOptions so;
        so.seed = 1;
        const ident::Dataset data = ident::synthesizeDataset(truth, so);
        ident::DiagnoseOptions o;
        o.allChannels = true;
        // the floor candidates, which compete for the same channels, and a stand one
        o.candidates = {"payload", "soft_floor", "foot_friction", "latency"};
        const ident::DiagnoseResult r = ident::diagnose(sim::defaultModel(), data, o);
        qInfo("%s (%.0f s)", r.explanation.c_str(), r.wall_s);
        QCOMPARE(QString::fromStdString(r.verdict), QString("payload"));
        const ident::CandidateResult& c = r.ranking.front();
        QCOMPARE(c.measure, ident::ErrorMeasure::AllChannels);
        const double y = c.values.at("payload.y_m");
        const double mass = c.values.at("payload.mass_kg");
        const double total = mass + c.values.at("trunk_mass");
        qInfo("payload %.3f kg at y = %.3f m, trunk + payload %.3f kg (truth 0.4 kg at 0.05 m, "
              "1.41 kg); held-out %.1f -> %.1f",
              mass, y, total, c.heldoutBefore, c.heldoutAfter);
        QVERIFY2(std::abs(y - 0.05) < 0.015, qPrintable(QString::number(y)));
        QVERIFY2(std::abs(total - 1.41) < 0.1, qPrintable(QString::number(total)));
        QVERIFY(c.heldoutAfter < 0.6 * c.heldoutBefore);
        for (const auto& other : r.ranking)
            if (other.effect == "latency")
                QCOMPARE(other.measure, ident::ErrorMeasure::Scored);
    }

    /// What an earlier step of the loop added with a few floor iterations is refined when the
    /// model is re-identified: the floor effect's parameters with the trunk mass, on the floor.
    void anEnabledPayloadIsRefinedOnTheFloor() {
        sim::SimModel truth = sim::defaultModel();
        sim::setEffectEnabled(truth, "payload", true);
        sim::setParameter(truth, "payload.mass_kg", 0.4);
        sim::setParameter(truth, "payload.y_m", 0.08);
        ident::SynthesizeOptions so;
        so.seed = 1;
        so.only = {"exp1", "exp5", "exp6"}; // a stand experiment and two gaits
        const ident::Dataset data = ident::synthesizeDataset(truth, so);
        sim::SimModel current = sim::defaultModel();
        sim::setEffectEnabled(current, "payload", true);
        sim::setParameter(current, "payload.mass_kg", 0.2);
        sim::setParameter(current, "payload.y_m", 0.04); // a point of its start grid
        ident::DiagnoseOptions o;
        o.candidates = {"latency"};
        const ident::DiagnoseResult r = ident::diagnose(current, data, o);
        const double y = sim::getParameter(r.baseModel, "payload.y_m");
        const double total = sim::getParameter(r.baseModel, "payload.mass_kg") +
                             sim::getParameter(r.baseModel, "trunk_mass");
        qInfo("re-identified: payload at y = %.3f m, trunk + payload %.3f kg (truth 0.08 m, "
              "1.41 kg; start 0.04 m, 1.2 kg) (%.0f s)",
              y, total, r.wall_s);
        QVERIFY2(std::abs(y - 0.08) < 0.015, qPrintable(QString::number(y)));
        QVERIFY2(std::abs(total - 1.41) < 0.1, qPrintable(QString::number(total)));
        QCOMPARE(QString::fromStdString(r.verdict), QString("none"));

        // The compass-searched parameters' profiles: each at the model's value, inside its
        // interval; the trunk's and the payload's mass trade off (the floor sees their sum).
        const std::vector<std::string> searched = {"trunk_mass", "payload.mass_kg", "payload.x_m",
                                                   "payload.y_m"};
        QCOMPARE(r.baseProfile.size(), searched.size());
        for (size_t i = 0; i < searched.size(); ++i) {
            const ident::ParameterProfile& p = r.baseProfile[i];
            std::string trades;
            for (const auto& other : p.tradesWith)
                trades += " " + other;
            qInfo("%s = %.4g: %s, %.4g … %.4g, %zu probes; trades off with:%s", p.name.c_str(),
                  p.value, p.determined ? "determined" : "UNDETERMINED", p.lo, p.hi,
                  p.probes.size(), trades.c_str());
            QCOMPARE(QString::fromStdString(p.name), QString::fromStdString(searched[i]));
            QCOMPARE(p.value, sim::getParameter(r.baseModel, p.name));
            QVERIFY(p.lo <= p.value && p.value <= p.hi);
            QVERIFY(!p.probes.empty());
            // inside the interval the probes fit within the tolerance, outside they do not
            const double limit = p.fitError * (1 + ident::kProfileTolerance);
            for (const auto& q : p.probes)
                QVERIFY2((q.at >= p.lo && q.at <= p.hi) == (q.error <= limit),
                         qPrintable(QString("%1 at %2: %3 for a fit of %4")
                                        .arg(QString::fromStdString(p.name))
                                        .arg(q.at)
                                        .arg(q.error)
                                        .arg(p.fitError)));
        }
        const auto trades = [&](size_t i, const std::string& other) {
            const auto& t = r.baseProfile[i].tradesWith;
            return std::find(t.begin(), t.end(), other) != t.end();
        };
        QVERIFY(trades(0, "payload.mass_kg") && trades(1, "trunk_mass"));
        QVERIFY(!r.baseProfile[0].determined && !r.baseProfile[1].determined);
        QVERIFY(r.explanation.find("trades off with") != std::string::npos);
        QCOMPARE(ident::diagnoseToJson(r)["base_profile"].size(), searched.size());
    }

    void sensorOffsetIsNamedOnItsOwnChannelAndTheLoopCloses() {
        sim::SimModel truth = test::modelUnderTest();
        sim::setEffectEnabled(truth, "sensor_offset", true);
        sim::setEffectJoint(truth, "sensor_offset", robot::jointIndex(2, 2)); // leg3_tibia
        sim::setParameter(truth, "sensor_offset.offset_deg", -3.0);
        ident::SynthesizeOptions so;
        so.seed = 4;
        // the stand experiments, one paper gait and one verification gait: an offset shows on
        // its joint's angle wherever that joint moves, and the floor replays are most of the CPU
        so.only = {"exp1",    "exp2",    "exp3",    "exp5",    "ver1",    "leg2_j1", "leg2_j2",
                   "leg2_j3", "leg3_j1", "leg3_j2", "leg3_j3", "leg4_j1", "leg4_j2", "leg4_j3",
                   "leg5_j1", "leg5_j2", "leg5_j3", "leg6_j1", "leg6_j2", "leg6_j3"};
        const ident::Dataset data = ident::synthesizeDataset(truth, so);
        ident::DiagnoseLoopOptions lo;
        // stand candidates only: what competes with an offset for a joint's angle residual (the
        // MuJoCo engine cannot express backlash)
        for (const char* e : {"sensor_offset", "deadband", "backlash"})
            if (sim::engineCannotExpress(truth, e).empty())
                lo.diagnose.candidates.push_back(e);
        std::vector<std::string> stages;
        lo.progress = [&](const Progress& p) {
            stages.push_back(p.stage);
            return true;
        };
        const ident::DiagnoseLoopResult loop =
            ident::diagnoseLoop(test::modelUnderTest(), data, lo);
        QCOMPARE(loop.steps.size(), size_t(2));
        const ident::DiagnoseResult& r = loop.steps[0].diagnosis;
        qInfo("%s (%.0f s)", r.explanation.c_str(), r.wall_s);
        QCOMPARE(QString::fromStdString(loop.steps[0].added), QString("sensor_offset"));
        const ident::CandidateResult& c = r.ranking.front();
        QCOMPARE(QString::fromStdString(c.joint), QString("leg3_tibia"));
        QCOMPARE(QString::fromStdString(loop.steps[0].joint), QString("leg3_tibia"));
        const double offset = c.values.at("sensor_offset.offset_deg");
        QVERIFY2(std::abs(offset + 3.0) < 0.2, qPrintable(QString::number(offset)));
        QVERIFY(c.heldoutAfter < 0.2 * c.heldoutBefore);
        QCOMPARE(loop.steps[0].heldoutAfter, c.heldoutAfter);

        // the loop closes: with the offset in the model nothing is left to explain, and the
        // second step tried only what the model lacks
        qInfo("again: %s", loop.steps[1].diagnosis.explanation.c_str());
        QCOMPARE(QString::fromStdString(loop.steps[1].added), QString("none"));
        QVERIFY(loop.endedAtNone && !loop.cancelled);
        QCOMPARE(loop.named, std::vector<std::string>{"sensor_offset"});
        for (const auto& candidate : loop.steps[1].diagnosis.ranking)
            QVERIFY(candidate.effect != "sensor_offset");
        // the final model: the offset re-identified with the servo, on its joint
        QVERIFY(sim::effectEnabled(loop.model, "sensor_offset"));
        QCOMPARE(sim::effectJoint(loop.model, "sensor_offset"), robot::jointIndex(2, 2));
        const double final_ = sim::getParameter(loop.model, "sensor_offset.offset_deg");
        QVERIFY2(std::abs(final_ + 3.0) < 0.2, qPrintable(QString::number(final_)));
        // progress names the step
        QVERIFY(!stages.empty() && stages.front().rfind("step 1: ", 0) == 0);
        QVERIFY(stages.back().rfind("step 2: ", 0) == 0);

        const Json json = ident::diagnoseLoopToJson(loop);
        QCOMPARE(json["steps"].size(), size_t(2));
        QCOMPARE(QString::fromStdString(json["steps"][0]["added"].get<std::string>()),
                 QString("sensor_offset"));
        QVERIFY(json["ended_at_none"].get<bool>());
    }

    void aCancelledLoopKeepsTheStepsItFinished() {
        sim::SimModel truth = sim::defaultModel();
        sim::setEffectEnabled(truth, "sensor_offset", true);
        sim::setEffectJoint(truth, "sensor_offset", robot::jointIndex(2, 2));
        sim::setParameter(truth, "sensor_offset.offset_deg", -3.0);
        ident::SynthesizeOptions so;
        so.seed = 4;
        so.only = {"leg3_j3", "leg2_j1", "exp1"};
        const ident::Dataset data = ident::synthesizeDataset(truth, so);
        ident::DiagnoseLoopOptions lo;
        lo.diagnose.candidates = {"sensor_offset"};
        lo.progress = [](const Progress&) { return false; };
        const ident::DiagnoseLoopResult loop = ident::diagnoseLoop(sim::defaultModel(), data, lo);
        QVERIFY(loop.cancelled);
        QVERIFY(loop.steps.empty() && loop.named.empty() && !loop.endedAtNone);
        QVERIFY(!sim::effectEnabled(loop.model, "sensor_offset"));
    }
};

QTEST_APPLESS_MAIN(TestDiagnoseChannels)
#include "test_diagnose_channels.moc"
