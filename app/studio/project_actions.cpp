#include "project_actions.h"

#include "gait/gait_file.h"
#include "project_document.h"
#include "widgets/common/last_folder.h"

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QStyle>
#include <QWidget>

namespace gs::studio {

namespace {
const QString kProjectFilter = QObject::tr("Gait Studio projects (*.gaitstudio)");
const QString kGaitFilter = QObject::tr("Gait files (*.json)");
/// The last folder used for `kind` with a trailing slash, or "" (the dialog's default).
QString folderFor(const QString& kind) {
    const QString f = widgets::lastFolder(kind);
    return f.isEmpty() ? f : f + "/";
}
} // namespace

ProjectActions::ProjectActions(ProjectDocument* document, QWidget* window)
    : QObject(window), document_(document), window_(window) {
    auto make = [this](const QString& text, QKeySequence key, const QString& tip) {
        auto* a = new QAction(text, this);
        a->setShortcut(key);
        a->setStatusTip(tip);
        a->setToolTip(tip);
        return a;
    };
    new_ = make(tr("&New project"), QKeySequence::New, tr("Start from the bundled Ragno"));
    open_ = make(tr("&Open\u2026"), QKeySequence::Open, tr("Open a .gaitstudio project"));
    save_ = make(tr("&Save"), QKeySequence::Save, tr("Save the project"));
    saveAs_ = make(tr("Save &As\u2026"), QKeySequence::SaveAs, tr("Save under a new name"));
    importGait_ = make(tr("&Import gait\u2026"), QKeySequence(Qt::CTRL | Qt::Key_I),
                       tr("Add a gait file to the project"));
    exportGait_ = make(tr("&Export gait\u2026"), QKeySequence(Qt::CTRL | Qt::Key_E),
                       tr("Write the current gait to a gait file"));
    new_->setIcon(window->style()->standardIcon(QStyle::SP_FileIcon));
    open_->setIcon(window->style()->standardIcon(QStyle::SP_DialogOpenButton));
    save_->setIcon(window->style()->standardIcon(QStyle::SP_DialogSaveButton));
    recent_ = new QMenu(tr("Open &recent"), window);
    connect(recent_, &QMenu::aboutToShow, this, &ProjectActions::fillRecent);

    connect(new_, &QAction::triggered, this, [this] {
        if (maybeSave())
            document_->newProject();
    });
    connect(open_, &QAction::triggered, this, [this] {
        if (!maybeSave())
            return;
        const QString path = QFileDialog::getOpenFileName(
            window_, tr("Open project"), widgets::lastFolder("project"), kProjectFilter);
        if (!path.isEmpty() && openFile(path))
            widgets::rememberFolder("project", path);
    });
    connect(save_, &QAction::triggered, this, &ProjectActions::save);
    connect(saveAs_, &QAction::triggered, this, &ProjectActions::saveAs);
    connect(importGait_, &QAction::triggered, this, [this] {
        const QString path = QFileDialog::getOpenFileName(window_, tr("Import gait"),
                                                          widgets::lastFolder("gait"), kGaitFilter);
        if (!path.isEmpty() && importGait(path))
            widgets::rememberFolder("gait", path);
    });
    connect(exportGait_, &QAction::triggered, this, [this] {
        const QString path = QFileDialog::getSaveFileName(
            window_, tr("Export gait"), folderFor("gait") + "gait.json", kGaitFilter);
        if (path.isEmpty())
            return;
        widgets::rememberFolder("gait", path);
        const auto& p = document_->project();
        try {
            gait::saveGait(p.gaits[p.currentGait], path.toStdString());
            emit message(tr("Gait written to %1").arg(path));
        } catch (const std::exception& e) {
            showError(tr("Export gait"), QString::fromStdString(e.what()));
        }
    });
}

void ProjectActions::showError(const QString& title, const QString& text) {
    lastError_ = text;
    emit message(title + ": " + text);
    if (!quiet_)
        QMessageBox::warning(window_, title, text);
}

bool ProjectActions::maybeSave() {
    if (!document_->isModified() || quiet_)
        return true;
    const auto answer = QMessageBox::warning(
        window_, tr("Unsaved changes"),
        tr("The project \"%1\" has unsaved changes. Save them?").arg(document_->displayName()),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Cancel)
        return false;
    return answer == QMessageBox::Discard || save();
}

bool ProjectActions::openFile(const QString& path) {
    try {
        document_->open(path);
        emit message(tr("Opened %1").arg(path));
        return true;
    } catch (const std::exception& e) {
        showError(tr("Cannot open project"), QString::fromStdString(e.what()));
        return false;
    }
}

bool ProjectActions::saveTo(const QString& path) {
    try {
        document_->saveAs(path);
        emit message(tr("Saved %1").arg(document_->path()));
        return true;
    } catch (const std::exception& e) {
        showError(tr("Cannot save project"), QString::fromStdString(e.what()));
        return false;
    }
}

bool ProjectActions::save() {
    return document_->path().isEmpty() ? saveAs() : saveTo(document_->path());
}

bool ProjectActions::saveAs() {
    const QString path = QFileDialog::getSaveFileName(
        window_, tr("Save project"),
        folderFor("project") + document_->displayName() + ".gaitstudio", kProjectFilter);
    if (!path.isEmpty())
        widgets::rememberFolder("project", path);
    return !path.isEmpty() && saveTo(path.endsWith(".gaitstudio") ? path : path + ".gaitstudio");
}

bool ProjectActions::importGait(const QString& path) {
    try {
        document_->addGait(gait::loadGait(path.toStdString()));
        emit message(tr("Imported %1").arg(path));
        return true;
    } catch (const std::exception& e) {
        showError(tr("Cannot import gait"), QString::fromStdString(e.what()));
        return false;
    }
}

void ProjectActions::fillRecent() {
    recent_->clear();
    const QStringList files = document_->recentFiles();
    for (const QString& f : files)
        recent_
            ->addAction(QFileInfo(f).fileName(), this,
                        [this, f] {
                            if (maybeSave())
                                openFile(f);
                        })
            ->setToolTip(f);
    if (files.isEmpty())
        recent_->addAction(tr("(none)"))->setEnabled(false);
}

} // namespace gs::studio
