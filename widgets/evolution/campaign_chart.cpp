#include "widgets/evolution/campaign_chart.h"

#include "evo/stages.h"
#include "widgets/common/chart_style.h"
#include "widgets/common/font_util.h"

#include <qcustomplot.h>

#include <QMenu>
#include <QVBoxLayout>

#include <algorithm>

namespace gs::widgets {

namespace {

std::optional<double> paperSpeed(const std::string& stage) {
    const std::optional<size_t> i = evo::stageIndex(stage);
    return i ? evo::stagePresets()[*i].paperSpeed_mps : std::nullopt;
}

QPen paperPen(const QColor& c) {
    return QPen(c, 1.4, Qt::DashLine);
}

} // namespace

CampaignChart::CampaignChart(QWidget* parent) : QWidget(parent), plot_(new QCustomPlot(this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(plot_);
    plot_->setObjectName("campaignPlot");
    plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    plot_->axisRect()->setRangeDrag(Qt::Horizontal | Qt::Vertical);
    plot_->axisRect()->setRangeZoom(Qt::Horizontal | Qt::Vertical);
    for (QCPAxis* a : plot_->axisRect()->axes())
        styleAxis(a);
    plot_->yAxis->setLabel(tr("best fitness (m/s)"));

    plot_->plotLayout()->insertRow(0);
    QFont titleFont = scaledFont(font(), 1.15);
    titleFont.setBold(true);
    title_ = new QCPTextElement(plot_, tr("Fig. 14: mean best fitness over seeds"), titleFont);
    plot_->plotLayout()->addElement(0, 0, title_);

    plot_->legend->setVisible(true);
    plot_->legend->setBrush(QColor(255, 255, 255, 220));
    plot_->legend->setBorderPen(QPen(QColor(200, 200, 200)));
    plot_->legend->setFont(scaledFont(font(), 0.85));
    plot_->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignBottom | Qt::AlignRight);

    paperKey_ = plot_->addGraph();
    paperKey_->setPen(paperPen(QColor(110, 110, 110)));
    paperKey_->setName(tr("paper's speed (dashed)"));

    emptyHint_ = new QCPItemText(plot_);
    emptyHint_->position->setType(QCPItemPosition::ptAxisRectRatio);
    emptyHint_->position->setCoords(0.5, 0.45);
    emptyHint_->setText(tr("No campaign summary\n(gaitstudio-cli evolve --summary or fig14)"));
    emptyHint_->setColor(QColor(140, 140, 140));
    emptyHint_->setFont(scaledFont(font(), 1.2));

    connect(plot_, &QCustomPlot::mouseDoubleClick, this, [this] {
        refit();
        plot_->replot();
    });
    setToolTip(tr("Wheel: zoom, drag: pan, double-click: fit all, right-click: export"));
    exporter_ = PlotExporter::install(
        plot_, "fig14", [this] { return table(); },
        [this](QMenu* menu) {
            menu->addAction(tr("Fit all"), this, [this] {
                refit();
                plot_->replot();
            });
            QAction* paper = menu->addAction(tr("Paper's speed per stage"));
            paper->setCheckable(true);
            paper->setChecked(showPaper_);
            connect(paper, &QAction::toggled, this, &CampaignChart::setShowPaperSpeeds);
        });
    rebuild();
}

QString CampaignChart::title() const {
    return title_->text();
}

void CampaignChart::setSummary(const evo::CampaignSummary& summary) {
    summary_ = summary;
    rebuild();
}

void CampaignChart::setShowPaperSpeeds(bool show) {
    showPaper_ = show;
    rebuild();
}

void CampaignChart::rebuild() {
    for (const StageGraphs& s : stages_)
        for (QCPGraph* g : {s.mean, s.upper, s.lower, s.paper})
            if (g)
                plot_->removeGraph(g);
    stages_.clear();
    plot_->xAxis->setLabel(summary_.axis == evo::HistoryAxis::Iterations ? tr("iteration")
                                                                         : tr("new evaluations"));
    double lastX = 1;
    for (const evo::SummaryRow& r : summary_.rows)
        lastX = std::max(lastX, double(r.x));
    for (const std::string& stage : summary_.stages()) {
        // the stage's place among the presets: its colour, the same in every chart
        const QColor c =
            seriesColour(int(evo::stageIndex(stage).value_or(evo::stagePresets().size())));
        StageGraphs g;
        g.stage = QString::fromStdString(stage);
        g.upper = plot_->addGraph();
        g.lower = plot_->addGraph();
        g.mean = plot_->addGraph();
        QColor band = c;
        band.setAlpha(45);
        g.upper->setBrush(band);
        g.upper->setChannelFillGraph(g.lower);
        int seeds = 0;
        QVector<double> x, mean, up, lo;
        for (const evo::SummaryRow& r : summary_.rowsOf(stage)) {
            seeds = std::max(seeds, r.runs);
            x << double(r.x);
            mean << r.mean;
            up << r.mean + r.sd;
            lo << r.mean - r.sd;
        }
        g.upper->setData(x, up, true);
        g.lower->setData(x, lo, true);
        g.mean->setData(x, mean, true);
        g.mean->setPen(QPen(c, 2.2));
        g.mean->setName(seeds == 1 ? tr("stage %1 (1 seed)").arg(g.stage)
                                   : tr("stage %1 (%2 seeds)").arg(g.stage).arg(seeds));
        for (QCPGraph* edge : {g.upper, g.lower}) {
            edge->setPen(Qt::NoPen);
            edge->removeFromLegend();
        }
        const std::optional<double> paper = paperSpeed(stage);
        if (showPaper_ && paper) {
            g.paper = plot_->addGraph();
            g.paper->setPen(paperPen(c));
            g.paper->setData({0.0, lastX * 1.05}, {*paper, *paper}, true);
            g.paper->setName(tr("stage %1, paper").arg(g.stage));
            g.paper->removeFromLegend();
        }
        stages_.push_back(g);
    }
    const bool anyPaper = std::any_of(stages_.begin(), stages_.end(),
                                      [](const StageGraphs& s) { return s.paper != nullptr; });
    // the key last in the legend
    paperKey_->removeFromLegend();
    if (anyPaper)
        paperKey_->addToLegend();
    emptyHint_->setVisible(stages_.empty());
    plot_->legend->setVisible(!stages_.empty());
    refit();
    plot_->replot();
}

void CampaignChart::refit() {
    double maxX = 10, minY = 0, maxY = 0.1;
    bool any = false;
    for (const evo::SummaryRow& r : summary_.rows) {
        maxX = std::max(maxX, double(r.x));
        minY = any ? std::min(minY, r.mean - r.sd) : r.mean - r.sd;
        maxY = any ? std::max(maxY, r.mean + r.sd) : std::max(0.0, r.mean + r.sd);
        any = true;
    }
    for (const StageGraphs& s : stages_)
        if (s.paper)
            maxY = std::max(maxY, s.paper->data()->begin()->value);
    const double pad = 0.08 * std::max(0.05, maxY - minY);
    plot_->xAxis->setRange(0, maxX * 1.02);
    plot_->yAxis->setRange(minY - pad, maxY + pad);
}

bool CampaignChart::exportPng(const QString& path, int w, int h) {
    return exporter_->exportTo(PlotFormat::Png, path, QSize(w, h));
}

bool CampaignChart::exportCsv(const QString& path) {
    return exporter_->exportTo(PlotFormat::Csv, path);
}

CsvTable CampaignChart::table() const {
    CsvTable t;
    for (const std::string& name : evo::campaignSummaryHeader(summary_.axis))
        t.header << QString::fromStdString(name);
    t.text = {true, false, false, false, false, false, false, false};
    const auto num = [](double v) { return QString::number(v, 'g', 10); };
    for (const evo::SummaryRow& r : summary_.rows)
        t.rows.push_back({QString::fromStdString(r.stage), QString::number(r.x),
                          QString::number(r.runs), num(r.mean), num(r.sd), num(r.min), num(r.max),
                          num(r.meanSpeed_mps)});
    return t;
}

} // namespace gs::widgets
