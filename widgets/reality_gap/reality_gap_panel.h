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
class QTabWidget;
class QToolButton;

namespace gs::widgets {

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
    /// Loads a data set (folder or dataset.json) and compares; false (message in *error) if
    /// the data set is broken: the one shown stays.
    bool openDataset(const QString& path, QString* error = nullptr, bool compareNow = true);
    const DatasetPtr& dataset() const { return data_; }
    void compare();
    void diagnose();
    void addEffect(const ident::CandidateResult& candidate);
    void identify();
    /// What Identify (and adding an effect, with at most 40 evaluations) runs with.
    void setIdentifyOptions(const ident::IdentifyOptions& options) { identifyOptions_ = options; }

    RealityGapRunner* runner() const { return runner_; }
    ExperimentTable* experiments() const { return table_; }
    ChannelChart* channelChart() const { return chart_; }
    ErrorHeatMap* heatMap() const { return heat_; }
    DiagnosisView* diagnosis() const { return diagnosis_; }
    IdentificationView* identification() const { return identification_; }
    /// The selected experiment in 3D: simulated robot, measured ghost.
    ExperimentReplayView* replayView() const { return replay3d_; }
    const ident::ComparisonResult* comparison() const { return comparison_.get(); }

signals:
    void datasetOpened(const QString& path);
    /// Identification finished with a better model (effects and parameters).
    void modelIdentified(const gs::sim::SimModel& model,
                         std::shared_ptr<const gs::ident::IdentifyResult> result);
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
    QTabWidget* tabs_;
    QLabel* title_;
    QLabel* status_;
    QProgressBar* progress_;
    QToolButton *compare_, *diagnose_, *identify_, *cancel_;
    QCheckBox* allChannels_;
};

} // namespace gs::widgets
