// Every chart's export (widgets/common/plot_export.h): each chart to PNG, SVG, PDF and CSV
// (files non-empty, SVG parses as XML, CSV has its header and quoted labels), a folder that
// cannot be written shows a message, the context menu offers the four formats, and the error
// heat map is a QCustomPlot colour map (golden image, click selects a cell, zoom).
#include "common/resources.h"
#include "ident/compare.h"
#include "ident/dataset.h"
#include "sim/model.h"
#include "widget_test_util.h"
#include "widgets/common/plot_export.h"
#include "widgets/evolution/fitness_chart.h"
#include "widgets/reality_gap/channel_chart.h"
#include "widgets/reality_gap/error_heat_map.h"
#include "widgets/reality_gap/identification_view.h"
#include "widgets/robot_link/joint_trace_chart.h"
#include "widgets/robot_link/link_status_view.h"

#include <qcustomplot.h>

#include <QMenu>
#include <QMessageBox>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QXmlStreamReader>
#include <QtTest>

#include <memory>

using namespace gs;
using namespace gs::widgets;

namespace {

/// The bundled example data set, compared on two stand experiments (a few seconds).
struct Comparison {
    ident::Dataset data;
    ident::ComparisonResult result;
};
const Comparison& comparison() {
    static const Comparison c = [] {
        Comparison out;
        out.data = ident::loadDataset(resourcePath("examples/backlash-example"));
        ident::CompareOptions options;
        options.only = {"exp1", "exp2"};
        out.result = ident::compareModel(sim::defaultModel(), out.data, options);
        return out;
    }();
    return c;
}

QByteArray readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QString svgProblem(const QByteArray& svg) {
    QXmlStreamReader xml(svg);
    bool sawSvg = false;
    while (!xml.atEnd()) {
        xml.readNext();
        if (xml.isStartElement() && xml.name() == QLatin1String("svg"))
            sawSvg = true;
    }
    if (xml.hasError())
        return xml.errorString();
    return sawSvg ? QString() : QString("no <svg> element");
}

} // namespace

class TestPlotExport : public QObject {
    Q_OBJECT

    /// Every chart of the studio with data in it, by name; owned by the test.
    std::vector<std::pair<QString, std::unique_ptr<QWidget>>> charts_;
    QTemporaryDir dir_;

    static QCustomPlot* plotOf(QWidget* w) {
        if (auto* p = qobject_cast<QCustomPlot*>(w))
            return p;
        return w->findChild<QCustomPlot*>();
    }

private slots:
    void initTestCase() {
        QVERIFY(dir_.isValid());
        auto fitness = std::make_unique<FitnessChart>();
        const int run = fitness->addRun("stage 6, seed \"1\"");
        std::vector<evo::HistoryPoint> h;
        for (int it = 0; it <= 80; it += 8)
            h.push_back({it, it * 2 + 20, 0.001 * it, 0.0005 * it, 20 + it / 8, 0.001 * it});
        fitness->appendPoints(run, h);
        fitness->setMaxPopulation(30);
        charts_.emplace_back("fitness and population", std::move(fitness));

        const Comparison& c = comparison();
        QVERIFY(!c.result.replays.empty());
        auto channel = std::make_unique<ChannelChart>();
        channel->show(c.data, &c.result, "exp1");
        QVERIFY(!channel->channels().isEmpty());
        charts_.emplace_back("measured vs simulated and residual", std::move(channel));

        auto heat = std::make_unique<ErrorHeatMap>();
        heat->setResult(&c.result);
        QCOMPARE(heat->rows(), 2);
        charts_.emplace_back("error heat map", std::move(heat));

        auto ident = std::make_unique<IdentificationView>();
        ident->start("fit");
        for (int i = 0; i < 20; ++i)
            ident->addErrorPoint(i * 10, 2.0 / (1 + i));
        charts_.emplace_back("identification progress", std::move(ident));

        auto trace = std::make_unique<JointTraceChart>();
        robot::JointArray refs{}, measured{};
        for (int i = 0; i < 50; ++i) {
            for (int j = 0; j < robot::kJoints; ++j) {
                refs[j] = i < 25 ? 0 : 20;
                measured[j] = refs[j] * (1 - std::exp(-0.2 * (i % 25)));
            }
            trace->append(0.02 * i, refs, measured);
        }
        trace->refresh();
        charts_.emplace_back("joint trace", std::move(trace));

        auto link = std::make_unique<LinkStatusView>();
        link::LinkStatistics stats;
        link::RunningStats latency;
        for (int i = 0; i < 5; ++i) {
            stats.rtt_ms.add(2.0 + i);
            stats.feedbackRate_hz = 50 + i;
            link->showStatistics(stats, latency);
        }
        charts_.emplace_back("link statistics", std::move(link));

        for (auto& [name, w] : charts_) {
            w->resize(700, 450);
            w->show();
            QVERIFY(QTest::qWaitForWindowExposed(w.get()));
        }
    }

    void everyChartHasTheExportMenu() {
        for (auto& [name, w] : charts_) {
            QCustomPlot* plot = plotOf(w.get());
            QVERIFY2(plot, qPrintable(name));
            auto* exporter = plot->findChild<PlotExporter*>("plotExporter");
            QVERIFY2(exporter, qPrintable(name + ": no export menu"));
            QCOMPARE(plot->contextMenuPolicy(), Qt::CustomContextMenu);
            std::unique_ptr<QMenu> menu(exporter->buildMenu(plot));
            for (const char* action : {"exportPNG", "exportSVG", "exportPDF", "exportCSV"})
                QVERIFY2(menu->findChild<QAction*>(action), qPrintable(name + ": " + action));
        }
    }

    void everyChartExportsToEveryFormat() {
        int n = 0;
        for (auto& [name, w] : charts_) {
            auto* exporter = plotOf(w.get())->findChild<PlotExporter*>("plotExporter");
            const QString stem = dir_.filePath(QString("chart%1").arg(n++));
            for (PlotFormat f :
                 {PlotFormat::Png, PlotFormat::Svg, PlotFormat::Pdf, PlotFormat::Csv}) {
                const QString path = stem + "." + formatSuffix(f);
                QVERIFY2(exporter->exportTo(f, path),
                         qPrintable(name + ": " + exporter->lastError()));
                const QByteArray bytes = readAll(path);
                QVERIFY2(bytes.size() > 100, qPrintable(name + " " + path));
                if (f == PlotFormat::Png)
                    QVERIFY2(bytes.startsWith("\x89PNG\r\n\x1a\n"), qPrintable(name));
                if (f == PlotFormat::Pdf)
                    QVERIFY2(bytes.startsWith("%PDF-"), qPrintable(name));
                if (f == PlotFormat::Svg) {
                    const QString why = svgProblem(bytes);
                    QVERIFY2(why.isEmpty(), qPrintable(name + ": " + why));
                }
                if (f == PlotFormat::Csv) {
                    const QList<QByteArray> lines = bytes.split('\n');
                    QVERIFY2(lines.size() > 3, qPrintable(name));
                    // The header: every name quoted; the rows: labels quoted.
                    QVERIFY2(lines[0].startsWith("\""), lines[0].constData());
                    QVERIFY2(lines[1].contains("\""), lines[1].constData());
                }
            }
            // No temporary file left beside the exports.
            QVERIFY(QDir(dir_.path()).entryList({".*"}, QDir::Hidden | QDir::Files).isEmpty());
        }
    }

    void csvQuotesLabelsAsRfc4180() {
        auto* fitness = static_cast<FitnessChart*>(charts_.front().second.get());
        const QString path = dir_.filePath("fitness.csv");
        QVERIFY(fitness->exportCsv(path));
        const QList<QByteArray> lines = readAll(path).split('\n');
        QCOMPARE(lines[0].trimmed(), QByteArray("\"run\",\"label\",\"iteration\",\"evaluations\","
                                                "\"best_fitness\",\"mean_fitness\",\"population\","
                                                "\"best_speed_mps\""));
        // The label holds a comma and quotes: quoted, quotes doubled.
        QVERIFY2(lines[1].startsWith("0,\"stage 6, seed \"\"1\"\"\",0,20,"), lines[1].constData());
        QCOMPARE(csvQuoted("a\"b"), QString("\"a\"\"b\""));
    }

    void exportIntoAFolderThatCannotBeWrittenShowsAMessage() {
        // Tests run as root, so a chmod-ed folder is writable: write under a regular file.
        const QString file = dir_.filePath("plain-file");
        QFile f(file);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("x");
        f.close();
        for (auto& [name, w] : charts_) {
            auto* exporter = plotOf(w.get())->findChild<PlotExporter*>("plotExporter");
            for (PlotFormat fmt :
                 {PlotFormat::Png, PlotFormat::Svg, PlotFormat::Pdf, PlotFormat::Csv}) {
                const QString path = file + "/x." + formatSuffix(fmt);
                QVERIFY(!exporter->exportTo(fmt, path));
                QVERIFY2(exporter->lastError().contains(path), qPrintable(exporter->lastError()));
                auto* box = w->window()->findChild<QMessageBox*>("exportError");
                QVERIFY2(box, qPrintable(name + ": no message shown"));
                QVERIFY(box->isVisible());
                QVERIFY2(box->text().contains("plain-file"), qPrintable(box->text()));
                box->close();
                QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
            }
        }
        QVERIFY(!QFileInfo::exists(file + "/x.png"));
    }

    void heatMapIsAColourMapThatZoomsAndClicks() {
        ErrorHeatMap heat;
        heat.setResult(&comparison().result);
        heat.resize(560, 360);
        heat.show();
        QVERIFY(QTest::qWaitForWindowExposed(&heat));
        heat.plot()->replot();
        QCPColorMap* map = heat.colorMap();
        QCOMPARE(map->data()->keySize(), heat.columns());
        QCOMPARE(map->data()->valueSize(), heat.rows());
        for (int i = 0; i < heat.rows(); ++i)
            for (int j = 0; j < heat.columns(); ++j) {
                const double v = heat.value(i, j);
                const double cell = map->data()->cell(j, i);
                QVERIFY(std::isnan(v) ? std::isnan(cell) : cell == v);
            }
        std::string why;
        QVERIFY2(test::matchesGolden(heat.grab().toImage(), "error_heat_map", &why), why.c_str());

        // A click on a cell names its experiment and channel.
        QSignalSpy clicked(&heat, &ErrorHeatMap::cellClicked);
        const QPoint centre = heat.cellCentre(1, 0);
        QTest::mouseClick(heat.plot(), Qt::LeftButton, Qt::NoModifier, centre);
        QCOMPARE(clicked.count(), 1);
        QCOMPARE(clicked.front().at(0).toString(), QString("exp2"));
        const std::string channel = clicked.front().at(1).toString().toStdString();
        bool known = false;
        for (const ident::ChannelError& e : comparison().result.experiments[1].channels)
            known = known || e.channel == channel;
        QVERIFY2(known, channel.c_str());
        // The wheel zooms like every other chart.
        const QCPRange before = heat.plot()->xAxis->range();
        QWheelEvent wheel(QPointF(centre), heat.plot()->mapToGlobal(QPointF(centre)), QPoint(),
                          QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(heat.plot(), &wheel);
        QVERIFY(heat.plot()->xAxis->range().size() < before.size());
    }
};

QTEST_MAIN(TestPlotExport)
#include "test_plot_export.moc"
