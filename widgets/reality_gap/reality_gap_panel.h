#pragma once
// The reality-gap workbench: open a measurement data set, compare the model with it
// (experiment list with errors, measured vs simulated per channel with the residual and the
// worst windows, a heat map experiment × channel, a 3D replay with the measured robot as a
// ghost), diagnose the missing effect, add it and
// re-identify while the error falls, and read the before/after table and the estimates.
// Engine calls run in its RealityGapRunner; the identified model is offered to the app.
#include "widgets/reality_gap/reality_gap_runner.h"

#include <QWidget>

class QCheckBox;
class QLabel;
class QProgressBar;
class QStackedWidget;
class QTabWidget;
class QToolButton;

namespace gs::widgets {

class BenchLoopView;
class BenchReplayView;
class ChannelChart;
class DiagnosisView;
class ErrorHeatMap;
class ExperimentReplayView;
class ExperimentTable;
class IdentificationView;

class RealityGapPanel : public QWidget {
    Q_OBJECT
public:
    explicit RealityGapPanel(QWidget* parent = nullptr);

    void setModel(const sim::SimModel& model);
    const sim::SimModel& model() const { return model_; }
    /// The model of a bench data set's servo bench (default: the bundled one,
    /// resources/robots/sts3215-bench.json); the diagnosis loop's final model replaces it.
    void setBenchModel(const sim::BenchModel& model) { benchModel_ = model; }
    const sim::BenchModel& benchModel() const { return benchModel_; }
    /// The data set shown is a bench one (setup bench): pendulum, angle error, the loop.
    bool isBench() const { return bench_; }
    /// Loads a data set (folder or dataset.json) and compares; false (message in *error) if
    /// the data set is broken: the one shown stays.
    bool openDataset(const QString& path, QString* error = nullptr, bool compareNow = true);
    const DatasetPtr& dataset() const { return data_; }
    void compare();
    /// One diagnosis, or with "Until none" checked the whole loop (ident::diagnoseLoop), whose
    /// final model replaces the one in use.
    void diagnose();
    /// What the loop tries (empty, the default: every effect the model lacks).
    void setLoopCandidates(std::vector<std::string> candidates) {
        loopCandidates_ = std::move(candidates);
    }
    void addEffect(const ident::CandidateResult& candidate);
    void identify();
    /// What Identify (and adding an effect, with at most 40 evaluations) runs with.
    void setIdentifyOptions(const ident::IdentifyOptions& options) { identifyOptions_ = options; }

    RealityGapRunner* runner() const { return runner_; }
    ExperimentTable* experiments() const { return table_; }
    ChannelChart* channelChart() const { return chart_; }
    ErrorHeatMap* heatMap() const { return heat_; }
    DiagnosisView* diagnosis() const { return diagnosis_; }
    QCheckBox* untilNoneBox() const { return untilNone_; }
    IdentificationView* identification() const { return identification_; }
    /// The selected experiment in 3D: simulated robot, measured ghost.
    ExperimentReplayView* replayView() const { return replay3d_; }
    const ident::ComparisonResult* comparison() const { return comparison_.get(); }
    /// A bench data set's 3D replay (the pendulum) and its diagnosis loop per step.
    BenchReplayView* benchReplayView() const { return benchReplay_; }
    BenchLoopView* benchLoop() const { return benchLoop_; }
    const ident::BenchComparison* benchComparison() const { return benchComparison_.get(); }
    QTabWidget* tabs() const { return tabs_; }

signals:
    void datasetOpened(const QString& path);
    /// Identification finished with a better model (effects and parameters).
    void modelIdentified(const gs::sim::SimModel& model,
                         std::shared_ptr<const gs::ident::IdentifyResult> result);
    /// The diagnosis loop ended at `none` with effects named: `model` has them, fitted.
    void modelDiagnosed(const gs::sim::SimModel& model, const QString& summary);
    void message(const QString& text);

private:
    QWidget* makeToolbar();
    void showComparison(std::shared_ptr<const ident::ComparisonResult> result);
    /// The compare total of the model in use (NaN if not compared).
    double errorInUse() const;
    /// The identified model compared with the data set: adopted if not worse than the one in
    /// use (named "identified from DATASET"), otherwise the one in use stays.
    void keepOrAdopt(std::shared_ptr<const ident::ComparisonResult> identified);
    void showReplay(const QString& experimentId);
    void showBenchComparison(std::shared_ptr<const ident::BenchComparison> result);
    void showBenchLoop(std::shared_ptr<const ident::BenchDiagnoseResult> result);
    void showLoop(std::shared_ptr<const ident::DiagnoseLoopResult> result);
    void showKind(); // Ragno's views or the bench's

    RealityGapRunner* runner_;
    sim::SimModel model_;
    DatasetPtr data_;
    QString path_;
    std::shared_ptr<const ident::ComparisonResult> comparison_;
    std::shared_ptr<const ident::IdentifyResult> pending_; // identified, being compared
    ident::IdentifyOptions identifyOptions_;
    ExperimentTable* table_;
    ChannelChart* chart_;
    ErrorHeatMap* heat_;
    DiagnosisView* diagnosis_;
    IdentificationView* identification_;
    ExperimentReplayView* replay3d_;
    sim::BenchModel benchModel_;
    bool bench_ = false;
    std::shared_ptr<const ident::BenchComparison> benchComparison_;
    BenchReplayView* benchReplay_;
    BenchLoopView* benchLoop_;
    QStackedWidget *replayStack_, *diagnosisStack_;
    QTabWidget* tabs_;
    QLabel* title_;
    QLabel* status_;
    QProgressBar* progress_;
    QToolButton *compare_, *diagnose_, *identify_, *cancel_;
    QCheckBox* allChannels_;
    QCheckBox* untilNone_;
    std::vector<std::string> loopCandidates_;
};

} // namespace gs::widgets
