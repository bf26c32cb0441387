#include "project_document.h"

#include "common/atomic_file.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSettings>

namespace gs::studio {

namespace {
constexpr int kMaxRecentProjects = 8;
const char* kRecentKey = "recentProjects";
const char* kOriginKey = "autosaveOrigin";
} // namespace

ProjectDocument::ProjectDocument(QSettings* settings, QString autosaveDir, QObject* parent)
    : QObject(parent), settings_(settings), autosaveDir_(std::move(autosaveDir)) {
    project_ = defaultProject();
    autosave_.setInterval(3 * 60 * 1000);
    connect(&autosave_, &QTimer::timeout, this, &ProjectDocument::autosaveNow);
    autosave_.start();
}

ProjectDocument::~ProjectDocument() {
    QFile::remove(autosavePath());
}

QString ProjectDocument::autosavePath() const {
    return autosaveDir_.isEmpty() ? QString() : autosaveDir_ + "/autosave.gaitstudio";
}

QString ProjectDocument::displayName() const {
    return path_.isEmpty() ? QString::fromStdString(project_.name)
                           : QFileInfo(path_).completeBaseName();
}

void ProjectDocument::replace(Project project, const QString& path) {
    project_ = std::move(project);
    if (path_ != path) {
        path_ = path;
        emit pathChanged(path_);
    }
    emit projectReplaced();
}

void ProjectDocument::setModified(bool modified) {
    if (modified_ == modified)
        return;
    modified_ = modified;
    emit modifiedChanged(modified_);
}

void ProjectDocument::newProject() {
    replace(defaultProject(), {});
    setModified(false);
}

void ProjectDocument::open(const QString& path) {
    Project loaded = loadProject(path.toStdString()); // throws before anything changes
    replace(std::move(loaded), QFileInfo(path).absoluteFilePath());
    setModified(false);
    addRecent(path_);
}

void ProjectDocument::saveAs(const QString& path) {
    const QString absolute = QFileInfo(path).absoluteFilePath();
    saveProject(project_, absolute.toStdString());
    if (path_ != absolute) {
        path_ = absolute;
        emit pathChanged(path_);
    }
    setModified(false);
    addRecent(path_);
    QFile::remove(autosavePath());
}

void ProjectDocument::save() {
    saveAs(path_);
}

void ProjectDocument::setGait(int index, const gait::Gait& gait) {
    if (index < 0 || index >= int(project_.gaits.size()) || project_.gaits[index] == gait)
        return;
    project_.gaits[index] = gait;
    setModified(true);
    emit gaitsChanged();
}

int ProjectDocument::addGait(const gait::Gait& gait) {
    project_.gaits.push_back(gait);
    project_.currentGait = int(project_.gaits.size()) - 1;
    setModified(true);
    emit gaitsChanged();
    return project_.currentGait;
}

void ProjectDocument::setCurrentGait(int index) {
    if (index < 0 || index >= int(project_.gaits.size()) || index == project_.currentGait)
        return;
    project_.currentGait = index;
    setModified(true);
    emit gaitsChanged();
}

void ProjectDocument::setModel(const sim::SimModel& model) {
    project_.model = model;
    setModified(true);
    emit modelChanged();
}

void ProjectDocument::addEvolution(const EvolutionRecord& record) {
    project_.evolution.push_back(record);
    setModified(true);
    emit evolutionChanged();
}

void ProjectDocument::addDataset(const QString& path) {
    const std::string p = QFileInfo(path).absoluteFilePath().toStdString();
    for (const std::string& d : project_.datasets)
        if (d == p)
            return;
    project_.datasets.push_back(p);
    setModified(true);
    emit datasetsChanged();
}

void ProjectDocument::addIdentification(const IdentificationRecord& record) {
    project_.identification.push_back(record);
    setModified(true);
}

QStringList ProjectDocument::recentFiles() const {
    return settings_ ? settings_->value(kRecentKey).toStringList() : QStringList();
}

void ProjectDocument::addRecent(const QString& path) {
    if (!settings_)
        return;
    QStringList recent = recentFiles();
    recent.removeAll(path);
    recent.prepend(path);
    while (recent.size() > kMaxRecentProjects)
        recent.removeLast();
    settings_->setValue(kRecentKey, recent);
}

void ProjectDocument::autosaveNow() {
    if (!modified_ || autosavePath().isEmpty())
        return;
    QDir().mkpath(autosaveDir_);
    try {
        writeFileAtomically(autosavePath().toStdString(),
                            projectToText(project_, QFileInfo(path_).absolutePath().toStdString()));
        if (settings_)
            settings_->setValue(kOriginKey, path_);
        if (!autosaveError_.isEmpty()) {
            autosaveError_.clear();
            emit autosaveRecovered();
        }
    } catch (const std::exception& e) {
        // Retried at the next interval; the user hears of it now (the previous autosave copy,
        // if any, is unchanged).
        autosaveError_ = tr("Autosave failed: %1").arg(QString::fromStdString(e.what()));
        emit autosaveFailed(autosaveError_);
    }
}

QString ProjectDocument::recoverableAutosave() const {
    const QString p = autosavePath();
    return !p.isEmpty() && QFile::exists(p) ? p : QString();
}

void ProjectDocument::recover(const QString& autosavePath) {
    Project loaded = loadProject(autosavePath.toStdString());
    const QString origin = settings_ ? settings_->value(kOriginKey).toString() : QString();
    replace(std::move(loaded), origin);
    setModified(true);
}

} // namespace gs::studio
