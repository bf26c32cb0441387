#pragma once
// The diagnosis loop on a bench data set (ident/bench_diagnose.h): the held-out angle error per
// step as a chart (the start model, then the model after each added term, the last step
// `none`), and a table of the steps: what was added, the held-out error before and after, the
// window of the data its explanation cites.
#include "ident/bench_diagnose.h"

#include <QWidget>

#include <memory>

class QCustomPlot;
class QLabel;
class QTableWidget;

namespace gs::widgets {

class BenchLoopView : public QWidget {
    Q_OBJECT
public:
    explicit BenchLoopView(QWidget* parent = nullptr);
    void setResult(std::shared_ptr<const ident::BenchDiagnoseResult> result);
    /// A line of what the loop is doing (its progress stages).
    void setStatus(const QString& text);

    QCustomPlot* chart() const { return plot_; }
    QTableWidget* table() const { return table_; }
    /// The charted held-out errors [rad]: the start, then after each step.
    std::vector<double> chartedErrors() const;

private:
    QCustomPlot* plot_;
    QTableWidget* table_;
    QLabel* summary_;
    std::shared_ptr<const ident::BenchDiagnoseResult> result_;
};

} // namespace gs::widgets
