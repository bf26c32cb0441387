#pragma once
// The open project: the Project value, its file path and unsaved-changes state; New, Open,
// Save and Save As (atomic), recent files, and autosave with crash recovery. Opening a broken
// file throws gs::InputError and leaves the project in memory untouched. One object, passed
// down by the app (no singleton).
#include "project.h"

#include <QObject>
#include <QStringList>
#include <QTimer>

class QSettings;

namespace gs::studio {

class ProjectDocument : public QObject {
    Q_OBJECT
public:
    /// `settings` keeps recent files (not owned); `autosaveDir` receives autosave copies.
    ProjectDocument(QSettings* settings, QString autosaveDir, QObject* parent = nullptr);
    ~ProjectDocument() override; ///< a clean shutdown removes the autosave copy

    const Project& project() const { return project_; }
    QString path() const { return path_; }
    QString displayName() const;
    bool isModified() const { return modified_; }

    void newProject(); ///< the default project (bundled Ragno, hand tripod)
    /// Throws gs::InputError (file, key, value) without changing the open project.
    void open(const QString& path);
    /// Throws std::runtime_error naming the path if the file cannot be written.
    void saveAs(const QString& path);
    void save(); ///< requires a path

    // Edits (each marks the project modified).
    void setGait(int index, const gait::Gait& gait);
    int addGait(const gait::Gait& gait); ///< returns its index, which becomes current
    void setCurrentGait(int index);
    void setModel(const sim::SimModel& model);
    void addEvolution(const EvolutionRecord& record);
    void addDataset(const QString& path);
    void addIdentification(const IdentificationRecord& record);

    QStringList recentFiles() const;
    /// Autosave file left by a session that did not end cleanly ("" if none).
    QString recoverableAutosave() const;
    /// Loads the autosave copy as an unsaved project (keeps its original path if known).
    void recover(const QString& autosavePath);
    void setAutosaveInterval(int ms) { autosave_.setInterval(ms); }
    /// Writes the autosave copy if the project is modified. A failure emits autosaveFailed()
    /// (and is retried at the next interval); the next success emits autosaveRecovered().
    void autosaveNow();
    QString autosavePath() const;
    /// Why the last autosave failed ("" after a success).
    QString autosaveError() const { return autosaveError_; }

signals:
    void projectReplaced(); ///< new, open or recover: everything changed
    void gaitsChanged();
    void modelChanged();
    void evolutionChanged();
    void datasetsChanged();
    void modifiedChanged(bool modified);
    void pathChanged(const QString& path);
    /// The autosave copy could not be written: `message` names the file and the reason.
    void autosaveFailed(const QString& message);
    void autosaveRecovered();

private:
    void replace(Project project, const QString& path);
    void setModified(bool modified);
    void addRecent(const QString& path);

    Project project_;
    QString path_;
    bool modified_ = false;
    QSettings* settings_;
    QString autosaveDir_;
    QTimer autosave_;
    QString autosaveError_;
};

} // namespace gs::studio
