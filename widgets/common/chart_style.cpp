#include "widgets/common/chart_style.h"

#include <qcustomplot.h>

namespace gs::widgets {

QColor seriesColour(int i) {
    static const QColor colours[] = {
        QColor(31, 119, 180),  QColor(214, 39, 40), QColor(44, 160, 44),   QColor(255, 127, 14),
        QColor(148, 103, 189), QColor(140, 86, 75), QColor(227, 119, 194), QColor(23, 190, 207)};
    return colours[((i % 8) + 8) % 8];
}

void styleAxis(QCPAxis* axis) {
    axis->setBasePen(QPen(QColor(120, 120, 120)));
    axis->setTickPen(QPen(QColor(120, 120, 120)));
    axis->setSubTickPen(QPen(QColor(160, 160, 160)));
    axis->grid()->setPen(QPen(QColor(225, 225, 225), 1, Qt::SolidLine));
    axis->grid()->setSubGridVisible(false);
    axis->setLabelColor(QColor(60, 60, 60));
    axis->setTickLabelColor(QColor(80, 80, 80));
}

} // namespace gs::widgets
