#pragma once
// Fitness against iteration for one or several evolution runs (QCustomPlot): best (solid) and
// population mean (dashed) per run; below, the population size Cp against Mp; optionally the
// mean of the best over runs (seeds) with a ±1 standard deviation band, as in the paper's
// Fig. 14, and the paper's speed for the stage. Points arrive in batches (appendPoints);
// redrawing is throttled to 10 Hz so a fast run never waits for the chart. Wheel zooms, drag
// pans, double-click fits everything. Right-click: fit, band, export to PNG, SVG, PDF and CSV
// (plot_export.h; failures are shown).
#include "evo/result.h"
#include "widgets/common/plot_export.h"

#include <QWidget>

#include <optional>
#include <vector>

class QCPAxisRect;
class QCPGraph;
class QCPItemText;
class QCustomPlot;
class QTimer;

namespace gs::widgets {

class FitnessChart : public QWidget {
    Q_OBJECT
public:
    explicit FitnessChart(QWidget* parent = nullptr);

    /// A new run; returns its index.
    int addRun(const QString& label);
    void appendPoints(int run, const std::vector<evo::HistoryPoint>& points);
    void setRunHistory(int run, const std::vector<evo::HistoryPoint>& points);
    void clear();
    int runCount() const { return int(runs_.size()); }
    int pointCount(int run) const;
    const std::vector<evo::HistoryPoint>& history(int run) const { return runs_[run].points; }

    void setMaxPopulation(int mp);
    void setPaperSpeed(std::optional<double> speed_mps);
    /// Mean of the best fitness over the runs with a ±1 sd band (runs = seeds of one plan).
    void setShowMeanBand(bool show);
    /// Draw now instead of at the next throttled update (tests, export).
    void replotNow();
    /// Number of replots so far (tests check the throttle).
    int replotCount() const { return replots_; }
    /// The longest replot so far (ms).
    double longestReplot_ms() const { return longestReplot_ms_; }

    /// Exports through the chart's PlotExporter: false (and a message shown) on failure.
    bool exportPng(const QString& path, int width_px = 0, int height_px = 0);
    bool exportPdf(const QString& path);
    bool exportCsv(const QString& path);
    /// The plotted data: a row per run and point (run label quoted).
    CsvTable table() const;
    QCustomPlot* plot() const { return plot_; }
    PlotExporter* exporter() const { return exporter_; }

private:
    struct Run {
        QString label;
        std::vector<evo::HistoryPoint> points;
        QCPGraph* best = nullptr;
        QCPGraph* mean = nullptr;
        QCPGraph* population = nullptr;
    };
    void scheduleReplot();
    void updateBand();
    void refit();

    QCustomPlot* plot_;
    QCPAxisRect* fitnessRect_;
    QCPAxisRect* populationRect_;
    QCPGraph* mpLine_;
    QCPGraph* paperLine_;
    QCPGraph* bandMean_;
    QCPGraph* bandUpper_;
    QCPGraph* bandLower_;
    QCPItemText* emptyHint_;
    QTimer* throttle_;
    PlotExporter* exporter_;
    std::vector<Run> runs_;
    int maxPopulation_ = 0;
    std::optional<double> paperSpeed_;
    bool showBand_ = false;
    bool dirty_ = false;
    bool userZoomed_ = false;
    int replots_ = 0;
    double longestReplot_ms_ = 0;
};

/// Mean and sample standard deviation of each run's best fitness (step-wise, "best so far")
/// at `samples` iterations from 0 to the largest iteration of any run.
struct MeanBand {
    std::vector<double> iteration, mean, sd;
};
MeanBand meanOverRuns(const std::vector<std::vector<evo::HistoryPoint>>& runs, int samples = 200);

} // namespace gs::widgets
