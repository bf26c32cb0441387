#include "widgets/robot_link/safety_gate.h"

#include "safety/gait_safety.h"

#include <QMessageBox>
#include <QPushButton>
#include <QtConcurrent>

namespace gs::widgets {

SafetyGate::SafetyGate(QWidget* dialogParent)
    : QObject(dialogParent), dialogParent_(dialogParent),
      confirmer_([dialogParent](const QString& action, const safety::SafetyReport& r) {
          return askWithDialog(dialogParent, action, r);
      }) {
    connect(&watcher_, &QFutureWatcher<safety::SafetyReport>::finished, this,
            &SafetyGate::finished);
}

bool SafetyGate::check(const QString& action, const gait::Gait& gait, const sim::SimModel& model,
                       std::function<void()> send) {
    if (watcher_.isRunning())
        return false;
    action_ = action;
    send_ = std::move(send);
    emit checkingChanged(true);
    emit message(tr("Safety check of \"%1\" before %2\u2026")
                     .arg(QString::fromStdString(gait.name), action));
    watcher_.setFuture(QtConcurrent::run([gait, model] { return safety::checkGait(gait, model); }));
    return true;
}

void SafetyGate::finished() {
    last_ = watcher_.result();
    emit checkingChanged(false);
    std::function<void()> send = std::move(send_);
    send_ = nullptr;
    const QString name = QString::fromStdString(last_->gaitName);
    if (last_->passes()) {
        emit message(tr("Safety check of \"%1\" passed (%2 warning(s))")
                         .arg(name)
                         .arg(last_->warnings().size()));
        send();
        return;
    }
    const safety::SafetyReport report = *last_;
    if (confirmer_ && confirmer_(action_, report)) {
        emit message(tr("Safety check of \"%1\" FAILED (%2 error(s)): overridden, %3 anyway")
                         .arg(name)
                         .arg(report.errors().size())
                         .arg(action_));
        send();
        return;
    }
    emit message(tr("Safety check of \"%1\" failed (%2 error(s)): %3 cancelled")
                     .arg(name)
                     .arg(report.errors().size())
                     .arg(action_));
}

bool SafetyGate::askWithDialog(QWidget* parent, const QString& action,
                               const safety::SafetyReport& report) {
    QMessageBox box(parent);
    box.setIcon(QMessageBox::Warning);
    box.setWindowTitle(tr("Gait failed the safety check"));
    QString reasons;
    for (const safety::Finding& f : report.errors())
        reasons += "<li>" + QString::fromStdString(f.message).toHtmlEscaped() + "</li>";
    box.setText(tr("<b>\"%1\" failed the safety check in the simulator.</b><ul>%2</ul>"
                   "Sending it (%3) may damage the robot or make it fall.")
                    .arg(QString::fromStdString(report.gaitName).toHtmlEscaped(), reasons, action));
    box.setDetailedText(QString::fromStdString(safety::reportText(report)));
    QPushButton* override = box.addButton(tr("Override and send"), QMessageBox::DestructiveRole);
    QPushButton* cancel = box.addButton(QMessageBox::Cancel);
    box.setDefaultButton(cancel);
    box.exec();
    return box.clickedButton() == override;
}

} // namespace gs::widgets
