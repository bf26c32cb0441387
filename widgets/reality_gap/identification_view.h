#pragma once
// Identification: the eq. 8 error falling while the fit runs, the paper's Table 1 (measured,
// simulated before and after, error before and after per experiment) and the parameter
// estimates with their confidence intervals, unidentifiable ones flagged.
// The headline and the chart start at the error the person saw before (the compare total of
// the model in use) and end at the compare total of the model kept afterwards, not at the
// fit-set figures of the identification's own start model.
#include "ident/identify.h"

#include <QWidget>

#include <cmath>
#include <memory>

class QCustomPlot;
class QLabel;
class QTableWidget;

namespace gs::widgets {

class IdentificationView : public QWidget {
    Q_OBJECT
public:
    explicit IdentificationView(QWidget* parent = nullptr);
    /// errorInUse: the compare total of the model in use (NaN: not compared yet), plotted as
    /// the chart's first point and the headline's "before".
    void start(const QString& title, double errorInUse = std::nan(""));
    void addErrorPoint(int evaluations, double error);
    void setResult(std::shared_ptr<const ident::IdentifyResult> result);
    /// The compare total of the model kept after the identification (the identified one if it
    /// was adopted, else the one in use): the chart's last point and the headline's "after".
    void setKeptError(double compareTotal, bool adopted);
    QTableWidget* table1() const { return table1_; }
    QTableWidget* parameters() const { return parameters_; }
    int errorPoints() const { return points_; }
    QString headline() const;
    /// The headline's two figures (NaN until known).
    double headlineBefore() const { return before_; }
    double headlineAfter() const { return after_; }
    /// The chart's first and last plotted errors (NaN if empty).
    double plottedFirst() const;
    double plottedLast() const;

private:
    void showHeadline();

    QCustomPlot* plot_;
    QTableWidget* table1_;
    QTableWidget* parameters_;
    QLabel* summary_;
    int points_ = 0;
    double inUse_ = std::nan("");
    double before_ = std::nan(""), after_ = std::nan("");
    bool kept_ = false, adopted_ = false;
    std::shared_ptr<const ident::IdentifyResult> result_;
};

} // namespace gs::widgets
