#include "widgets/robot_link/joint_feedback_table.h"

#include "gait/validation.h"

#include <QHeaderView>
#include <cmath>
#include <limits>

namespace gs::widgets {

namespace {
constexpr int kRefColumn = 0, kMeasuredColumn = 1, kErrorColumn = 2;
} // namespace

JointFeedbackTable::JointFeedbackTable(QWidget* parent) : QTableWidget(robot::kJoints, 3, parent) {
    setObjectName("jointTable");
    setHorizontalHeaderLabels({tr("ref \u00b0"), tr("measured \u00b0"), tr("error \u00b0")});
    QStringList rows;
    for (int j = 0; j < robot::kJoints; ++j)
        rows << QString::fromStdString(gait::jointLabel(j));
    setVerticalHeaderLabels(rows);
    setEditTriggers(NoEditTriggers);
    setSelectionBehavior(SelectRows);
    setSelectionMode(SingleSelection);
    verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 4);
    horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    for (int j = 0; j < robot::kJoints; ++j)
        for (int c = 0; c < 3; ++c) {
            auto* item = new QTableWidgetItem;
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            setItem(j, c, item);
        }
    clearValues();
}

void JointFeedbackTable::showJoints(const robot::JointArray& refs,
                                    const robot::JointArray& measured) {
    for (int j = 0; j < robot::kJoints; ++j) {
        item(j, kRefColumn)->setText(QString::number(refs[j], 'f', 1));
        item(j, kMeasuredColumn)->setText(QString::number(measured[j], 'f', 1));
        const double error = measured[j] - refs[j];
        item(j, kErrorColumn)->setText(QString::number(error, 'f', 1));
        item(j, kErrorColumn)
            ->setForeground(std::abs(error) > 5 ? QColor(200, 40, 40)
                                                : palette().color(QPalette::Text));
    }
    ++updates_;
}

void JointFeedbackTable::clearValues() {
    for (int j = 0; j < robot::kJoints; ++j)
        for (int c = 0; c < 3; ++c)
            item(j, c)->setText(QStringLiteral("\u2014"));
}

double JointFeedbackTable::measuredShown(int joint) const {
    bool ok = false;
    const double v = item(joint, kMeasuredColumn)->text().toDouble(&ok);
    return ok ? v : std::numeric_limits<double>::quiet_NaN();
}

} // namespace gs::widgets
