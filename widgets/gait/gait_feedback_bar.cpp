#include "widgets/gait/gait_feedback_bar.h"
#include "widgets/common/font_util.h"

#include <QHBoxLayout>
#include <QLabel>

namespace gs::widgets {

GaitFeedbackBar::GaitFeedbackBar(QWidget* parent) : QWidget(parent) {
    auto* row = new QHBoxLayout(this);
    row->setContentsMargins(8, 4, 8, 4);
    speed_ = new QLabel(this);
    speed_->setObjectName("speedLabel");
    speed_->setMinimumWidth(170);
    QFont big = speed_->font();
    big = scaledFont(big, 1.15);
    big.setBold(true);
    speed_->setFont(big);
    feasible_ = new QLabel(this);
    feasible_->setObjectName("feasibilityLabel");
    feasible_->setMinimumWidth(110);
    warnings_ = new QLabel(this);
    warnings_->setObjectName("warningsLabel");
    warnings_->setWordWrap(true);
    warnings_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    row->addWidget(speed_);
    row->addWidget(feasible_);
    row->addWidget(warnings_, 1);
    setToolTip(tr("Every edit re-simulates the gait over Ts in the background"));
    showBusy();
}

void GaitFeedbackBar::showBusy() {
    feasible_->setText(tr("simulating\u2026"));
    feasible_->setStyleSheet("color: #777;");
}

void GaitFeedbackBar::showResult(const LiveEvaluation& r) {
    const auto& e = r.evaluation;
    speed_->setText(tr("%1 m/s").arg(e.speed_mps, 0, 'f', 3));
    speed_->setToolTip(tr("Forward distance %1 m over Ts = %2 s")
                           .arg(e.distance_m, 0, 'f', 3)
                           .arg(r.cycleTime_s, 0, 'f', 1));
    feasible_->setText(e.feasible ? tr("\u2714 feasible") : tr("\u2716 infeasible"));
    feasible_->setStyleSheet(e.feasible ? "color: #1a7f37; font-weight: bold;"
                                        : "color: #c62828; font-weight: bold;");
    QStringList lines;
    for (const std::string& reason : e.reasons)
        lines << QString::fromStdString(reason);
    for (const std::string& warning : e.warnings)
        lines << tr("warning: %1").arg(QString::fromStdString(warning));
    warnings_->setText(
        lines.isEmpty() ? tr("no warnings \u2014 min. %1 legs in support, max. torque %2 N\u00b7m"
                             " (%3 ms)")
                              .arg(e.minSupportLegs)
                              .arg(e.maxTorque_nm, 0, 'f', 2)
                              .arg(r.elapsed_ms, 0, 'f', 0)
                        : lines.join("; "));
    warnings_->setStyleSheet(lines.isEmpty() ? "color: #555;" : "color: #b26a00;");
}

void GaitFeedbackBar::showError(const QString& message) {
    feasible_->setText(tr("simulation failed"));
    feasible_->setStyleSheet("color: #c62828;");
    warnings_->setText(message);
}

QString GaitFeedbackBar::speedText() const {
    return speed_->text();
}
QString GaitFeedbackBar::feasibilityText() const {
    return feasible_->text();
}
QString GaitFeedbackBar::warningsText() const {
    return warnings_->text();
}

} // namespace gs::widgets
