#pragma once
// One line under the gait editor: speed over Ts, feasibility, the warnings of the last
// re-simulation and how long it took; "simulating…" while a run is in flight.
#include "widgets/gait/live_simulator.h"

#include <QWidget>

class QLabel;

namespace gs::widgets {

class GaitFeedbackBar : public QWidget {
    Q_OBJECT
public:
    explicit GaitFeedbackBar(QWidget* parent = nullptr);
    void showBusy();
    void showResult(const LiveEvaluation& result);
    void showError(const QString& message);

    QString speedText() const;
    QString feasibilityText() const;
    QString warningsText() const;

private:
    QLabel* speed_;
    QLabel* feasible_;
    QLabel* warnings_;
};

} // namespace gs::widgets
