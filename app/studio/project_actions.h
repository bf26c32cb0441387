#pragma once
// The File menu's behaviour: New, Open, Save, Save As, recent files, gait import/export, and
// the unsaved-changes prompt. Errors (a broken project or gait file, a folder that cannot be
// written) are shown in a dialog naming what is wrong; the project in memory stays as it was.
#include <QObject>

class QAction;
class QMenu;
class QWidget;

namespace gs::studio {

class ProjectDocument;

class ProjectActions : public QObject {
    Q_OBJECT
public:
    ProjectActions(ProjectDocument* document, QWidget* window);

    QAction* newAction() const { return new_; }
    QAction* openAction() const { return open_; }
    QAction* saveAction() const { return save_; }
    QAction* saveAsAction() const { return saveAs_; }
    QAction* importGaitAction() const { return importGait_; }
    QAction* exportGaitAction() const { return exportGait_; }
    QMenu* recentMenu() const { return recent_; }

    /// Asks to save unsaved changes; false if the user cancelled.
    bool maybeSave();
    /// Opens a project; on error shows a dialog and returns false (nothing changes).
    bool openFile(const QString& path);
    bool saveTo(const QString& path);
    bool importGait(const QString& path);
    /// Dialogs are suppressed (tests); errors are still returned and recorded.
    void setQuiet(bool quiet) { quiet_ = quiet; }
    QString lastError() const { return lastError_; }

signals:
    void message(const QString& text);

private:
    void fillRecent();
    void showError(const QString& title, const QString& text);
    bool save();
    bool saveAs();

    ProjectDocument* document_;
    QWidget* window_;
    QAction *new_, *open_, *save_, *saveAs_, *importGait_, *exportGait_;
    QMenu* recent_;
    bool quiet_ = false;
    QString lastError_;
};

} // namespace gs::studio
