#include "widgets/gait/gait_list_panel.h"

#include <QListWidget>
#include <QSignalBlocker>
#include <QVBoxLayout>

namespace gs::widgets {

GaitListPanel::GaitListPanel(QWidget* parent) : QWidget(parent), list_(new QListWidget(this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(list_);
    list_->setObjectName("gaitList");
    list_->setWordWrap(true);
    list_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    list_->setSpacing(2);
    list_->setToolTip(tr("The gaits of the project; select one to edit and simulate it"));
    connect(list_, &QListWidget::currentRowChanged, this, &GaitListPanel::currentChanged);
}

void GaitListPanel::setGaits(const std::vector<gait::Gait>& gaits, int current) {
    const QSignalBlocker block(list_);
    list_->clear();
    for (const gait::Gait& g : gaits) {
        const QString name = QString::fromStdString(g.name.empty() ? "Untitled gait" : g.name);
        auto* item = new QListWidgetItem(QStringLiteral("%1\n%2 \u00b7 %3 \u00b7 %4 steps")
                                             .arg(name, gait::encodingName(g.encoding),
                                                  QString::fromStdString(gait::rulesText(g.rules)))
                                             .arg(g.period()),
                                         list_);
        item->setToolTip(QString::fromStdString(g.notes));
    }
    list_->setCurrentRow(current);
}

int GaitListPanel::current() const {
    return list_->currentRow();
}

} // namespace gs::widgets
