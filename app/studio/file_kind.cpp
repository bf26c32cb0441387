#include "file_kind.h"

#include "common/json_util.h"
#include "evo/campaign_summary.h"
#include "gait/gait_file.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QObject>

namespace gs::studio {

namespace {

constexpr qint64 kMaxSniff = 64 * 1024 * 1024; // a project with long histories is a few MB

// A CSV file is a campaign summary when its first line is the summary's header.
FileKindResult detectCsvKind(const QString& path, FileKindResult r) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        r.reason = QObject::tr("%1: cannot be read (%2)").arg(path, file.errorString());
        return r;
    }
    const QByteArray first = file.readLine(4096).trimmed();
    if (evo::isCampaignSummaryHeader(first.toStdString()))
        r.kind = FileKind::CampaignSummary;
    else
        r.reason = QObject::tr("%1: a CSV file that is not a campaign summary (its first line "
                               "is not the header gaitstudio-cli evolve --summary and fig14 "
                               "write: stage,evaluations,runs,mean_best_fitness,...)")
                       .arg(path);
    return r;
}

} // namespace

QString fileKindName(FileKind kind) {
    switch (kind) {
    case FileKind::Project:
        return QObject::tr("project");
    case FileKind::Gait:
        return QObject::tr("gait");
    case FileKind::Dataset:
        return QObject::tr("data set");
    case FileKind::Model:
        return QObject::tr("model");
    case FileKind::Robot:
        return QObject::tr("robot");
    case FileKind::CampaignSummary:
        return QObject::tr("campaign summary");
    case FileKind::Unknown:
        break;
    }
    return QObject::tr("unknown");
}

FileKindResult detectFileKind(const QString& path) {
    const QFileInfo info(path);
    FileKindResult r;
    r.path = info.absoluteFilePath();
    if (!info.exists()) {
        r.reason = QObject::tr("%1: no such file or folder").arg(path);
        return r;
    }
    if (info.isDir()) {
        if (QFileInfo(QDir(r.path).filePath("dataset.json")).isFile()) {
            r.kind = FileKind::Dataset;
        } else {
            r.reason = QObject::tr("%1: a folder without dataset.json is not a measurement data "
                                   "set")
                           .arg(path);
        }
        return r;
    }
    if (info.fileName() == "dataset.json") {
        r.kind = FileKind::Dataset;
        r.path = info.absolutePath();
        return r;
    }
    if (info.suffix() == "gaitstudio") {
        r.kind = FileKind::Project;
        return r;
    }
    if (info.suffix().compare("csv", Qt::CaseInsensitive) == 0)
        return detectCsvKind(path, r);
    if (info.suffix().compare("json", Qt::CaseInsensitive) != 0) {
        r.reason = QObject::tr("%1: not a file Gait Studio opens (a .gaitstudio project, a gait, "
                               "model or robot .json file, a data-set folder or a campaign "
                               "summary .csv)")
                       .arg(path);
        return r;
    }
    QFile file(path);
    if (info.size() > kMaxSniff || !file.open(QIODevice::ReadOnly)) {
        r.reason =
            QObject::tr("%1: cannot be read (%2)")
                .arg(path, info.size() > kMaxSniff ? QObject::tr("too large") : file.errorString());
        return r;
    }
    const Json doc = Json::parse(file.readAll().toStdString(), nullptr, false);
    if (doc.is_discarded() || !doc.is_object()) {
        r.reason = QObject::tr("%1: not a JSON object").arg(path);
        return r;
    }
    const std::string format =
        doc.contains("format") && doc["format"].is_string() ? doc["format"].get<std::string>() : "";
    if (format == gait::kGaitFormat)
        r.kind = FileKind::Gait;
    else if (format == "gaitstudio-model")
        r.kind = FileKind::Model;
    else if (format == "gaitstudio-robot")
        r.kind = FileKind::Robot;
    else if (format == "gaitstudio-project")
        r.kind = FileKind::Project;
    else if (format == "gait-measurements") {
        r.kind = FileKind::Dataset;
        r.path = info.absolutePath();
    } else
        r.reason = QObject::tr("%1: format \"%2\" is not one Gait Studio opens (expected "
                               "gaitstudio-gait, gaitstudio-model, gaitstudio-robot or "
                               "gaitstudio-project)")
                       .arg(path, QString::fromStdString(format));
    return r;
}

} // namespace gs::studio
