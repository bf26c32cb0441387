#pragma once
// Opens a file where it belongs, whatever its kind (file_kind.h): a project replaces the open
// one (asking to save first), a gait joins the gait list, a data set opens in the Reality gap
// dock, a model or robot file becomes the project's model, a campaign summary opens in its own
// window with the campaign chart (campaign_window.h). Drops on the main window, the File menu's
// "Open model or robot" and "Open campaign summary", the command line and the recent lists all
// come here, so every path validates the same way and shows the same messages. Remembers
// recent data sets and models.
#include "file_kind.h"
#include "recent_list.h"

#include <QObject>

class QMenu;
class QSettings;
class QWidget;

namespace gs::widgets {
class RealityGapPanel;
}

namespace gs::studio {

class ProjectActions;
class ProjectDocument;

class FileOpener : public QObject {
    Q_OBJECT
public:
    FileOpener(ProjectDocument* document, ProjectActions* actions,
               widgets::RealityGapPanel* realityGap, QSettings* settings, QWidget* window);

    /// Opens `path` by its kind; false (message shown) for a bad file or an unknown kind.
    bool open(const QString& path);
    bool openDataset(const QString& folder);
    /// A model file (gaitstudio-model) or a robot file (gaitstudio-robot, replaces the robot
    /// of the project's model).
    bool openModel(const QString& path);
    /// A campaign summary CSV (evolve --summary, fig14) in its window, raised.
    bool openCampaignSummary(const QString& path);

    QMenu* recentDatasetsMenu() const { return recentDatasets_; }
    QMenu* recentModelsMenu() const { return recentModels_; }
    QStringList recentDatasets() const { return datasets_.paths(); }
    QStringList recentModels() const { return models_.paths(); }

    /// Dialogs are suppressed (tests, --screenshot); errors are still returned and recorded.
    void setQuiet(bool quiet) { quiet_ = quiet; }
    QString lastError() const { return lastError_; }

signals:
    void message(const QString& text);
    void datasetOpened(const QString& folder);

private:
    void showError(const QString& title, const QString& text);
    void fill(QMenu* menu, const RecentList& list, bool datasets);

    ProjectDocument* document_;
    ProjectActions* actions_;
    widgets::RealityGapPanel* realityGap_;
    QWidget* window_;
    RecentList datasets_, models_;
    QMenu* recentDatasets_;
    QMenu* recentModels_;
    bool quiet_ = false;
    QString lastError_;
};

} // namespace gs::studio
