// The reality-gap loop on data with a hidden effect: diagnose names it, the fit recovers it,
// and once it is in the model the diagnosis says "none". Every diagnosis here weighs all
// candidates of the effect library; the confusion table over every effect is `ctest -L long`.
#include "../common/engine_under_test.h"
#include "ident/diagnose.h"
#include "ident/identify.h"
#include "ident/synthesize.h"
#include "sim/parameters.h"

#include <QTest>
#include <cmath>

using namespace gs;

namespace {
const ident::CandidateResult* find(const ident::DiagnoseResult& r, const std::string& effect) {
    for (const auto& c : r.ranking)
        if (c.effect == effect)
            return &c;
    return nullptr;
}
} // namespace

class TestDiagnose : public QObject {
    Q_OBJECT
    ident::Dataset backlash;
    ident::DiagnoseResult backlashResult;

private slots:
    void initTestCase() { backlash = ident::loadDataset(GS_EXAMPLES_DIR "/backlash-example"); }

    void backlashExampleNamesBacklash() {
        backlashResult = ident::diagnose(sim::defaultModel(), backlash); // every candidate
        qInfo("%s", backlashResult.explanation.c_str());
        QCOMPARE(QString::fromStdString(backlashResult.verdict), QString("backlash"));
        const ident::CandidateResult* c = find(backlashResult, "backlash");
        QVERIFY(c);
        const double width = c->values.at("backlash.width_deg");
        qInfo("backlash width %.3f deg (true 4.0), held-out %.4f -> %.4f m", width,
              c->heldoutBefore, c->heldoutAfter);
        QVERIFY2(std::abs(width - 4.0) <= 1.0, qPrintable(QString::number(width)));
        QVERIFY(c->heldoutAfter <= 0.5 * c->heldoutBefore); // measured: 56 % less
    }

    void loopClosesOnTheBacklashExample() {
        const ident::CandidateResult* c = find(backlashResult, "backlash");
        QVERIFY(c);
        const ident::DiagnoseResult again = ident::diagnose(c->model, backlash);
        qInfo("%s", again.explanation.c_str());
        QCOMPARE(QString::fromStdString(again.verdict), QString("none"));
    }

    void baselineExampleGetsNone() {
        const ident::Dataset baseline = ident::loadDataset(GS_SHARED_DIR "/data/baseline-example");
        const ident::DiagnoseResult r = ident::diagnose(sim::defaultModel(), baseline);
        qInfo("%s", r.explanation.c_str());
        QCOMPARE(QString::fromStdString(r.verdict), QString("none"));
    }

    void hiddenLatencyIsNamed() {
        sim::SimModel truth = sim::defaultModel();
        sim::setEffectEnabled(truth, "latency", true);
        sim::setParameter(truth, "latency.delay_ms", 40);
        ident::SynthesizeOptions so;
        so.seed = 11;
        const ident::Dataset d = ident::synthesizeDataset(truth, so);
        const ident::DiagnoseResult r = ident::diagnose(sim::defaultModel(), d);
        qInfo("%s", r.explanation.c_str());
        QCOMPARE(QString::fromStdString(r.verdict), QString("latency"));
        const double delay = find(r, "latency")->values.at("latency.delay_ms");
        QVERIFY2(std::abs(delay - 40) < 6, qPrintable(QString::number(delay)));
    }

    void identifyRecoversServoParameters() {
        sim::SimModel truth = test::modelUnderTest();
        truth.base.servoGain_per_s = 11.0;
        truth.base.omegaMax_rad_s = 5.2;
        ident::SynthesizeOptions so;
        so.seed = 5;
        so.only = {"exp1", "exp2", "exp3", "leg2_j1", "leg4_j2", "leg6_j3"};
        const ident::Dataset d = ident::synthesizeDataset(truth, so);
        ident::IdentifyOptions o;
        o.parameters = {"k", "omega_max"};
        o.maxEvaluations = 24;
        std::vector<Progress> reports;
        o.progress = [&reports](const Progress& p) {
            reports.push_back(p);
            return true;
        };
        const ident::IdentifyResult r = ident::identify(test::modelUnderTest(), d, o);
        QVERIFY(r.errorAfter < 0.5 * r.errorBefore);
        // the searches' reports as the whole call's: simulations counted up, the global
        // search's best error never above the start's, the fraction below 1 until the end
        QVERIFY(!reports.empty());
        QCOMPARE(reports.front().stage, std::string("cmaes"));
        QCOMPARE(reports.back().stage, std::string("refine"));
        for (size_t i = 0; i < reports.size(); ++i) {
            QVERIFY(reports[i].fraction >= 0 && reports[i].fraction <= 0.99);
            // planned: the budget, then p + 2 simulations per refinement iteration (its
            // Jacobian and the trial step) and the covariance's, and the final check
            QCOMPARE(reports[i].total, int64_t(24 + (o.refineIterations + 1) * (2 + 2) + 1));
            if (reports[i].stage == "cmaes")
                QVERIFY(reports[i].best <= r.errorBefore * (1 + 1e-12));
            if (i > 0)
                QVERIFY(reports[i].done >= reports[i - 1].done);
        }
        for (const auto& p : r.parameters) {
            const double want = p.name == "k" ? 11.0 : 5.2;
            QVERIFY2(std::abs(p.value - want) < 0.05 * want,
                     qPrintable(QString("%1 = %2").arg(p.name.c_str()).arg(p.value)));
            QVERIFY(p.identifiable);
            QVERIFY(p.ciLow <= p.value && p.value <= p.ciHigh);
        }
        QCOMPARE(r.table.size(), d.experiments.size());
    }
};

QTEST_APPLESS_MAIN(TestDiagnose)
#include "test_diagnose.moc"
