#pragma once
// A most-recently-used list of paths kept in the settings under one key ("recent/datasets",
// "recent/models"), newest first, at most ten, missing paths left out when read.
#include <QString>
#include <QStringList>

class QSettings;

namespace gs::studio {

class RecentList {
public:
    RecentList(QSettings* settings, QString key) : settings_(settings), key_(std::move(key)) {}
    void add(const QString& path);
    QStringList paths() const; ///< existing paths, newest first

private:
    QSettings* settings_;
    QString key_;
};

} // namespace gs::studio
