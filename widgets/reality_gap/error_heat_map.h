#pragma once
// A heat map of a comparison as a QCustomPlot colour map: a row per experiment, a column per
// measured channel, coloured by the RMS error relative to the measured span (white: fits, dark
// red: 50 % or worse, grey: not measured); scored channels outlined. Wheel zooms, drag pans,
// double-click fits; right-click exports (plot_export.h). Clicking a cell selects that
// experiment and channel.
#include "ident/compare.h"

#include <QWidget>

class QCPColorMap;
class QCPColorScale;
class QCustomPlot;

namespace gs::widgets {

class PlotExporter;

class ErrorHeatMap : public QWidget {
    Q_OBJECT
public:
    explicit ErrorHeatMap(QWidget* parent = nullptr);
    void setResult(const ident::ComparisonResult* result);
    QSize sizeHint() const override;
    int rows() const { return int(rows_.size()); }
    int columns() const { return int(columns_.size()); }
    /// Relative error of a cell (NaN where the channel was not measured).
    double value(int row, int column) const;
    /// The cell's centre in plot pixels (tests click it).
    QPoint cellCentre(int row, int column) const;
    QCustomPlot* plot() const { return plot_; }
    QCPColorMap* colorMap() const { return map_; }
    PlotExporter* exporter() const { return exporter_; }

signals:
    void cellClicked(const QString& experiment, const QString& channel);

private:
    void fit();
    void clicked(const QPoint& pos);

    QCustomPlot* plot_;
    QCPColorMap* map_;
    QCPColorScale* scale_;
    PlotExporter* exporter_;
    std::vector<std::string> rows_, columns_;
    std::vector<std::vector<double>> values_;
    std::vector<std::vector<bool>> scored_;
    QPoint pressPos_;
};

} // namespace gs::widgets
