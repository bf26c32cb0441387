#include "evolution_dock.h"

#include "evo/stages.h"
#include "project_document.h"
#include "widgets/evolution/cross_engine_text.h"
#include "widgets/evolution/experiment_wizard.h"
#include "widgets/evolution/fitness_chart.h"

#include <QAction>
#include <QHBoxLayout>
#include <QLabel>
#include <QStyle>
#include <QThread>
#include <QToolButton>
#include <QVBoxLayout>

namespace gs::studio {

EvolutionDock::EvolutionDock(ProjectDocument* document, QWidget* parent)
    : QWidget(parent), document_(document), runner_(new widgets::EvolutionRunner(this)),
      chart_(new widgets::FitnessChart(this)), status_(new QLabel(this)),
      crossRow_(new QWidget(this)), crossIcon_(new QLabel(crossRow_)),
      crossLine_(new QLabel(crossRow_)) {
    chart_->setObjectName("projectFitnessChart");
    newExperiment_ = new QAction(tr("New &experiment\u2026"), this);
    newExperiment_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_N));
    newExperiment_->setToolTip(tr("Evolve gaits for a stage of the paper"));
    cancel_ = new QAction(tr("Cancel evolution"), this);
    cancel_->setEnabled(false);
    cancel_->setToolTip(tr("Stop the running experiment at the next batch"));
    auto* bar = new QHBoxLayout;
    bar->setContentsMargins(6, 2, 6, 2);
    for (QAction* a : {newExperiment_, cancel_}) {
        auto* b = new QToolButton(this);
        b->setDefaultAction(a);
        b->setAutoRaise(true);
        bar->addWidget(b);
    }
    bar->addWidget(status_, 1);
    crossIcon_->setObjectName("crossEngineWarning");
    const int icon = style()->pixelMetric(QStyle::PM_SmallIconSize);
    crossIcon_->setPixmap(style()->standardIcon(QStyle::SP_MessageBoxWarning).pixmap(icon, icon));
    crossIcon_->setToolTip(tr("The engines disagree by more than 15 %"));
    crossLine_->setObjectName("crossEngineLine");
    crossLine_->setWordWrap(true);
    crossLine_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto* crossLayout = new QHBoxLayout(crossRow_);
    crossLayout->setContentsMargins(8, 2, 6, 2);
    crossLayout->addWidget(crossIcon_, 0, Qt::AlignTop);
    crossLayout->addWidget(crossLine_, 1);
    crossRow_->hide();
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addLayout(bar);
    layout->addWidget(crossRow_);
    layout->addWidget(chart_, 1);

    connect(newExperiment_, &QAction::triggered, this, &EvolutionDock::openWizard);
    connect(cancel_, &QAction::triggered, runner_, &widgets::EvolutionRunner::cancel);
    connect(runner_, &widgets::EvolutionRunner::runStarted, this, [this](int, const QString& l) {
        chart_->addRun(l);
        cancel_->setEnabled(true);
        status_->setText(tr("running %1").arg(l));
    });
    connect(runner_, &widgets::EvolutionRunner::progress, this,
            [this](int run, const std::vector<evo::HistoryPoint>& points, double) {
                chart_->appendPoints(liveOffset_ + run, points);
            });
    connect(runner_, &widgets::EvolutionRunner::runFinished, this, &EvolutionDock::logCrossEngine);
    connect(runner_, &widgets::EvolutionRunner::finished, this, [this](bool cancelled) {
        cancel_->setEnabled(false);
        showBestCrossEngine();
        recordOutcomes();
        showProjectRuns();
        status_->setText(cancelled ? tr("cancelled; finished runs kept") : tr("finished"));
    });
    connect(document_, &ProjectDocument::projectReplaced, this, [this] {
        crossRow_->hide(); // it spoke of a plan of the previous project
        showProjectRuns();
    });
    showProjectRuns();
}

void EvolutionDock::showProjectRuns() {
    chart_->clear();
    const auto& runs = document_->project().evolution;
    int mp = 0;
    for (const EvolutionRecord& r : runs) {
        const int i = chart_->addRun(QString::fromStdString(r.label));
        chart_->setRunHistory(i, r.history);
        mp = std::max(mp, r.maxPopulation);
    }
    chart_->setMaxPopulation(mp);
    chart_->setShowMeanBand(runs.size() >= 2);
    liveOffset_ = chart_->runCount();
    status_->setText(runs.empty() ? tr("no runs yet")
                                  : tr("%1 runs in the project").arg(runs.size()));
}

widgets::ExperimentWizard* EvolutionDock::openWizard() {
    if (runner_->isRunning())
        return nullptr;
    const Project& p = document_->project();
    widgets::ExperimentPlan plan;
    plan.model = p.model;
    plan.threads = std::max(1, QThread::idealThreadCount() - 1);
    if (!p.gaits.empty())
        plan.seedGaits = {p.gaits[p.currentGait]};
    if (!p.evolution.empty())
        plan.stage = p.evolution.back().stage;
    auto* wizard = new widgets::ExperimentWizard(runner_, plan, window());
    wizard->setAttribute(Qt::WA_DeleteOnClose);
    connect(wizard, &widgets::ExperimentWizard::gaitPicked, this, &EvolutionDock::addPicked);
    liveOffset_ = chart_->runCount();
    wizard->open();
    return wizard;
}

void EvolutionDock::recordOutcomes() {
    const widgets::ExperimentPlan& plan = runner_->plan();
    for (const widgets::RunOutcome& o : runner_->outcomes()) {
        if (!o.error.isEmpty()) {
            emit message(tr("%1 did not run: %2").arg(o.label, o.error));
            continue;
        }
        EvolutionRecord r;
        r.label = o.label.toStdString();
        r.stage = plan.stage;
        r.seed = o.seed;
        r.maxPopulation = plan.maxPopulation;
        r.cycleTime_s = plan.cycleTime_s;
        r.evaluations = o.result.evaluations;
        r.stopReason = evo::stopReasonName(o.result.stopReason);
        r.history = o.result.history;
        r.best = o.result.best;
        r.bestSpeed_mps = o.result.bestFitness.speed_mps;
        r.bestFitness = o.result.bestFitness.fitness;
        r.bestFeasible = o.result.bestFitness.feasible;
        r.engine = o.engine;
        r.crossEngine = o.crossEngine;
        document_->addEvolution(r);
    }
}

void EvolutionDock::logCrossEngine(const widgets::RunOutcome& o) {
    if (!o.error.isEmpty())
        return;
    emit message(widgets::crossEngineSpeeds(o));
    const QString flag = widgets::crossEngineFlag(o);
    if (!flag.isEmpty())
        emit message(tr("warning: %1: %2").arg(o.label, flag));
}

void EvolutionDock::showBestCrossEngine() {
    const widgets::RunOutcome* best = nullptr;
    for (const widgets::RunOutcome& o : runner_->outcomes())
        if (o.error.isEmpty() &&
            (!best || o.result.bestFitness.fitness > best->result.bestFitness.fitness))
            best = &o;
    crossRow_->setVisible(best != nullptr);
    if (!best)
        return;
    const QString flag = widgets::crossEngineFlag(*best);
    crossIcon_->setVisible(!flag.isEmpty());
    crossLine_->setText(tr("Best gait: %1").arg(widgets::crossEngineSpeeds(*best)) +
                        (flag.isEmpty() ? QString() : "\n" + flag));
}

void EvolutionDock::addPicked(const widgets::RunOutcome& o) {
    gait::Gait g = o.result.best;
    g.name = QStringLiteral("Evolved %1 (%2 m/s)")
                 .arg(o.label)
                 .arg(o.result.bestFitness.speed_mps, 0, 'f', 3)
                 .toStdString();
    document_->addGait(g);
    emit message(tr("Added \"%1\" to the project").arg(QString::fromStdString(g.name)));
}

} // namespace gs::studio
