#pragma once
// The pages of the ExperimentWizard, one QWizardPage subclass per step. Each writes its part
// of the wizard's ExperimentPlan when the user goes on.
#include <QStringList>
#include <QWizardPage>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace gs::widgets {

class ExperimentWizard;
class FitnessChart;
class GaitDiagramView;

class StagePage : public QWizardPage {
    Q_OBJECT
public:
    explicit StagePage(ExperimentWizard* wizard);
    void initializePage() override;
    bool validatePage() override;
    QListWidget* list() const { return list_; }

private:
    void showStage(int row);
    ExperimentWizard* wizard_;
    QListWidget* list_;
    QLabel* description_;
    QLabel* paper_;
};

class SettingsPage : public QWizardPage {
    Q_OBJECT
public:
    explicit SettingsPage(ExperimentWizard* wizard);
    void initializePage() override;
    bool validatePage() override;
    QSpinBox* maxPopulation() const { return mp_; }
    QSpinBox* evaluations() const { return evaluations_; }
    QSpinBox* runs() const { return runs_; }
    QDoubleSpinBox* cycleTime() const { return ts_; }
    /// "Evolve on MuJoCo, confirm on ODE" (ExperimentPlan::evolveOnMujoco).
    QCheckBox* mujocoConfirmOde() const { return mujoco_; }

private:
    ExperimentWizard* wizard_;
    QSpinBox *mp_, *evaluations_, *seed_, *runs_, *threads_;
    QDoubleSpinBox* ts_;
    QCheckBox* useSeedGaits_;
    QCheckBox* mujoco_;
    QLabel* model_;
    QLabel* estimate_;
};

class RunPage : public QWizardPage {
    Q_OBJECT
public:
    explicit RunPage(ExperimentWizard* wizard);
    void initializePage() override;
    void cleanupPage() override;
    bool isComplete() const override;
    FitnessChart* chart() const { return chart_; }
    QPushButton* cancelButton() const { return cancel_; }

private:
    ExperimentWizard* wizard_;
    FitnessChart* chart_;
    QProgressBar* progress_;
    QLabel* status_;
    QLabel* command_;      // the same plan from the command line
    QStringList warnings_; // the runs' warnings, shown when all have finished
    QPushButton* cancel_;
    bool done_ = false;
};

class ResultsPage : public QWizardPage {
    Q_OBJECT
public:
    explicit ResultsPage(ExperimentWizard* wizard);
    void initializePage() override;
    bool validatePage() override;
    QTableWidget* table() const { return table_; }
    /// The selected run's speeds on both engines and the cross-engine flag.
    QLabel* crossEngine() const { return crossEngine_; }
    /// Every stage's best gait on both engines, one line per stage.
    QLabel* stageChecks() const { return stages_; }

    enum Column {
        RunColumn,
        SpeedColumn,
        OtherSpeedColumn,
        RatioColumn,
        CheckColumn,
        FeasibleColumn,
        EvaluationsColumn,
        StoppedColumn,
        ColumnCount
    };

private:
    void showRun(int row);
    ExperimentWizard* wizard_;
    QTableWidget* table_;
    GaitDiagramView* diagram_;
    QLabel* summary_;
    QLabel* crossEngine_;
    QLabel* stages_; // every stage's best on both engines
    QPushButton* nextStage_;
    QCheckBox* coach_; // hand this stage's best gaits to the next (ExperimentPlan::coach)
};

} // namespace gs::widgets
