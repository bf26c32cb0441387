// The campaign chart (widgets/evolution/campaign_chart.h) on a synthetic summary, offscreen: a
// mean line and a ±1 sd band per stage, the legend "stage N (K seeds)", the paper's speeds as
// dashed lines, the axis labels and title, and the PNG export at the asked size.
#include "evo/campaign_summary.h"
#include "widgets/evolution/campaign_chart.h"

#include <qcustomplot.h>

#include <QImage>
#include <QTemporaryDir>
#include <QtTest>

using namespace gs;
using namespace gs::widgets;

namespace {

// Stage 2 over ten seeds, stage 4 over three, every 50 new evaluations.
const char* kSummary = "stage,evaluations,runs,mean_best_fitness,sd_best_fitness,min_best_fitness,"
                       "max_best_fitness,mean_best_speed_mps\n"
                       "2,50,10,0.01,0.004,0.002,0.02,0.01\n"
                       "2,100,10,0.03,0.006,0.02,0.04,0.03\n"
                       "2,150,10,0.05,0.01,0.03,0.07,0.05\n"
                       "4,50,2,0.04,0.02,0.02,0.06,0.04\n"
                       "4,100,3,0.07,0.015,0.05,0.09,0.07\n";

QStringList legendNames(QCustomPlot* plot) {
    QStringList names;
    for (int i = 0; i < plot->legend->itemCount(); ++i)
        if (auto* item = qobject_cast<QCPPlottableLegendItem*>(plot->legend->item(i)))
            names << item->plottable()->name();
    return names;
}

} // namespace

class TestCampaignChart : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

private slots:
    void stagesAreLinesWithBandsAndPaperSpeeds() {
        CampaignChart chart;
        chart.resize(900, 560);
        chart.setSummary(evo::readCampaignSummaryCsv(kSummary, "fig14.csv"));
        QCOMPARE(chart.stageCount(), 2);
        QCOMPARE(chart.stage(0), QString("2"));
        QCOMPARE(chart.stage(1), QString("4"));
        // per stage: mean, band upper and lower, the paper's speed; and the legend's key
        QCOMPARE(chart.plot()->graphCount(), 2 * 4 + 1);
        QCOMPARE(legendNames(chart.plot()), (QStringList{"stage 2 (10 seeds)", "stage 4 (3 seeds)",
                                                         "paper's speed (dashed)"}));
        QCOMPARE(chart.title(), QString("Fig. 14: mean best fitness over seeds"));
        QCOMPARE(chart.plot()->xAxis->label(), QString("new evaluations"));
        QCOMPARE(chart.plot()->yAxis->label(), QString("best fitness (m/s)"));

        // the band at x = 100 of stage 2: mean ± sd, filled between, in the line's colour
        QCPGraph* upper = chart.bandUpper(0);
        QCPGraph* lower = chart.bandLower(0);
        QCOMPARE(upper->dataCount(), 3);
        QCOMPARE(upper->data()->at(1)->key, 100.0);
        QCOMPARE(upper->data()->at(1)->value, 0.036);
        QCOMPARE(lower->data()->at(1)->value, 0.024);
        QCOMPARE(chart.meanGraph(0)->data()->at(1)->value, 0.03);
        QCOMPARE(upper->channelFillGraph(), lower);
        QCOMPARE(upper->brush().color().rgb(), chart.meanGraph(0)->pen().color().rgb());
        QVERIFY(upper->brush().color().alpha() < 100); // translucent
        QVERIFY(chart.meanGraph(0)->pen().color() != chart.meanGraph(1)->pen().color());

        // the paper's speeds from the stage presets: stage 2 0.073, stage 4 0.093 m/s, dashed
        QCOMPARE(chart.paperGraph(0)->data()->at(0)->value, 0.073);
        QCOMPARE(chart.paperGraph(1)->data()->at(0)->value, 0.093);
        QCOMPARE(chart.paperGraph(1)->pen().style(), Qt::DashLine);
        chart.setShowPaperSpeeds(false);
        QCOMPARE(chart.plot()->graphCount(), 2 * 3 + 1);
        QVERIFY(!chart.paperGraph(0));
        QCOMPARE(legendNames(chart.plot()).size(), 2);

        // by iteration: the x axis says so
        evo::CampaignSummary byIteration = chart.summary();
        byIteration.axis = evo::HistoryAxis::Iterations;
        chart.setSummary(byIteration);
        QCOMPARE(chart.plot()->xAxis->label(), QString("iteration"));
        chart.setSummary({});
        QCOMPARE(chart.stageCount(), 0);
    }

    void exportsAPngOfTheAskedSize() {
        QVERIFY(dir_.isValid());
        CampaignChart chart;
        chart.setSummary(evo::readCampaignSummaryCsv(kSummary, "fig14.csv"));
        const QString png = dir_.filePath("fig14.png");
        QVERIFY2(chart.exportPng(png, 1200, 700), qPrintable(chart.exporter()->lastError()));
        QVERIFY(QFileInfo(png).size() > 0);
        const QImage image(png);
        QCOMPARE(image.size(), QSize(1200, 700));
        const QString csv = dir_.filePath("fig14-data.csv");
        QVERIFY(chart.exportCsv(csv));
        QFile f(csv);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = f.readAll().trimmed().split('\n');
        QCOMPARE(lines.size(), 6);
        QVERIFY2(lines[1].startsWith("\"2\",50,10,0.01"), lines[1].constData());
        QCOMPARE(chart.exporter()->baseName(), QString("fig14"));
    }
};

QTEST_MAIN(TestCampaignChart)
#include "test_campaign_chart.moc"
