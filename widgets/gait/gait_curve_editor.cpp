#include "widgets/gait/gait_curve_editor.h"

#include "render/robot_scene.h"
#include "widgets/gait/gait_edit_model.h"
#include "widgets/gait/gait_edits.h"

#include <QKeyEvent>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace gs::widgets {

GaitCurveEditor::GaitCurveEditor(GaitEditModel* model, QWidget* parent)
    : QWidget(parent), model_(model) {
    setFocusPolicy(Qt::StrongFocus);
    connect(model_, &GaitEditModel::changed, this, [this] {
        column_ = std::clamp(column_, 0, model_->gait().steps - 1);
        updateGeometry();
        update();
    });
}

QSize GaitCurveEditor::sizeHint() const {
    return {kLabelWidth + model_->gait().steps * kCell + 10, kHeader + 6 * kRow + 6};
}

double GaitCurveEditor::yFor(int leg, double v) const {
    const double top = kHeader + leg * kRow + 6, bottom = kHeader + (leg + 1) * kRow - 6;
    return bottom - (v - kMin) / (kMax - kMin) * (bottom - top);
}

double GaitCurveEditor::valueAt(int leg, int y) const {
    const double top = kHeader + leg * kRow + 6, bottom = kHeader + (leg + 1) * kRow - 6;
    return kMin + (bottom - y) / (bottom - top) * (kMax - kMin);
}

QPointF GaitCurveEditor::point(int joint, int column) const {
    const gait::Gait& g = model_->gait();
    return {kLabelWidth + column * kCell + kCell / 2.0, yFor(joint / 3, g.refs_deg[column][joint])};
}

void GaitCurveEditor::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), Qt::white);
    const gait::Gait& g = model_->gait();
    if (g.encoding != gait::Encoding::Continuous)
        return;
    const int right = kLabelWidth + g.steps * kCell;
    for (int c = 0; c < g.steps; ++c)
        p.drawText(QRect(kLabelWidth + c * kCell, 4, kCell, kHeader - 6), Qt::AlignCenter,
                   QString::number(c + 1));
    const Qt::PenStyle styles[3] = {Qt::SolidLine, Qt::DashLine, Qt::DotLine};
    for (int leg = 0; leg < robot::kLegs; ++leg) {
        const QRect row(kLabelWidth, kHeader + leg * kRow, right - kLabelWidth, kRow);
        if (!gait::isFreeLeg(g.rules, leg))
            p.fillRect(row, QColor(228, 228, 228));
        if (g.rules.periodic && g.cycleLength < g.steps)
            p.fillRect(QRect(kLabelWidth + g.cycleLength * kCell, row.top(),
                             (g.steps - g.cycleLength) * kCell, kRow),
                       QColor(240, 240, 240, 180));
        p.setPen(QColor(215, 215, 215));
        p.drawRect(row);
        p.drawLine(QPointF(row.left(), yFor(leg, 0)), QPointF(row.right(), yFor(leg, 0)));
        const render::Rgba c = render::legColour(leg);
        p.setPen(QColor(40, 40, 40));
        p.drawText(QRect(4, row.top(), kLabelWidth - 8, kRow), Qt::AlignVCenter,
                   tr("Leg %1").arg(leg + 1));
        for (int j = 0; j < 3; ++j) {
            QPainterPath path;
            for (int col = 0; col < g.steps; ++col) {
                const QPointF pt = point(leg * 3 + j, col);
                col == 0 ? path.moveTo(pt) : path.lineTo(pt);
            }
            p.setPen(QPen(QColor::fromRgbF(c.r, c.g, c.b), 1.8, styles[j]));
            p.drawPath(path);
        }
    }
    const QPointF cursor = point(joint_, column_);
    p.setPen(QPen(QColor(20, 90, 210), 2));
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(cursor, 5, 5);
    p.drawText(QRectF(cursor.x() + 6, cursor.y() - 18, 120, 16), Qt::AlignLeft,
               QStringLiteral("%1 \u00b0").arg(g.refs_deg[column_][joint_], 0, 'f', 1));
}

void GaitCurveEditor::change(int joint, int column, double value, int stroke) {
    gait::Gait g = model_->gait();
    if (setReference(g, joint, column, value))
        model_->edit(tr("Set joint %1 at step %2").arg(joint).arg(column + 1), g, stroke);
}

void GaitCurveEditor::mousePressEvent(QMouseEvent* event) {
    const QPoint pos = event->position().toPoint();
    const int column = (pos.x() - kLabelWidth) / kCell;
    const int leg = (pos.y() - kHeader) / kRow;
    const gait::Gait& g = model_->gait();
    if (pos.x() < kLabelWidth || pos.y() < kHeader || column >= g.steps || leg >= robot::kLegs)
        return;
    int best = leg * 3;
    for (int j = 0; j < 3; ++j)
        if (std::abs(point(leg * 3 + j, column).y() - pos.y()) <
            std::abs(point(best, column).y() - pos.y()))
            best = leg * 3 + j;
    joint_ = best;
    column_ = column;
    stroke_ = model_->newStroke();
    update();
}

void GaitCurveEditor::mouseMoveEvent(QMouseEvent* event) {
    if (stroke_ == 0)
        return;
    change(joint_, column_, std::round(valueAt(joint_ / 3, event->position().toPoint().y())),
           stroke_);
}

void GaitCurveEditor::mouseReleaseEvent(QMouseEvent*) {
    stroke_ = 0;
}

void GaitCurveEditor::keyPressEvent(QKeyEvent* event) {
    const gait::Gait& g = model_->gait();
    const double step = (event->modifiers() & Qt::ShiftModifier) ? 5.0 : 1.0;
    switch (event->key()) {
    case Qt::Key_Left:
        column_ = std::max(0, column_ - 1);
        break;
    case Qt::Key_Right:
        column_ = std::min(g.steps - 1, column_ + 1);
        break;
    case Qt::Key_Up:
        joint_ = std::max(0, joint_ - 1);
        break;
    case Qt::Key_Down:
        joint_ = std::min(robot::kJoints - 1, joint_ + 1);
        break;
    case Qt::Key_Plus:
    case Qt::Key_Equal:
        change(joint_, column_, g.refs_deg[column_][joint_] + step, 0);
        break;
    case Qt::Key_Minus:
        change(joint_, column_, g.refs_deg[column_][joint_] - step, 0);
        break;
    default:
        QWidget::keyPressEvent(event);
        return;
    }
    update();
}

} // namespace gs::widgets
