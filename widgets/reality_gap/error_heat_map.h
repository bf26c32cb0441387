#pragma once
// A heat map of a comparison: a row per experiment, a column per measured channel, coloured by
// the RMS error relative to the measured span (white: fits, dark red: 50 % or worse); scored
// channels outlined. Clicking a cell selects that experiment and channel.
#include "ident/compare.h"

#include <QWidget>

namespace gs::widgets {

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

signals:
    void cellClicked(const QString& experiment, const QString& channel);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;

private:
    static constexpr int kLabel = 84, kHeader = 70, kCell = 16;
    std::vector<std::string> rows_, columns_;
    std::vector<std::vector<double>> values_;
    std::vector<std::vector<bool>> scored_;
};

} // namespace gs::widgets
