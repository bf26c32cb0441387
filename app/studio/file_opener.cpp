#include "file_opener.h"

#include "campaign_window.h"
#include "evo/campaign_summary.h"
#include "project_actions.h"
#include "project_document.h"
#include "robot/robot.h"
#include "sim/model.h"
#include "widgets/common/last_folder.h"
#include "widgets/reality_gap/reality_gap_panel.h"

#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QWidget>

namespace gs::studio {

FileOpener::FileOpener(ProjectDocument* document, ProjectActions* actions,
                       widgets::RealityGapPanel* realityGap, QSettings* settings, QWidget* window)
    : QObject(window), document_(document), actions_(actions), realityGap_(realityGap),
      window_(window), datasets_(settings, "recent/datasets"), models_(settings, "recent/models"),
      recentDatasets_(new QMenu(tr("Recent &data sets"), window)),
      recentModels_(new QMenu(tr("Recent &models"), window)) {
    recentDatasets_->setObjectName("recentDatasets");
    recentModels_->setObjectName("recentModels");
    connect(recentDatasets_, &QMenu::aboutToShow, this,
            [this] { fill(recentDatasets_, datasets_, true); });
    connect(recentModels_, &QMenu::aboutToShow, this,
            [this] { fill(recentModels_, models_, false); });
}

void FileOpener::showError(const QString& title, const QString& text) {
    lastError_ = text;
    emit message(title + ": " + text);
    if (!quiet_)
        QMessageBox::warning(window_, title, text);
}

bool FileOpener::open(const QString& path) {
    const FileKindResult k = detectFileKind(path);
    switch (k.kind) {
    case FileKind::Project:
        if (!actions_->maybeSave())
            return false;
        if (actions_->openFile(k.path)) {
            widgets::rememberFolder("project", k.path);
            return true;
        }
        lastError_ = actions_->lastError();
        return false;
    case FileKind::Gait:
        if (actions_->importGait(k.path)) {
            widgets::rememberFolder("gait", k.path);
            return true;
        }
        lastError_ = actions_->lastError();
        return false;
    case FileKind::Dataset:
        return openDataset(k.path);
    case FileKind::Model:
    case FileKind::Robot:
        return openModel(k.path);
    case FileKind::CampaignSummary:
        return openCampaignSummary(k.path);
    case FileKind::Unknown:
        break;
    }
    showError(tr("Cannot open file"), k.reason);
    return false;
}

bool FileOpener::openDataset(const QString& folder) {
    QString error;
    if (!realityGap_->openDataset(folder, &error)) {
        showError(tr("Cannot open data set"), error);
        return false;
    }
    datasets_.add(folder);
    widgets::rememberFolder("dataset", QFileInfo(folder).absolutePath());
    emit datasetOpened(folder);
    return true;
}

bool FileOpener::openModel(const QString& path) {
    const FileKindResult k = detectFileKind(path);
    try {
        if (k.kind == FileKind::Robot) {
            sim::SimModel model = document_->project().model;
            model.robot = robot::loadRobot(path.toStdString());
            document_->setModel(model);
            emit message(
                tr("Robot %1 loaded from %2").arg(QString::fromStdString(model.robot.name), path));
        } else if (k.kind == FileKind::Model) {
            const sim::SimModel model = sim::loadModel(path.toStdString());
            document_->setModel(model);
            emit message(
                tr("Model %1 loaded from %2").arg(QString::fromStdString(model.name), path));
        } else {
            showError(
                tr("Cannot open model"),
                k.reason.isEmpty()
                    ? tr("%1: a %2, not a model or robot file").arg(path, fileKindName(k.kind))
                    : k.reason);
            return false;
        }
    } catch (const std::exception& e) {
        showError(tr("Cannot open model"), QString::fromStdString(e.what()));
        return false;
    }
    models_.add(path);
    widgets::rememberFolder("model", path);
    return true;
}

bool FileOpener::openCampaignSummary(const QString& path) {
    evo::CampaignSummary summary;
    try {
        summary = evo::loadCampaignSummaryCsv(path.toStdString());
    } catch (const std::exception& e) {
        showError(tr("Cannot open campaign summary"), QString::fromStdString(e.what()));
        return false;
    }
    const QString absolute = QFileInfo(path).absoluteFilePath();
    CampaignWindow* shown = nullptr;
    for (CampaignWindow* w : window_->findChildren<CampaignWindow*>())
        if (w->path() == absolute)
            shown = w;
    if (!shown)
        shown = new CampaignWindow(absolute, window_);
    shown->setSummary(summary);
    shown->show();
    shown->raise();
    shown->activateWindow();
    widgets::rememberFolder("campaign", absolute);
    emit message(
        tr("Campaign summary %1: %2 stage(s)").arg(path).arg(int(summary.stages().size())));
    return true;
}

void FileOpener::fill(QMenu* menu, const RecentList& list, bool datasets) {
    menu->clear();
    const QStringList paths = list.paths();
    for (const QString& p : paths)
        menu->addAction(QFileInfo(p).fileName(), this,
                        [this, p, datasets] { datasets ? openDataset(p) : openModel(p); })
            ->setToolTip(p);
    if (paths.isEmpty())
        menu->addAction(tr("(none)"))->setEnabled(false);
}

} // namespace gs::studio
