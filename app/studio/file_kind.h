#pragma once
// What a file handed to the studio is (dropped on the window, given on the command line): a
// project, a gait, a measurement data set (its folder or its dataset.json), a model, a robot
// description or a campaign summary (the CSV of gaitstudio-cli evolve --summary or fig14).
// Decided by the name (`.gaitstudio`, `dataset.json`, a folder holding one), for other JSON
// files by their "format" key and for CSV files by their header line; the loaders then
// validate as the menus do.
#include <QString>

namespace gs::studio {

enum class FileKind { Project, Gait, Dataset, Model, Robot, CampaignSummary, Unknown };

struct FileKindResult {
    FileKind kind = FileKind::Unknown;
    QString path;   ///< the file, or for a data set its folder
    QString reason; ///< why the kind is Unknown (names the file and what it holds)
};

FileKindResult detectFileKind(const QString& path);
/// "project", "gait", "data set", "model", "robot", "campaign summary"
QString fileKindName(FileKind kind);

} // namespace gs::studio
