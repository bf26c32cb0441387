#include "widgets/evolution/fitness_chart.h"
#include "evo/seed_stats.h"
#include "widgets/common/chart_style.h"
#include "widgets/common/font_util.h"

#include <qcustomplot.h>

#include <QElapsedTimer>
#include <QMenu>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace gs::widgets {

MeanBand meanOverRuns(const std::vector<std::vector<evo::HistoryPoint>>& runs, int samples) {
    MeanBand band;
    int64_t last = 0;
    std::vector<const std::vector<evo::HistoryPoint>*> histories;
    for (const auto& r : runs) {
        histories.push_back(&r);
        if (!r.empty())
            last = std::max(last, r.back().iteration);
    }
    if (runs.empty() || last <= 0 || samples < 2)
        return band;
    for (int s = 0; s < samples; ++s) {
        const double x = double(last) * s / (samples - 1);
        const evo::SeedStats st = evo::bestOverSeedsAt(histories, x, evo::HistoryAxis::Iterations);
        if (st.runs == 0)
            continue;
        band.iteration.push_back(x);
        band.mean.push_back(st.mean);
        band.sd.push_back(st.sd);
    }
    return band;
}

FitnessChart::FitnessChart(QWidget* parent)
    : QWidget(parent), plot_(new QCustomPlot(this)), throttle_(new QTimer(this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(plot_);
    plot_->setObjectName("fitnessPlot");
    plot_->setNoAntialiasingOnDrag(true);
    plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    plot_->plotLayout()->clear();

    fitnessRect_ = new QCPAxisRect(plot_);
    populationRect_ = new QCPAxisRect(plot_);
    plot_->plotLayout()->addElement(0, 0, fitnessRect_);
    plot_->plotLayout()->addElement(1, 0, populationRect_);
    plot_->plotLayout()->setRowStretchFactors({3.0, 1.2});
    auto* group = new QCPMarginGroup(plot_);
    fitnessRect_->setMarginGroup(QCP::msLeft | QCP::msRight, group);
    populationRect_->setMarginGroup(QCP::msLeft | QCP::msRight, group);
    for (QCPAxisRect* r : {fitnessRect_, populationRect_}) {
        r->setRangeDrag(Qt::Horizontal | Qt::Vertical);
        r->setRangeZoom(Qt::Horizontal | Qt::Vertical);
        for (QCPAxis* a : r->axes())
            styleAxis(a);
    }
    connect(
        fitnessRect_->axis(QCPAxis::atBottom), qOverload<const QCPRange&>(&QCPAxis::rangeChanged),
        populationRect_->axis(QCPAxis::atBottom), qOverload<const QCPRange&>(&QCPAxis::setRange));
    fitnessRect_->axis(QCPAxis::atLeft)->setLabel(tr("fitness (m/s)"));
    populationRect_->axis(QCPAxis::atLeft)->setLabel(tr("population Cp"));
    populationRect_->axis(QCPAxis::atBottom)->setLabel(tr("iteration"));

    auto* legend = new QCPLegend;
    fitnessRect_->insetLayout()->addElement(legend, Qt::AlignBottom | Qt::AlignRight);
    legend->setLayer("legend");
    legend->setBrush(QColor(255, 255, 255, 220));
    legend->setBorderPen(QPen(QColor(200, 200, 200)));
    QFont lf = font();
    lf = scaledFont(lf, 0.85);
    legend->setFont(lf);
    plot_->legend = legend;

    auto graph = [this](QCPAxisRect* r) {
        return plot_->addGraph(r->axis(QCPAxis::atBottom), r->axis(QCPAxis::atLeft));
    };
    bandUpper_ = graph(fitnessRect_);
    bandLower_ = graph(fitnessRect_);
    bandMean_ = graph(fitnessRect_);
    bandUpper_->setPen(Qt::NoPen);
    bandLower_->setPen(Qt::NoPen);
    bandUpper_->setBrush(QColor(90, 90, 90, 50));
    bandUpper_->setChannelFillGraph(bandLower_);
    bandMean_->setPen(QPen(QColor(20, 20, 20), 2.4));
    bandMean_->setName(tr("mean over seeds \u00b1 1 sd"));
    for (QCPGraph* g : {bandUpper_, bandLower_, bandMean_})
        g->removeFromLegend();
    paperLine_ = graph(fitnessRect_);
    paperLine_->setPen(QPen(QColor(120, 120, 120), 1.4, Qt::DashDotLine));
    paperLine_->setName(tr("paper"));
    paperLine_->removeFromLegend();
    mpLine_ = graph(populationRect_);
    mpLine_->setPen(QPen(QColor(90, 90, 90), 1.4, Qt::DashLine));
    mpLine_->setName(tr("Mp"));
    mpLine_->removeFromLegend();

    fitnessRect_->axis(QCPAxis::atBottom)->setRange(0, 100);
    fitnessRect_->axis(QCPAxis::atLeft)->setRange(-0.2, 0.15);
    populationRect_->axis(QCPAxis::atLeft)->setRange(0, 20);

    emptyHint_ = new QCPItemText(plot_);
    emptyHint_->setClipAxisRect(fitnessRect_);
    emptyHint_->position->setAxisRect(fitnessRect_);
    emptyHint_->position->setType(QCPItemPosition::ptAxisRectRatio);
    emptyHint_->position->setCoords(0.5, 0.45);
    emptyHint_->setText(tr("No evolution runs yet\nEvolution \u25b8 New experiment\u2026"));
    emptyHint_->setColor(QColor(140, 140, 140));
    emptyHint_->setFont(scaledFont(font(), 1.2));

    throttle_->setInterval(100);
    connect(throttle_, &QTimer::timeout, this, [this] {
        if (!dirty_) {
            throttle_->stop();
            return;
        }
        replotNow();
    });
    connect(plot_, &QCustomPlot::mouseWheel, this, [this] { userZoomed_ = true; });
    connect(plot_, &QCustomPlot::mousePress, this, [this] { userZoomed_ = true; });
    connect(plot_, &QCustomPlot::mouseDoubleClick, this, [this] {
        userZoomed_ = false;
        refit();
        plot_->replot();
    });
    setToolTip(tr("Wheel: zoom, drag: pan, double-click: fit all, right-click: export"));
    exporter_ = PlotExporter::install(
        plot_, "fitness", [this] { return table(); },
        [this](QMenu* menu) {
            menu->addAction(tr("Fit all"), this, [this] {
                userZoomed_ = false;
                replotNow();
            });
            QAction* band = menu->addAction(tr("Mean over runs with band"));
            band->setCheckable(true);
            band->setChecked(showBand_);
            connect(band, &QAction::toggled, this, &FitnessChart::setShowMeanBand);
        });
    exporter_->setBeforeExport([this] { replotNow(); });
}

int FitnessChart::addRun(const QString& label) {
    Run run;
    run.label = label;
    const QColor c = seriesColour(int(runs_.size()));
    auto graph = [this](QCPAxisRect* r) {
        return plot_->addGraph(r->axis(QCPAxis::atBottom), r->axis(QCPAxis::atLeft));
    };
    run.best = graph(fitnessRect_);
    run.best->setPen(QPen(c, 2.0));
    run.best->setLineStyle(QCPGraph::lsStepLeft);
    run.best->setName(label);
    run.mean = graph(fitnessRect_);
    run.mean->setPen(QPen(c.lighter(140), 1.2, Qt::DashLine));
    run.mean->removeFromLegend();
    run.population = graph(populationRect_);
    run.population->setPen(QPen(c, 1.4));
    run.population->removeFromLegend();
    runs_.push_back(run);
    scheduleReplot();
    return int(runs_.size()) - 1;
}

void FitnessChart::appendPoints(int index, const std::vector<evo::HistoryPoint>& points) {
    if (index < 0 || index >= int(runs_.size()) || points.empty())
        return;
    Run& run = runs_[index];
    for (const evo::HistoryPoint& p : points) {
        if (!run.points.empty() && p.iteration < run.points.back().iteration)
            continue;
        run.points.push_back(p);
        const double x = double(p.iteration);
        if (std::isfinite(p.bestFitness))
            run.best->addData(x, p.bestFitness);
        if (std::isfinite(p.meanFitness))
            run.mean->addData(x, p.meanFitness);
        run.population->addData(x, p.populationSize);
    }
    scheduleReplot();
}

void FitnessChart::setRunHistory(int index, const std::vector<evo::HistoryPoint>& points) {
    if (index < 0 || index >= int(runs_.size()))
        return;
    Run& run = runs_[index];
    run.points.clear();
    run.best->data()->clear();
    run.mean->data()->clear();
    run.population->data()->clear();
    appendPoints(index, points);
}

void FitnessChart::clear() {
    for (Run& r : runs_)
        for (QCPGraph* g : {r.best, r.mean, r.population})
            plot_->removeGraph(g);
    runs_.clear();
    userZoomed_ = false;
    scheduleReplot();
}

int FitnessChart::pointCount(int run) const {
    return run >= 0 && run < int(runs_.size()) ? int(runs_[run].points.size()) : 0;
}

void FitnessChart::setMaxPopulation(int mp) {
    maxPopulation_ = mp;
    scheduleReplot();
}

void FitnessChart::setPaperSpeed(std::optional<double> speed) {
    paperSpeed_ = speed;
    scheduleReplot();
}

void FitnessChart::setShowMeanBand(bool show) {
    showBand_ = show;
    scheduleReplot();
}

void FitnessChart::scheduleReplot() {
    dirty_ = true;
    if (!throttle_->isActive())
        throttle_->start();
}

void FitnessChart::updateBand() {
    std::vector<std::vector<evo::HistoryPoint>> all;
    for (const Run& r : runs_)
        all.push_back(r.points);
    const bool show = showBand_ && runs_.size() >= 2;
    const MeanBand band = show ? meanOverRuns(all) : MeanBand{};
    QVector<double> x, m, up, lo;
    for (size_t i = 0; i < band.iteration.size(); ++i) {
        x << band.iteration[i];
        m << band.mean[i];
        up << band.mean[i] + band.sd[i];
        lo << band.mean[i] - band.sd[i];
    }
    bandMean_->setData(x, m, true);
    bandUpper_->setData(x, up, true);
    bandLower_->setData(x, lo, true);
    if (show)
        bandMean_->addToLegend();
    else
        bandMean_->removeFromLegend();
}

void FitnessChart::refit() {
    double maxX = 10, minY = 0, maxY = 0.1, maxPop = std::max(10, maxPopulation_);
    bool any = false;
    for (const Run& r : runs_)
        for (const evo::HistoryPoint& p : r.points) {
            maxX = std::max(maxX, double(p.iteration));
            maxPop = std::max(maxPop, double(p.populationSize));
            for (double v : {p.bestFitness, p.meanFitness}) {
                if (!std::isfinite(v))
                    continue;
                minY = any ? std::min(minY, v) : v;
                maxY = any ? std::max(maxY, v) : std::max(v, 0.0);
                any = true;
            }
        }
    if (paperSpeed_)
        maxY = std::max(maxY, *paperSpeed_);
    const double pad = 0.08 * std::max(0.05, maxY - minY);
    fitnessRect_->axis(QCPAxis::atBottom)->setRange(0, maxX * 1.02);
    fitnessRect_->axis(QCPAxis::atLeft)->setRange(minY - pad, maxY + pad);
    populationRect_->axis(QCPAxis::atLeft)->setRange(0, maxPop * 1.1);
}

void FitnessChart::replotNow() {
    QElapsedTimer clock;
    clock.start();
    dirty_ = false;
    updateBand();
    emptyHint_->setVisible(runs_.empty());
    plot_->legend->setVisible(!runs_.empty());
    const double xEnd = std::max(10.0, fitnessRect_->axis(QCPAxis::atBottom)->range().upper);
    double lastX = 10;
    for (const Run& r : runs_)
        if (!r.points.empty())
            lastX = std::max(lastX, double(r.points.back().iteration));
    const double span = std::max(xEnd, lastX) * 2;
    mpLine_->setData({0.0, span}, {double(maxPopulation_), double(maxPopulation_)}, true);
    mpLine_->setVisible(maxPopulation_ > 0);
    if (paperSpeed_)
        paperLine_->setData({0.0, span}, {*paperSpeed_, *paperSpeed_}, true);
    paperLine_->setVisible(paperSpeed_.has_value());
    if (!userZoomed_)
        refit();
    plot_->replot();
    ++replots_;
    longestReplot_ms_ = std::max(longestReplot_ms_, clock.nsecsElapsed() * 1e-6);
}

bool FitnessChart::exportPng(const QString& path, int w, int h) {
    return exporter_->exportTo(PlotFormat::Png, path, QSize(w, h));
}

bool FitnessChart::exportPdf(const QString& path) {
    return exporter_->exportTo(PlotFormat::Pdf, path);
}

bool FitnessChart::exportCsv(const QString& path) {
    return exporter_->exportTo(PlotFormat::Csv, path);
}

CsvTable FitnessChart::table() const {
    CsvTable t;
    t.header = {"run",          "label",        "iteration",  "evaluations",
                "best_fitness", "mean_fitness", "population", "best_speed_mps"};
    t.text = {false, true, false, false, false, false, false, false};
    const auto num = [](double v) { return QString::number(v, 'g', 10); };
    for (size_t i = 0; i < runs_.size(); ++i)
        for (const evo::HistoryPoint& p : runs_[i].points)
            t.rows.push_back({QString::number(i), runs_[i].label, QString::number(p.iteration),
                              QString::number(p.evaluations), num(p.bestFitness),
                              num(p.meanFitness), QString::number(p.populationSize),
                              num(p.bestSpeed_mps)});
    return t;
}

} // namespace gs::widgets
