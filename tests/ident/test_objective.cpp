// The identification objective's two measures: paper eq. 8 on the scored channels, and every
// measured channel in units of the sensor noise (a model that made the data scores about one
// per experiment, whatever the channels' units).
#include "../common/engine_under_test.h"
#include "ident/objective.h"
#include "ident/synthesize.h"
#include "sim/model.h"
#include "sim/parameters.h"

#include <QtTest>

#include <cmath>

using namespace gs;

namespace {

double sumSquares(const std::vector<double>& r) {
    double s = 0;
    for (double v : r)
        s += v * v;
    return s;
}

ident::Dataset noisyData(const sim::SimModel& truth) {
    ident::SynthesizeOptions o;
    o.only = {"exp1", "exp5", "ver1"};
    o.seed = 11;
    return ident::synthesizeDataset(truth, o);
}

std::vector<const ident::Experiment*> everyExperiment(const ident::Dataset& d) {
    std::vector<const ident::Experiment*> out;
    for (const auto& e : d.experiments)
        out.push_back(&e);
    return out;
}

} // namespace

class TestObjective : public QObject {
    Q_OBJECT
private slots:
    void allChannelsScoreTheTruthAsNoise() {
        const sim::SimModel truth = test::modelUnderTest();
        const ident::Dataset data = noisyData(truth);
        const auto all = everyExperiment(data);
        const ident::Objective f(truth, data, {}, all, 2, ident::ErrorMeasure::AllChannels);
        const double chi2 = f.error({});
        // three experiments, each the mean of (rms / sigma)^2 over its channels: about 1 each
        QVERIFY2(chi2 > 2.7 && chi2 < 3.3, qPrintable(QString::number(chi2)));
        const std::vector<double> r = f.residuals({});
        QVERIFY(std::abs(sumSquares(r) - chi2) < 1e-9 * chi2);
        // with a tenth of the noise assumed, the same residuals weigh 100 times as much
        ident::NoiseLevels tenth;
        tenth.q_deg /= 10;
        tenth.position_m /= 10;
        tenth.trunkAngle_deg /= 10;
        tenth.acc_m_s2 /= 10;
        tenth.gyro_deg_s /= 10;
        const ident::Objective g(truth, data, {}, all, 2, ident::ErrorMeasure::AllChannels, tenth);
        QVERIFY(std::abs(g.error({}) / chi2 - 100) < 1e-6);
    }

    void allChannelsSeeWhatTheScoredChannelsHide() {
        // A payload's offset barely moves the scored end positions of a gait but tilts the
        // trunk: the all-channel measure grows far more than eq. 8 does.
        sim::SimModel truth = test::modelUnderTest();
        sim::setEffectEnabled(truth, "payload", true);
        sim::setParameter(truth, "payload.mass_kg", 0.4);
        sim::setParameter(truth, "payload.y_m", 0.05);
        const ident::Dataset data = noisyData(truth);
        const auto all = everyExperiment(data);
        sim::SimModel heavier = test::modelUnderTest();
        heavier.base.trunkMass_kg += 0.4; // the mass without the offset
        const ident::Objective truthAll(truth, data, {}, all, 2, ident::ErrorMeasure::AllChannels);
        const ident::Objective heavierAll(heavier, data, {}, all, 2,
                                          ident::ErrorMeasure::AllChannels);
        QVERIFY2(heavierAll.error({}) > 10 * truthAll.error({}),
                 qPrintable(QString("%1 vs %2").arg(heavierAll.error({})).arg(truthAll.error({}))));
    }

    void residualLengthIsFixedPerExperimentSet() {
        const sim::SimModel m = test::modelUnderTest();
        const ident::Dataset data = noisyData(m);
        const auto all = everyExperiment(data);
        const ident::Objective f(m, data, {"k"}, all, 2, ident::ErrorMeasure::AllChannels);
        const size_t n = f.residuals({0.2}).size();
        QVERIFY(n > 0);
        QCOMPARE(f.residuals({0.8}).size(), n);
    }

    void measureNames() {
        QCOMPARE(ident::errorMeasureFromName("scored"), ident::ErrorMeasure::Scored);
        QCOMPARE(
            ident::errorMeasureFromName(ident::errorMeasureName(ident::ErrorMeasure::AllChannels)),
            ident::ErrorMeasure::AllChannels);
        QVERIFY_THROWS_EXCEPTION(std::exception, ident::errorMeasureFromName("rms"));
    }
};

QTEST_APPLESS_MAIN(TestObjective)
#include "test_objective.moc"
