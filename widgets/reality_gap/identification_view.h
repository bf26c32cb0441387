#pragma once
// Identification: the eq. 8 error falling while the fit runs, the paper's Table 1 (measured,
// simulated before and after, error before and after per experiment) and the parameter
// estimates with their confidence intervals, unidentifiable ones flagged.
#include "ident/identify.h"

#include <QWidget>

#include <memory>

class QCustomPlot;
class QLabel;
class QTableWidget;

namespace gs::widgets {

class IdentificationView : public QWidget {
    Q_OBJECT
public:
    explicit IdentificationView(QWidget* parent = nullptr);
    void start(const QString& title);
    void addErrorPoint(int evaluations, double error);
    void setResult(std::shared_ptr<const ident::IdentifyResult> result);
    QTableWidget* table1() const { return table1_; }
    QTableWidget* parameters() const { return parameters_; }
    int errorPoints() const { return points_; }

private:
    QCustomPlot* plot_;
    QTableWidget* table1_;
    QTableWidget* parameters_;
    QLabel* summary_;
    int points_ = 0;
};

} // namespace gs::widgets
