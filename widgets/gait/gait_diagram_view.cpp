#include "widgets/gait/gait_diagram_view.h"

#include "widgets/gait/gait_diagram_painter.h"

#include <QPainter>

#include <algorithm>

namespace gs::widgets {

GaitDiagramView::GaitDiagramView(QWidget* parent) : QWidget(parent) {
    setMinimumHeight(120);
}

void GaitDiagramView::setGait(const gait::Gait& gait) {
    gait_ = gait;
    has_ = true;
    update();
}

void GaitDiagramView::clear() {
    has_ = false;
    update();
}

QSize GaitDiagramView::sizeHint() const {
    GaitDiagramLayout l;
    l.legendWidth = 0;
    l.steps = has_ ? gait_.steps : 16;
    return {l.width(), l.height()};
}

void GaitDiagramView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), Qt::white);
    if (!has_)
        return;
    if (gait_.encoding != gait::Encoding::Discrete) {
        p.drawText(rect(), Qt::AlignCenter,
                   tr("Continuous gait: %1 steps of 18 joint references").arg(gait_.steps));
        return;
    }
    GaitDiagramLayout l;
    l.legendWidth = 0;
    l.steps = gait_.steps;
    const double scale =
        std::min({1.0, double(width()) / l.width(), double(height()) / l.height()});
    p.scale(scale, scale);
    GaitDiagramState s;
    s.cursorColumn = -1;
    paintGaitDiagram(p, gait_, l, s);
}

} // namespace gs::widgets
