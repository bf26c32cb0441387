#pragma once
// A campaign's summary over seeds as the paper's Fig. 14 (QCustomPlot): for each stage the mean
// best fitness over the seeds against new evaluations (or iterations) with a translucent ±1 sd
// band of the same colour, a legend "stage 4 (10 seeds)", and optionally the paper's speed of
// each stage as a dashed line of its colour (evo::StagePreset::paperSpeed_mps). Shows a value
// core computed (evo/campaign_summary.h). Wheel zooms, drag pans, double-click fits everything.
// Right-click: fit, the paper's speeds, export to PNG, SVG, PDF and CSV (plot_export.h).
#include "evo/campaign_summary.h"
#include "widgets/common/plot_export.h"

#include <QWidget>

#include <vector>

class QCPGraph;
class QCPItemText;
class QCPTextElement;
class QCustomPlot;

namespace gs::widgets {

class CampaignChart : public QWidget {
    Q_OBJECT
public:
    explicit CampaignChart(QWidget* parent = nullptr);

    void setSummary(const evo::CampaignSummary& summary);
    const evo::CampaignSummary& summary() const { return summary_; }
    void setShowPaperSpeeds(bool show);
    bool showsPaperSpeeds() const { return showPaper_; }

    /// The stages shown, in the summary's order, and their graphs (paper: null when the paper
    /// gives no speed for the stage).
    int stageCount() const { return int(stages_.size()); }
    QString stage(int i) const { return stages_[i].stage; }
    QCPGraph* meanGraph(int i) const { return stages_[i].mean; }
    QCPGraph* bandUpper(int i) const { return stages_[i].upper; }
    QCPGraph* bandLower(int i) const { return stages_[i].lower; }
    QCPGraph* paperGraph(int i) const { return stages_[i].paper; }
    QString title() const;

    /// Exports through the chart's PlotExporter: false (and a message shown) on failure.
    bool exportPng(const QString& path, int width_px = 0, int height_px = 0);
    bool exportCsv(const QString& path);
    /// The summary's rows (stage quoted).
    CsvTable table() const;
    QCustomPlot* plot() const { return plot_; }
    PlotExporter* exporter() const { return exporter_; }

private:
    struct StageGraphs {
        QString stage;
        QCPGraph* mean = nullptr;
        QCPGraph* upper = nullptr;
        QCPGraph* lower = nullptr;
        QCPGraph* paper = nullptr;
    };
    void rebuild();
    void refit();

    QCustomPlot* plot_;
    QCPTextElement* title_;
    QCPGraph* paperKey_; // the legend's entry for the dashed lines (no data)
    QCPItemText* emptyHint_;
    PlotExporter* exporter_;
    evo::CampaignSummary summary_;
    std::vector<StageGraphs> stages_;
    bool showPaper_ = true;
};

} // namespace gs::widgets
