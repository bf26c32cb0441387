#include "widgets/reality_gap/reality_gap_panel.h"

#include "common/units.h"
#include "sim/parameters.h"
#include "widgets/reality_gap/bench_loop_view.h"
#include "widgets/reality_gap/bench_replay_view.h"
#include "widgets/reality_gap/channel_chart.h"
#include "widgets/reality_gap/diagnosis_view.h"
#include "widgets/reality_gap/error_heat_map.h"
#include "widgets/reality_gap/experiment_replay_view.h"
#include "widgets/reality_gap/experiment_table.h"
#include "widgets/reality_gap/identification_view.h"

#include <QCheckBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QScrollArea>
#include <QSplitter>
#include <QStackedWidget>
#include <QTabWidget>
#include <QThread>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <utility>

namespace gs::widgets {

namespace {

/// A bench comparison in the workbench's comparison value: per experiment the mean absolute
/// angle error [rad] as its error, the angle q1_1 as its one channel and the simulated angle
/// as its replay, so that the table, the heat map and the measured-vs-simulated chart show it.
ident::ComparisonResult benchAsComparison(const ident::Dataset& data,
                                          const ident::BenchComparison& b) {
    ident::ComparisonResult c;
    c.totalError = b.angleMae_rad;
    double heldOut = 0;
    int held = 0;
    for (const ident::BenchExperimentError& x : b.experiments) {
        const ident::Experiment* e = data.find(x.id);
        ident::ExperimentScore s;
        s.id = x.id;
        s.weight = e ? e->weight : 1.0;
        s.error = x.angleMae_rad;
        s.weighted = s.weight * x.angleMae_rad;
        s.rmsDistance = x.angleMae_rad / 1000.0; // the table's third figure: mrad
        s.blewUp = x.blewUp;
        double span = 0; // of the measured angle: the heat map shows the error relative to it
        if (e && e->table.has("q1_1")) {
            const std::vector<double>& q = e->table.column("q1_1");
            const auto [lo, hi] = std::minmax_element(q.begin(), q.end());
            span = *hi - *lo;
        }
        // the channel's figure is the mean absolute error (deg), the bench's measure
        s.channels.push_back({"q1_1", x.angleMae_rad / kRadPerDeg, x.angleMax_rad / kRadPerDeg,
                              span, static_cast<int>(x.samples), true});
        c.experiments.push_back(s);
        if (s.weight == 0) {
            heldOut += x.angleMae_rad;
            ++held;
        }
    }
    c.heldOutError = held > 0 ? heldOut / held : 0.0;
    for (const ident::BenchReplay& r : b.replays) {
        ident::ExperimentReplay replay;
        replay.id = r.id;
        replay.t_s = r.t_s;
        replay.simulated["q1_1"] = r.simulated_deg;
        replay.blewUp = r.blewUp;
        c.replays.push_back(std::move(replay));
    }
    c.wall_s = b.wall_s;
    return c;
}

} // namespace

RealityGapPanel::RealityGapPanel(QWidget* parent)
    : QWidget(parent), runner_(new RealityGapRunner(this)), model_(sim::defaultModel()),
      benchModel_(sim::loadDefaultBenchModel()) {
    runner_->setThreads(std::max(1, QThread::idealThreadCount()));
    table_ = new ExperimentTable(this);
    chart_ = new ChannelChart(this);
    heat_ = new ErrorHeatMap;
    diagnosis_ = new DiagnosisView(this);
    identification_ = new IdentificationView(this);
    replay3d_ = new ExperimentReplayView(defaultViewBackend(), this);
    benchReplay_ = new BenchReplayView(defaultViewBackend(), this);
    benchLoop_ = new BenchLoopView(this);
    replayStack_ = new QStackedWidget(this);
    replayStack_->addWidget(replay3d_);
    replayStack_->addWidget(benchReplay_);
    diagnosisStack_ = new QStackedWidget(this);
    diagnosisStack_->addWidget(diagnosis_);
    diagnosisStack_->addWidget(benchLoop_);
    auto* left = new QSplitter(Qt::Vertical, this);
    left->addWidget(table_);
    left->addWidget(heat_); // a QCustomPlot colour map: zooms and pans itself
    tabs_ = new QTabWidget(this);
    tabs_->addTab(chart_, tr("Measured vs simulated"));
    tabs_->addTab(diagnosisStack_, tr("Diagnosis"));
    tabs_->addTab(identification_, tr("Identification"));
    tabs_->addTab(replayStack_, tr("3D replay"));
    auto* split = new QSplitter(Qt::Horizontal, this);
    split->addWidget(left);
    split->addWidget(tabs_);
    split->setStretchFactor(1, 2);
    split->setSizes({560, 900});
    left->setSizes({260, 240});
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(makeToolbar());
    layout->addWidget(split, 1);

    connect(table_, &ExperimentTable::experimentSelected, this, [this](const QString& id) {
        if (data_)
            chart_->show(*data_, comparison_.get(), id, chart_->channel());
        showReplay(id);
    });
    connect(heat_, &ErrorHeatMap::cellClicked, this, [this](const QString& e, const QString& c) {
        table_->selectExperiment(e);
        if (data_)
            chart_->show(*data_, comparison_.get(), e, c);
        showReplay(e);
        tabs_->setCurrentWidget(chart_);
    });
    connect(diagnosis_, &DiagnosisView::addEffect, this, &RealityGapPanel::addEffect);
    connect(runner_, &RealityGapRunner::compared, this,
            [this](std::shared_ptr<const ident::ComparisonResult> c) {
                if (pending_)
                    keepOrAdopt(std::move(c));
                else
                    showComparison(std::move(c));
            });
    connect(runner_, &RealityGapRunner::diagnosed, this,
            [this](std::shared_ptr<const ident::DiagnoseResult> r) {
                diagnosis_->setResult(r);
                tabs_->setCurrentWidget(diagnosisStack_);
                status_->setText(tr("Diagnosis: %1").arg(QString::fromStdString(r->verdict)));
                for (const std::string& w : r->warnings)
                    emit message(QString::fromStdString(w));
            });
    connect(runner_, &RealityGapRunner::loopDiagnosed, this, &RealityGapPanel::showLoop);
    connect(runner_, &RealityGapRunner::benchCompared, this, &RealityGapPanel::showBenchComparison);
    connect(runner_, &RealityGapRunner::benchDiagnosed, this, &RealityGapPanel::showBenchLoop);
    connect(runner_, &RealityGapRunner::errorPoint, identification_,
            &IdentificationView::addErrorPoint);
    connect(runner_, &RealityGapRunner::identified, this,
            [this](std::shared_ptr<const ident::IdentifyResult> r) {
                identification_->setResult(r);
                for (const std::string& w : r->warnings)
                    emit message(QString::fromStdString(w));
                if (r->cancelled)
                    return;
                // Compared with the whole data set before it replaces the model in use: the
                // headline's "after" is the same total as its "before". The runner delivers
                // a result once it is free, so the compare starts here.
                pending_ = r;
                if (!runner_->compare(pending_->model, data_))
                    pending_.reset();
            });
    connect(runner_, &RealityGapRunner::progress, this, [this](const QString& s, double f) {
        progress_->setValue(int(f * 1000));
        status_->setText(s);
    });
    connect(runner_, &RealityGapRunner::failed, this, [this](const QString& m) {
        status_->setText(tr("Failed: %1").arg(m));
        emit message(m);
    });
    connect(runner_, &RealityGapRunner::busyChanged, this, [this](bool busy) {
        for (QToolButton* b : {compare_, diagnose_, identify_})
            b->setEnabled(!busy && data_);
        identify_->setEnabled(!busy && data_ && !bench_);
        cancel_->setEnabled(busy);
        progress_->setVisible(busy);
    });
}

QWidget* RealityGapPanel::makeToolbar() {
    auto* bar = new QWidget(this);
    auto* row = new QHBoxLayout(bar);
    row->setContentsMargins(6, 2, 6, 2);
    auto button = [bar, row](const QString& text, const QString& tip) {
        auto* b = new QToolButton(bar);
        b->setText(text);
        b->setToolTip(tip);
        b->setAutoRaise(true);
        row->addWidget(b);
        return b;
    };
    QToolButton* open =
        button(tr("Open data set\u2026"), tr("A measurement folder (dataset.json)"));
    compare_ = button(tr("Compare"), tr("Replay every experiment in the model and score it"));
    diagnose_ = button(tr("Diagnose"), tr("Rank the effects the model may be missing"));
    allChannels_ = new QCheckBox(tr("Every channel"), bar);
    allChannels_->setToolTip(
        tr("Diagnose: fit and judge the floor effects (payload, floor, friction, weak servo) on "
           "every measured channel in units of the sensor noise, not only on the scored ones"));
    allChannels_->setChecked(true);
    row->addWidget(allChannels_);
    untilNone_ = new QCheckBox(tr("Until none"), bar);
    untilNone_->setToolTip(
        tr("Diagnose: add the winner, identify again and diagnose again until no effect lowers "
           "the held-out error significantly; the final model replaces the one in use "
           "(gaitstudio-cli diagnose --loop)"));
    row->addWidget(untilNone_);
    identify_ = button(tr("Identify"), tr("Fit the model's free parameters to the data set"));
    cancel_ = button(tr("Cancel"), tr("Stop the running job"));
    title_ = new QLabel(tr("No data set"), bar);
    status_ = new QLabel(bar);
    status_->setObjectName("realityStatus");
    progress_ = new QProgressBar(bar);
    progress_->setRange(0, 1000);
    progress_->setMaximumWidth(160);
    progress_->setVisible(false);
    row->addWidget(title_, 1);
    row->addWidget(status_);
    row->addWidget(progress_);
    for (QToolButton* b : {compare_, diagnose_, identify_, cancel_})
        b->setEnabled(false);
    connect(open, &QToolButton::clicked, this, [this] {
        const QString dir = QFileDialog::getExistingDirectory(this, tr("Open data set"));
        QString error;
        if (!dir.isEmpty() && !openDataset(dir, &error))
            QMessageBox::warning(this, tr("Cannot open data set"), error);
    });
    connect(compare_, &QToolButton::clicked, this, &RealityGapPanel::compare);
    connect(diagnose_, &QToolButton::clicked, this, &RealityGapPanel::diagnose);
    connect(identify_, &QToolButton::clicked, this, &RealityGapPanel::identify);
    connect(cancel_, &QToolButton::clicked, runner_, &RealityGapRunner::cancel);
    return bar;
}

void RealityGapPanel::setModel(const sim::SimModel& model) {
    model_ = model;
}

bool RealityGapPanel::openDataset(const QString& path, QString* error, bool compareNow) {
    try {
        data_ = std::make_shared<const ident::Dataset>(ident::loadDataset(path.toStdString()));
    } catch (const std::exception& e) {
        if (error)
            *error = QString::fromStdString(e.what());
        emit message(tr("Cannot open data set: %1").arg(e.what()));
        return false;
    }
    path_ = QFileInfo(path).absoluteFilePath();
    comparison_.reset();
    benchComparison_.reset();
    bench_ = ident::isBenchDataset(*data_);
    showKind();
    if (bench_) // the pendulum in front: a bench data set is not Ragno
        tabs_->setCurrentWidget(replayStack_);
    title_->setText(tr("<b>%1</b> \u2014 %2 experiments")
                        .arg(QFileInfo(QString::fromStdString(data_->folder)).fileName())
                        .arg(data_->experiments.size()));
    title_->setToolTip(QString::fromStdString(data_->description));
    table_->setData(*data_, nullptr);
    heat_->setResult(nullptr);
    replay3d_->clear();
    benchReplay_->clear();
    benchLoop_->setResult(nullptr);
    for (const std::string& w : data_->warnings)
        emit message(QString::fromStdString(w));
    for (QToolButton* b : {compare_, diagnose_, identify_})
        b->setEnabled(!runner_->isBusy());
    identify_->setEnabled(!runner_->isBusy() && !bench_);
    emit datasetOpened(path_);
    if (compareNow)
        compare();
    return true;
}

void RealityGapPanel::compare() {
    if (!data_)
        return;
    if (bench_ ? runner_->compareBench(benchModel_, data_) : runner_->compare(model_, data_))
        status_->setText(tr("Comparing\u2026"));
}

void RealityGapPanel::diagnose() {
    if (!data_)
        return;
    if (bench_) {
        if (runner_->diagnoseBench(benchModel_, data_)) {
            status_->setText(tr("Diagnosing the bench (the loop takes minutes)\u2026"));
            benchLoop_->setStatus(tr("Running the diagnosis loop on %1 experiments\u2026")
                                      .arg(data_->experiments.size()));
            tabs_->setCurrentWidget(diagnosisStack_);
        }
        return;
    }
    if (untilNone_->isChecked()) {
        if (runner_->diagnoseLoop(model_, data_, allChannels_->isChecked(), loopCandidates_))
            status_->setText(tr("Diagnosing until none (minutes per step)\u2026"));
        return;
    }
    if (runner_->diagnose(model_, data_, allChannels_->isChecked()))
        status_->setText(tr("Diagnosing\u2026"));
}

void RealityGapPanel::showLoop(std::shared_ptr<const ident::DiagnoseLoopResult> result) {
    QStringList steps;
    for (const ident::DiagnoseLoopStep& s : result->steps)
        steps << QString::fromStdString(s.added + (s.joint.empty() ? "" : " on " + s.joint));
    const QString summary = steps.isEmpty() ? tr("no step") : steps.join(QString(" \u2192 "));
    if (!result->steps.empty()) {
        // the last diagnosis's ranking, shared with the loop's result
        diagnosis_->setResult(
            std::shared_ptr<const ident::DiagnoseResult>(result, &result->steps.back().diagnosis));
        tabs_->setCurrentWidget(diagnosisStack_);
        for (const ident::DiagnoseLoopStep& s : result->steps)
            for (const std::string& w : s.diagnosis.warnings)
                emit message(QString::fromStdString(w));
    }
    emit message(tr("Diagnosis loop: %1 (%2 s)").arg(summary).arg(result->wall_s, 0, 'f', 0));
    if (result->cancelled || result->named.empty() || !result->endedAtNone) {
        status_->setText(
            result->cancelled
                ? tr("Diagnosis loop cancelled after %1; the model in use stays").arg(summary)
                : tr("Diagnosis loop: %1; the model in use stays").arg(summary));
        return;
    }
    model_ = result->model;
    model_.name = "diagnosed from " +
                  QFileInfo(QString::fromStdString(data_->folder)).fileName().toStdString();
    status_->setText(tr("Diagnosis loop: %1; final model in use").arg(summary));
    emit modelDiagnosed(model_, summary);
    runner_->compare(model_, data_); // the lists and charts follow the new model
}

void RealityGapPanel::addEffect(const ident::CandidateResult& candidate) {
    if (!data_ || runner_->isBusy())
        return;
    sim::SimModel start = candidate.model;
    sim::setEffectEnabled(start, candidate.effect, true);
    ident::IdentifyOptions options = identifyOptions_;
    options.maxEvaluations = std::min(options.maxEvaluations, 40);
    identification_->start(tr("Adding <b>%1</b> and identifying again\u2026")
                               .arg(QString::fromStdString(candidate.effect)),
                           errorInUse());
    tabs_->setCurrentWidget(identification_);
    runner_->identify(start, data_, options);
}

void RealityGapPanel::identify() {
    if (!data_ || runner_->isBusy())
        return;
    identification_->start(tr("Identifying the model's free parameters\u2026"), errorInUse());
    tabs_->setCurrentWidget(identification_);
    runner_->identify(model_, data_, identifyOptions_);
}

double RealityGapPanel::errorInUse() const {
    return comparison_ && !comparison_->cancelled ? comparison_->totalError : std::nan("");
}

void RealityGapPanel::keepOrAdopt(std::shared_ptr<const ident::ComparisonResult> c) {
    const std::shared_ptr<const ident::IdentifyResult> r = std::exchange(pending_, {});
    const double before = errorInUse();
    const bool better =
        std::isfinite(before) ? c->totalError <= before : r->errorAfter <= r->errorBefore;
    if (c->cancelled || !better) {
        identification_->setKeptError(before, false);
        status_->setText(tr("The identified model is not better (total error %1); the model in "
                            "use stays")
                             .arg(c->totalError, 0, 'g', 4));
        return;
    }
    model_ = r->model;
    model_.name = "identified from " +
                  QFileInfo(QString::fromStdString(data_->folder)).fileName().toStdString();
    identification_->setKeptError(c->totalError, true);
    emit modelIdentified(model_, r);
    showComparison(std::move(c)); // the lists and charts follow the new model
}

void RealityGapPanel::showComparison(std::shared_ptr<const ident::ComparisonResult> result) {
    comparison_ = std::move(result);
    table_->setData(*data_, comparison_.get());
    heat_->setResult(comparison_.get());
    heat_->adjustSize();
    status_->setText(tr("Total error %1 (held out %2)%3")
                         .arg(comparison_->totalError, 0, 'g', 4)
                         .arg(comparison_->heldOutError, 0, 'g', 4)
                         .arg(comparison_->cancelled ? tr(", cancelled") : QString()));
    for (const std::string& w : comparison_->warnings)
        emit message(QString::fromStdString(w));
    if (table_->rowCount() > 0 && table_->currentRow() < 0)
        table_->selectRow(0);
    else if (table_->currentRow() >= 0) {
        const QString id = table_->experimentAt(table_->currentRow());
        chart_->show(*data_, comparison_.get(), id, chart_->channel());
        showReplay(id);
    }
}

void RealityGapPanel::showReplay(const QString& experimentId) {
    const ident::Experiment* e = data_ ? data_->find(experimentId.toStdString()) : nullptr;
    if (!e) {
        replay3d_->clear();
        return;
    }
    const ident::ExperimentReplay* replay = nullptr;
    if (comparison_) {
        for (const ident::ExperimentReplay& r : comparison_->replays) {
            if (r.id == e->id)
                replay = &r;
        }
    }
    if (bench_) {
        const ident::BenchReplay* benchReplay = nullptr;
        if (benchComparison_)
            for (const ident::BenchReplay& r : benchComparison_->replays)
                if (r.id == e->id)
                    benchReplay = &r;
        benchReplay_->setExperiment(*e, benchReplay);
        return;
    }
    replay3d_->setExperiment(model_.robot, *e, replay);
}

void RealityGapPanel::showKind() {
    replayStack_->setCurrentWidget(bench_ ? static_cast<QWidget*>(benchReplay_) : replay3d_);
    diagnosisStack_->setCurrentWidget(bench_ ? static_cast<QWidget*>(benchLoop_) : diagnosis_);
    allChannels_->setVisible(!bench_);
    untilNone_->setVisible(!bench_); // on bench data Diagnose always runs the loop
    identify_->setToolTip(bench_ ? tr("Bench data: gaitstudio-cli identify DATASET fits the bench "
                                      "model; here Diagnose runs the whole loop")
                                 : tr("Fit the model's free parameters to the data set"));
}

void RealityGapPanel::showBenchComparison(std::shared_ptr<const ident::BenchComparison> result) {
    benchComparison_ = std::move(result);
    auto c =
        std::make_shared<ident::ComparisonResult>(benchAsComparison(*data_, *benchComparison_));
    showComparison(c);
    status_->setText(tr("Mean absolute angle error %1 rad (%2, %3)")
                         .arg(benchComparison_->angleMae_rad, 0, 'f', 4)
                         .arg(QString::fromStdString(benchModel_.name),
                              QString::fromStdString(benchComparison_->effects)));
}

void RealityGapPanel::showBenchLoop(std::shared_ptr<const ident::BenchDiagnoseResult> result) {
    benchLoop_->setResult(result);
    tabs_->setCurrentWidget(diagnosisStack_);
    if (result->cancelled) { // the model in use stays; the steps completed are shown
        status_->setText(
            tr("Diagnosis loop cancelled after %1 steps; the model in use is unchanged")
                .arg(result->steps.size()));
        return;
    }
    // the loop's final model is the one in use: the charts and the pendulum follow it
    benchModel_ = result->model;
    benchModel_.name = "diagnosed from " +
                       QFileInfo(QString::fromStdString(data_->folder)).fileName().toStdString();
    status_->setText(tr("Diagnosis loop: %1 steps, final model in use").arg(result->steps.size()));
    if (runner_->compareBench(benchModel_, data_))
        tabs_->setCurrentWidget(diagnosisStack_);
}

} // namespace gs::widgets
