#pragma once
// The folder a file dialog starts in: the last one used for that kind of file ("project",
// "gait", "dataset", "model", "export-png", ...). The app hands over its settings once
// (setLastFolderSettings); without settings the folders are remembered for the session only.
#include <QString>

class QSettings;

namespace gs::widgets {

void setLastFolderSettings(QSettings* settings);
/// The last folder used for `kind`; empty (the dialog's default) if none yet.
QString lastFolder(const QString& kind);
/// Remembers the folder of `fileOrFolder` (a folder is kept as it is) for `kind`.
void rememberFolder(const QString& kind, const QString& fileOrFolder);

} // namespace gs::widgets
