#include "recent_list.h"

#include <QFileInfo>
#include <QSettings>

namespace gs::studio {

namespace {
constexpr int kMaxRecent = 10;
}

void RecentList::add(const QString& path) {
    if (!settings_ || path.isEmpty())
        return;
    const QString absolute = QFileInfo(path).absoluteFilePath();
    QStringList list = settings_->value(key_).toStringList();
    list.removeAll(absolute);
    list.prepend(absolute);
    while (list.size() > kMaxRecent)
        list.removeLast();
    settings_->setValue(key_, list);
}

QStringList RecentList::paths() const {
    QStringList out;
    if (!settings_)
        return out;
    for (const QString& p : settings_->value(key_).toStringList())
        if (QFileInfo::exists(p))
            out << p;
    return out;
}

} // namespace gs::studio
