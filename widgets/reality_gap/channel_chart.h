#pragma once
// One channel of one experiment: measured (black) against simulated (blue) above, the
// residual (measured - simulated) below, the comparison's worst windows shaded in both.
#include "ident/compare.h"
#include "ident/dataset.h"

#include <QWidget>

class QCPAxisRect;
class QCustomPlot;
class QComboBox;
class QLabel;

namespace gs::widgets {

class ChannelChart : public QWidget {
    Q_OBJECT
public:
    explicit ChannelChart(QWidget* parent = nullptr);
    /// Shows `experiment` of `data` against its replay in `result` (null: measured only).
    void show(const ident::Dataset& data, const ident::ComparisonResult* result,
              const QString& experiment, const QString& channel = {});
    QString channel() const;
    QStringList channels() const;
    int shadedWindows() const { return shaded_; }
    QCustomPlot* plot() const { return plot_; }

private:
    void draw();

    QCustomPlot* plot_;
    QCPAxisRect* top_;
    QCPAxisRect* bottom_;
    QComboBox* channelBox_;
    QLabel* info_;
    const ident::Dataset* data_ = nullptr;
    const ident::ComparisonResult* result_ = nullptr;
    QString experiment_;
    int shaded_ = 0;
};

} // namespace gs::widgets
