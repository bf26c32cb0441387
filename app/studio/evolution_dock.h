#pragma once
// The Evolution panel: the fitness chart of the project's runs (and of a running plan), a
// toolbar to start the experiment wizard or cancel, and the hand-over of the wizard's results
// into the project (one record per run, the picked gait as a new project gait). When a run
// ends its best gait's speed on both engines goes to the log, and when the plan ends the best
// gait's line stays in the dock, with a warning icon when the engines disagree by > 15 %.
#include "widgets/evolution/evolution_runner.h"

#include <QWidget>

class QLabel;
class QToolButton;

namespace gs::widgets {
class ExperimentWizard;
class FitnessChart;
} // namespace gs::widgets

namespace gs::studio {

class ProjectDocument;

class EvolutionDock : public QWidget {
    Q_OBJECT
public:
    explicit EvolutionDock(ProjectDocument* document, QWidget* parent = nullptr);

    widgets::FitnessChart* chart() const { return chart_; }
    widgets::EvolutionRunner* runner() const { return runner_; }
    /// Opens the wizard (non-blocking); returns it so that tests can drive it.
    widgets::ExperimentWizard* openWizard();
    QAction* newExperimentAction() const { return newExperiment_; }
    QAction* cancelAction() const { return cancel_; }
    /// The best gait of the last plan on both engines (hidden before a plan ended).
    QLabel* crossEngineLine() const { return crossLine_; }
    /// The warning icon beside it, visible when that gait is flagged.
    QLabel* crossEngineWarning() const { return crossIcon_; }

signals:
    void message(const QString& text);

private:
    void showProjectRuns();
    void recordOutcomes();
    void addPicked(const widgets::RunOutcome& outcome);
    void logCrossEngine(const widgets::RunOutcome& outcome);
    void showBestCrossEngine();

    ProjectDocument* document_;
    widgets::EvolutionRunner* runner_;
    widgets::FitnessChart* chart_;
    QLabel* status_;
    QWidget* crossRow_;
    QLabel* crossIcon_;
    QLabel* crossLine_;
    QAction* newExperiment_;
    QAction* cancel_;
    int liveOffset_ = 0; // chart index of the running plan's first run
};

} // namespace gs::studio
