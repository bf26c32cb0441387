#pragma once
// The studio's main window: it only arranges the panels in docks, builds the menus, toolbar
// and status bar, and connects the panels to the one ProjectDocument it is given. Files dropped
// on it open by kind (FileOpener).
#include <QMainWindow>

class QDialog;
class QLabel;
class QMenu;
class QPlainTextEdit;
class QSettings;

namespace gs::widgets {
class FitnessChart;
class GaitEditorPanel;
class GaitListPanel;
class RealityGapPanel;
class RobotConnectionPanel;
class RobotViewPanel;
enum class ViewBackend;
} // namespace gs::widgets

namespace gs::studio {

class EvolutionDock;
class FileOpener;
class ProjectDocument;
class ProjectActions;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    MainWindow(ProjectDocument* document, QSettings* settings, widgets::ViewBackend backend,
               QWidget* parent = nullptr);

    widgets::RobotViewPanel* robotPanel() const { return robot_; }
    widgets::GaitEditorPanel* gaitPanel() const { return gait_; }
    EvolutionDock* evolutionDock() const { return evolution_; }
    widgets::RealityGapPanel* realityGapPanel() const { return realityGap_; }
    widgets::RobotConnectionPanel* robotConnectionPanel() const { return robotConnection_; }
    ProjectActions* projectActions() const { return actions_; }
    /// Opens files by kind: drops, "Open model or robot", the recent lists.
    FileOpener* fileOpener() const { return opener_; }
    /// Shows the Help window "helpWindow" (the guide) or "shortcutsWindow" (one of each).
    QDialog* showHelpWindow(const QString& objectName);
    void restoreLayout();
    void resetLayout();
    /// Shows and raises the dock with this object name; the reality gap compares its data set.
    bool raiseDock(const QString& objectName);
    /// True once the first simulation of the current gait has been shown.
    bool hasShownRecording() const { return shownRecording_; }

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dragMoveEvent(QDragMoveEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    QDockWidget* addPanel(QWidget* panel, const QString& title, const QString& name,
                          Qt::DockWidgetArea area);
    void buildMenus();
    void buildStatusBar();
    void projectReplaced();
    void updateTitle();
    void showModelName();
    void log(const QString& message);
    void connectRealityGap();
    void connectRobotConnection();

    ProjectDocument* document_;
    QSettings* settings_;
    ProjectActions* actions_;
    FileOpener* opener_;
    widgets::RobotViewPanel* robot_;
    widgets::GaitEditorPanel* gait_;
    widgets::GaitListPanel* gaits_;
    EvolutionDock* evolution_;
    widgets::RealityGapPanel* realityGap_;
    widgets::RobotConnectionPanel* robotConnection_;
    QPlainTextEdit* messages_;
    QMenu* viewMenu_ = nullptr;
    QLabel* modelLabel_;
    QLabel* robotLabel_;
    QLabel* jobsLabel_;
    QByteArray defaultState_;
    bool shownRecording_ = false;
};

} // namespace gs::studio
