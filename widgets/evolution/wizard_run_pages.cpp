// RunPage and ResultsPage: the plan carried out by the runner, then the best of each run.
#include "evo/stages.h"
#include "widgets/evolution/cross_engine_text.h"
#include "widgets/evolution/experiment_wizard.h"
#include "widgets/evolution/fitness_chart.h"
#include "widgets/evolution/wizard_pages.h"
#include "widgets/gait/gait_diagram_view.h"

#include <QCheckBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QStyle>
#include <QTableWidget>
#include <QVBoxLayout>

namespace gs::widgets {

RunPage::RunPage(ExperimentWizard* wizard) : QWizardPage(wizard), wizard_(wizard) {
    setTitle(tr("Evolving"));
    chart_ = new FitnessChart(this);
    chart_->setObjectName("wizardChart");
    chart_->setShowMeanBand(true);
    progress_ = new QProgressBar(this);
    progress_->setRange(0, 1000);
    status_ = new QLabel(this);
    command_ = new QLabel(this);
    command_->setObjectName("cliCommand");
    command_->setWordWrap(true);
    command_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    command_->setToolTip(tr("The same runs from the command line; its --json reports the "
                            "cross-engine check as \"cross_engine\""));
    cancel_ = new QPushButton(tr("Cancel run"), this);
    cancel_->setObjectName("cancelRun");
    cancel_->setToolTip(tr("Stops at the next batch; finished runs are kept"));
    auto* row = new QHBoxLayout;
    row->addWidget(progress_, 1);
    row->addWidget(cancel_);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(chart_, 1);
    layout->addLayout(row);
    layout->addWidget(status_);
    layout->addWidget(command_);
    EvolutionRunner* runner = wizard_->runner();
    connect(cancel_, &QPushButton::clicked, runner, &EvolutionRunner::cancel);
    connect(runner, &EvolutionRunner::runStarted, this, [this](int, const QString& label) {
        chart_->addRun(label);
        status_->setText(tr("Running %1\u2026").arg(label));
    });
    connect(runner, &EvolutionRunner::progress, this,
            [this](int run, const std::vector<evo::HistoryPoint>& points, double fraction) {
                chart_->appendPoints(run, points);
                progress_->setValue(int(fraction * 1000));
                const evo::HistoryPoint& last = points.back();
                status_->setText(tr("Run %1: iteration %2, %3 evaluations, best %4 m/s, Cp = %5")
                                     .arg(run + 1)
                                     .arg(last.iteration)
                                     .arg(last.evaluations)
                                     .arg(last.bestSpeed_mps, 0, 'f', 3)
                                     .arg(last.populationSize));
            });
    connect(runner, &EvolutionRunner::runFinished, this, [this](const RunOutcome& o) {
        if (o.run < chart_->runCount())
            chart_->setRunHistory(o.run, o.result.history);
        for (const std::string& w : o.result.warnings)
            warnings_ << tr("%1: %2").arg(o.label, QString::fromStdString(w));
    });
    connect(runner, &EvolutionRunner::finished, this, [this](bool cancelled) {
        done_ = true;
        progress_->setValue(1000);
        cancel_->setEnabled(false);
        status_->setText((cancelled
                              ? tr("Cancelled; %1 run(s) finished.").arg(wizard_->outcomes().size())
                              : tr("All runs finished.")) +
                         (warnings_.isEmpty() ? QString() : "\n" + warnings_.join("\n")));
        chart_->replotNow();
        emit completeChanged();
    });
}

void RunPage::initializePage() {
    const ExperimentPlan& plan = wizard_->plan();
    const evo::StagePreset& preset = evo::stagePreset(plan.stage);
    const sim::Engine engine = plan.runModel().engine;
    const sim::Engine other = evaluation::otherEngine(engine);
    setSubTitle(tr("Stage %1, Mp = %2, %3 runs of %4 evaluations on %5; each best gait is "
                   "confirmed on %6")
                    .arg(QString::fromStdString(plan.stage))
                    .arg(plan.maxPopulation)
                    .arg(plan.runs)
                    .arg(plan.maxEvaluations)
                    .arg(engineDisplayName(engine), engineDisplayName(other)));
    command_->setText(tr("Command line: %1").arg(QString::fromStdString(cliCommand(plan))));
    chart_->clear();
    warnings_.clear();
    chart_->setMaxPopulation(plan.maxPopulation);
    chart_->setPaperSpeed(preset.paperSpeed_mps);
    done_ = false;
    cancel_->setEnabled(true);
    progress_->setValue(0);
    wizard_->runner()->start(plan);
}

void RunPage::cleanupPage() {
    wizard_->runner()->cancel();
}

bool RunPage::isComplete() const {
    return done_ && !wizard_->outcomes().empty();
}

ResultsPage::ResultsPage(ExperimentWizard* wizard) : QWizardPage(wizard), wizard_(wizard) {
    setTitle(tr("Results"));
    setSubTitle(tr("The best gait of each run. Pick one: it joins the project and can seed the "
                   "next stage."));
    table_ = new QTableWidget(0, ColumnCount, this);
    table_->setObjectName("resultsTable");
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->verticalHeader()->hide();
    diagram_ = new GaitDiagramView(this);
    summary_ = new QLabel(this);
    summary_->setWordWrap(true); // an infeasible gait's reasons are long
    crossEngine_ = new QLabel(this);
    crossEngine_->setObjectName("crossEngine");
    crossEngine_->setWordWrap(true);
    stages_ = new QLabel(this);
    stages_->setObjectName("stageChecks");
    stages_->setWordWrap(true);
    stages_->setToolTip(tr("The best gait of each stage of this wizard on both engines"));
    nextStage_ = new QPushButton(tr("Continue with the next stage"), this);
    nextStage_->setObjectName("nextStage");
    nextStage_->setToolTip(tr("Start the next stage seeded with the picked gait"));
    coach_ = new QCheckBox(tr("Coach: hand the best gaits of every run to the next stage"), this);
    coach_->setObjectName("coach");
    coach_->setToolTip(tr("Paper, section 4.3: each stage starts from what the previous one "
                          "learned. Off: only the picked gait seeds the next stage."));
    connect(coach_, &QCheckBox::toggled, this, [this](bool on) { wizard_->plan().coach = on; });
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(table_, 1);
    layout->addWidget(diagram_, 2);
    layout->addWidget(crossEngine_);
    layout->addWidget(stages_);
    auto* row = new QHBoxLayout;
    row->addWidget(summary_, 1);
    row->addWidget(coach_);
    row->addWidget(nextStage_);
    layout->addLayout(row);
    connect(table_, &QTableWidget::currentCellChanged, this,
            [this](int r, int, int, int) { showRun(r); });
    connect(nextStage_, &QPushButton::clicked, wizard_, &ExperimentWizard::continueWithNextStage);
}

void ResultsPage::initializePage() {
    const auto& outcomes = wizard_->outcomes();
    const sim::Engine engine = wizard_->plan().runModel().engine;
    const sim::Engine other = evaluation::otherEngine(engine);
    table_->setHorizontalHeaderLabels(
        {tr("Run"), tr("%1 speed (m/s)").arg(engineDisplayName(engine)),
         tr("%1 speed (m/s)").arg(engineDisplayName(other)), tr("Ratio"), tr("Cross-engine check"),
         tr("Feasible"), tr("Evaluations"), tr("Stopped by")});
    table_->setRowCount(int(outcomes.size()));
    const QIcon warning = style()->standardIcon(QStyle::SP_MessageBoxWarning);
    int best = 0;
    for (int i = 0; i < int(outcomes.size()); ++i) {
        const RunOutcome& o = outcomes[i];
        const evo::EvolutionResult& r = o.result;
        const bool ok = o.error.isEmpty();
        const evaluation::CrossEngineCheck& c = o.crossEngine;
        QStringList cells(ColumnCount);
        cells[RunColumn] = o.label;
        cells[SpeedColumn] = ok ? QString::number(r.bestFitness.speed_mps, 'f', 3) : tr("error");
        cells[OtherSpeedColumn] =
            c.done ? QString::number(c.speed_mps, 'f', 3) : QStringLiteral("\u2014");
        cells[RatioColumn] = crossEngineRatio(o);
        cells[CheckColumn] = ok ? crossEngineCell(o) : QString();
        cells[FeasibleColumn] = r.bestFitness.feasible ? tr("yes") : tr("no");
        cells[EvaluationsColumn] = QString::number(r.evaluations);
        cells[StoppedColumn] = ok ? evo::stopReasonName(r.stopReason) : o.error;
        for (int col = 0; col < ColumnCount; ++col)
            table_->setItem(i, col, new QTableWidgetItem(cells[col]));
        if (c.done && c.flagged) {
            table_->item(i, CheckColumn)->setIcon(warning);
            table_->item(i, CheckColumn)->setToolTip(crossEngineFlag(o));
        }
        if (r.bestFitness.fitness > outcomes[best].result.bestFitness.fitness)
            best = i;
    }
    table_->resizeColumnsToContents();
    if (!outcomes.empty()) {
        table_->selectRow(best);
        showRun(best); // selectRow is silent when the current row already was `best`
        wizard_->setStageBest(wizard_->plan().stage, outcomes[best]);
    }
    QStringList lines;
    for (const auto& [stage, o] : wizard_->stageBests())
        lines << (crossEngineFlag(o).isEmpty() ? QString() : QStringLiteral("\u26a0 ")) +
                     tr("Stage %1 best \u2014 %2")
                         .arg(QString::fromStdString(stage), crossEngineSpeeds(o));
    stages_->setText(lines.join("\n"));
    const auto& presets = evo::stagePresets();
    nextStage_->setEnabled(!outcomes.empty() && wizard_->plan().stage != presets.back().name);
    coach_->setChecked(wizard_->plan().coach);
}

void ResultsPage::showRun(int row) {
    const auto& outcomes = wizard_->outcomes();
    if (row < 0 || row >= int(outcomes.size())) {
        diagram_->clear();
        crossEngine_->clear();
        return;
    }
    wizard_->setPickedRun(row);
    const RunOutcome& o = outcomes[row];
    const evo::EvolutionResult& r = o.result;
    diagram_->setGait(r.best);
    summary_->setText(tr("%1: %2 m/s over %3 m, %4")
                          .arg(o.label)
                          .arg(r.bestFitness.speed_mps, 0, 'f', 3)
                          .arg(r.bestFitness.distance_m, 0, 'f', 3)
                          .arg(r.bestFitness.feasible
                                   ? tr("feasible")
                                   : QString::fromStdString(r.bestFitness.reason)));
    const QString flag = crossEngineFlag(o);
    crossEngine_->setText(o.error.isEmpty() ? crossEngineSpeeds(o) +
                                                  (flag.isEmpty() ? QString() : "\n\u26a0 " + flag)
                                            : QString());
}

bool ResultsPage::validatePage() {
    return wizard_->pickedRun().has_value();
}

} // namespace gs::widgets
