#pragma once
// The project's gaits as a list (name, encoding, cycle); selecting one makes it current.
#include "gait/gait.h"

#include <QWidget>

#include <vector>

class QListWidget;

namespace gs::widgets {

class GaitListPanel : public QWidget {
    Q_OBJECT
public:
    explicit GaitListPanel(QWidget* parent = nullptr);
    void setGaits(const std::vector<gait::Gait>& gaits, int current);
    int current() const;
    QListWidget* list() const { return list_; }

signals:
    void currentChanged(int index);

private:
    QListWidget* list_;
};

} // namespace gs::widgets
