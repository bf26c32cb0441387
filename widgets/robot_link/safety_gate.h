#pragma once
// The safety check in front of the robot: before the Robot panel uploads, streams or plays a
// gait, the check (core/safety) runs on a worker thread; a gait that fails it is sent only if
// the operator chooses "Override and send" in a dialog listing the reasons. Tests inject the
// confirmer instead of the modal dialog.
#include "gait/gait.h"
#include "safety/safety_report.h"
#include "sim/model.h"

#include <QFutureWatcher>
#include <QObject>
#include <functional>
#include <optional>

class QWidget;

namespace gs::widgets {

class SafetyGate : public QObject {
    Q_OBJECT
public:
    /// Asked when a gait fails the check; true sends it anyway. `action`: "upload", ...
    using Confirmer = std::function<bool(const QString& action, const safety::SafetyReport&)>;

    /// Dialogs are parented to `dialogParent`.
    explicit SafetyGate(QWidget* dialogParent);
    void setConfirmer(Confirmer confirmer) { confirmer_ = std::move(confirmer); }

    /// Checks `gait` on `model` off the GUI thread; then, on the GUI thread, calls `send` if
    /// the gait passed or the operator overrode the check. False if a check is still running.
    bool check(const QString& action, const gait::Gait& gait, const sim::SimModel& model,
               std::function<void()> send);
    bool isChecking() const { return watcher_.isRunning(); }
    const std::optional<safety::SafetyReport>& lastReport() const { return last_; }

    /// The modal dialog: reasons, "Override and send" or "Cancel" (the default).
    static bool askWithDialog(QWidget* parent, const QString& action,
                              const safety::SafetyReport& report);

signals:
    void checkingChanged(bool checking);
    void message(const QString& text);

private:
    void finished();

    QWidget* dialogParent_;
    Confirmer confirmer_;
    QFutureWatcher<safety::SafetyReport> watcher_;
    QString action_;
    std::function<void()> send_;
    std::optional<safety::SafetyReport> last_;
};

} // namespace gs::widgets
