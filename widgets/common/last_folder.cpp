#include "widgets/common/last_folder.h"

#include <QFileInfo>
#include <QHash>
#include <QPointer>
#include <QSettings>

namespace gs::widgets {

namespace {
// The GUI thread's state: the settings the app passed, and this session's folders.
QPointer<QSettings> gSettings;
QHash<QString, QString>& sessionFolders() {
    static QHash<QString, QString> folders;
    return folders;
}
QString key(const QString& kind) {
    return "folders/" + kind;
}
} // namespace

void setLastFolderSettings(QSettings* settings) {
    gSettings = settings;
}

QString lastFolder(const QString& kind) {
    QString folder = sessionFolders().value(kind);
    if (folder.isEmpty() && gSettings)
        folder = gSettings->value(key(kind)).toString();
    return folder.isEmpty() || !QFileInfo(folder).isDir() ? QString() : folder;
}

void rememberFolder(const QString& kind, const QString& fileOrFolder) {
    if (fileOrFolder.isEmpty())
        return;
    const QFileInfo info(fileOrFolder);
    const QString folder = info.isDir() ? info.absoluteFilePath() : info.absolutePath();
    sessionFolders().insert(kind, folder);
    if (gSettings)
        gSettings->setValue(key(kind), folder);
}

} // namespace gs::widgets
