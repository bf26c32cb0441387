#pragma once
// What a file handed to the studio is (dropped on the window, given on the command line): a
// project, a gait, a measurement data set (its folder or its dataset.json), a model or a robot
// description. Decided by the name (`.gaitstudio`, `dataset.json`, a folder holding one) and,
// for other JSON files, by their "format" key; the loaders then validate as the menus do.
#include <QString>

namespace gs::studio {

enum class FileKind { Project, Gait, Dataset, Model, Robot, Unknown };

struct FileKindResult {
    FileKind kind = FileKind::Unknown;
    QString path;   ///< the file, or for a data set its folder
    QString reason; ///< why the kind is Unknown (names the file and what it holds)
};

FileKindResult detectFileKind(const QString& path);
QString fileKindName(FileKind kind); ///< "project", "gait", "data set", "model", "robot"

} // namespace gs::studio
