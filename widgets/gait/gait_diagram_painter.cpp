#include "widgets/gait/gait_diagram_painter.h"
#include "widgets/common/font_util.h"

#include "render/robot_scene.h"
#include "robot/leg_states.h"

#include <QCoreApplication>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>

namespace gs::widgets {

namespace {

QColor qcolour(const render::Rgba& c) {
    return QColor::fromRgbF(c.r, c.g, c.b, c.a);
}

const char* const kLegNames[robot::kLegs] = {"R1", "R2", "R3", "L1", "L2", "L3"};

void paintBackgrounds(QPainter& p, const gait::Gait& g, const GaitDiagramLayout& l) {
    for (int c = 0; c < g.steps; ++c) {
        const bool repeated = g.rules.periodic && c >= g.cycleLength;
        for (int leg = 0; leg < robot::kLegs; ++leg) {
            const QRect r = l.cellRect(leg, c).adjusted(1, 1, 0, 0);
            if (repeated)
                p.fillRect(r, QColor(246, 246, 246));
            else if (g.cellRole(leg, c) == gait::CellRole::DerivedByRule)
                p.fillRect(r, QColor(222, 222, 222));
        }
        if (!repeated && g.supportCount(c) < 3) {
            QBrush hatch(QColor(200, 40, 40, 120), Qt::BDiagPattern);
            p.fillRect(l.columnRect(c).adjusted(1, 1, 0, 0), hatch);
        }
    }
}

void paintGrid(QPainter& p, const gait::Gait& g, const GaitDiagramLayout& l) {
    p.setPen(QColor(210, 210, 210));
    for (int c = 0; c <= g.steps; ++c) {
        const int x = l.labelWidth + c * l.cellWidth;
        p.drawLine(x, l.headerHeight, x, l.gridBottom());
    }
    for (int leg = 0; leg <= robot::kLegs; ++leg) {
        const int y = l.headerHeight + leg * l.rowHeight;
        p.drawLine(l.labelWidth, y, l.labelWidth + g.steps * l.cellWidth, y);
    }
}

void paintHeader(QPainter& p, const gait::Gait& g, const GaitDiagramLayout& l) {
    QFont small = p.font();
    small = scaledFont(small, 0.85);
    p.setFont(small);
    p.setPen(QColor(90, 90, 90));
    for (int c = 0; c < g.steps; ++c) {
        const QRect r(l.labelWidth + c * l.cellWidth, l.headerHeight - 18, l.cellWidth, 16);
        p.drawText(r, Qt::AlignCenter, QString::number(c + 1));
    }
    // The periodic part: a bracket over columns 0..L-1 and a line where the cycle ends.
    const int period = g.period();
    const int x0 = l.labelWidth + 2, x1 = l.labelWidth + period * l.cellWidth - 2;
    p.setPen(QPen(QColor(30, 90, 170), 1.6));
    p.drawLine(x0, 12, x1, 12);
    p.drawLine(x0, 12, x0, 18);
    p.drawLine(x1, 12, x1, 18);
    const QString label = g.rules.periodic
                              ? QObject::tr("cycle L = %1 (%2 s)")
                                    .arg(period)
                                    .arg(period * g.controlPeriod_s, 0, 'f', 1)
                              : QObject::tr("whole grid repeats (%1 steps)").arg(period);
    const int textWidth = p.fontMetrics().horizontalAdvance(label) + 10;
    const QRect labelRect((x0 + x1) / 2 - textWidth / 2, 2, textWidth, 16);
    p.fillRect(labelRect, QColor(255, 255, 255));
    p.drawText(labelRect, Qt::AlignCenter, label);
    if (g.rules.periodic && period < g.steps) {
        p.setPen(QPen(QColor(30, 90, 170), 2.0, Qt::DashLine));
        p.drawLine(x1 + 2, l.headerHeight - 2, x1 + 2, l.gridBottom());
    }
}

void paintLabels(QPainter& p, const gait::Gait& g, const GaitDiagramLayout& l) {
    QFont bold = p.font();
    bold.setBold(true);
    for (int leg = 0; leg < robot::kLegs; ++leg) {
        const QRect row(4, l.headerHeight + leg * l.rowHeight, l.labelWidth - 8, l.rowHeight);
        p.setPen(Qt::NoPen);
        p.setBrush(qcolour(render::legColour(leg)));
        p.drawRoundedRect(QRect(row.left(), row.top() + 8, 5, row.height() - 16), 2, 2);
        p.setPen(QColor(40, 40, 40));
        p.setFont(bold);
        p.drawText(row.adjusted(10, 0, 0, -14), Qt::AlignVCenter | Qt::AlignLeft,
                   QObject::tr("Leg %1").arg(leg + 1));
        QFont normal = p.font();
        normal.setBold(false);
        p.setFont(normal);
        p.setPen(QColor(110, 110, 110));
        const gait::LegDerivation d = gait::legDerivation(g.rules, leg);
        const QString sub =
            d.source < 0 ? QString(kLegNames[leg])
                         : QStringLiteral("%1 \u2190 %2").arg(kLegNames[leg]).arg(d.source + 1);
        p.drawText(row.adjusted(10, 16, 0, 0), Qt::AlignVCenter | Qt::AlignLeft, sub);
    }
}

void paintCells(QPainter& p, const gait::Gait& g, const GaitDiagramLayout& l) {
    QFont f = p.font();
    f.setBold(true);
    p.setFont(f);
    for (int leg = 0; leg < robot::kLegs; ++leg) {
        // Foot height: low while supporting, raised while in transfer.
        QPainterPath line;
        for (int c = 0; c < g.steps; ++c) {
            const int s = g.states[leg][c];
            const int y = robot::isSupport(s) ? l.footGroundY(leg) : l.footLiftedY(leg);
            const int xa = l.labelWidth + c * l.cellWidth + 3;
            const int xb = xa + l.cellWidth - 6;
            if (c == 0)
                line.moveTo(xa, y);
            else
                line.lineTo(xa, y);
            line.lineTo(xb, y);
        }
        p.setPen(QPen(qcolour(render::legColour(leg)), 1.6));
        p.setBrush(Qt::NoBrush);
        p.drawPath(line);
        for (int c = 0; c < g.steps; ++c) {
            const int s = g.states[leg][c];
            const bool repeated = g.rules.periodic && c >= g.cycleLength;
            p.setOpacity(repeated ? 0.35 : 1.0);
            const bool support = robot::isSupport(s);
            p.setPen(QPen(support ? QColor(10, 10, 10) : QColor(150, 150, 150), 1.0));
            p.setBrush(support ? QColor(20, 20, 20) : QColor(214, 214, 214));
            const int r = l.circleRadius();
            p.drawEllipse(l.circleCentre(leg, c), r, r);
            p.setPen(support ? Qt::white : QColor(50, 50, 50));
            const QPoint ctr = l.circleCentre(leg, c);
            p.drawText(QRect(ctr.x() - r, ctr.y() - r, 2 * r, 2 * r), Qt::AlignCenter,
                       QString::number(s));
        }
        p.setOpacity(1.0);
    }
}

void paintFooter(QPainter& p, const gait::Gait& g, const GaitDiagramLayout& l) {
    QFont small = p.font();
    small.setBold(false);
    small = scaledFont(small, 0.85);
    p.setFont(small);
    p.setPen(QColor(90, 90, 90));
    p.drawText(QRect(4, l.gridBottom() + 2, l.labelWidth - 8, l.footerHeight),
               Qt::AlignVCenter | Qt::AlignLeft, QObject::tr("support"));
    for (int c = 0; c < g.steps; ++c) {
        const int n = g.supportCount(c);
        p.setPen(n < 3 ? QColor(190, 30, 30) : QColor(90, 90, 90));
        p.drawText(
            QRect(l.labelWidth + c * l.cellWidth, l.gridBottom() + 2, l.cellWidth, l.footerHeight),
            Qt::AlignCenter, QString::number(n));
    }
}

void paintSelection(QPainter& p, const gait::Gait& g, const GaitDiagramLayout& l,
                    const GaitDiagramState& s) {
    if (s.selectionFirst >= 0) {
        const int a = std::min(s.selectionFirst, s.selectionLast);
        const int b = std::min(std::max(s.selectionFirst, s.selectionLast), g.steps - 1);
        const QRect r = l.columnRect(a).united(l.columnRect(b)).adjusted(0, -20, 0, 0);
        p.fillRect(r, QColor(40, 110, 220, 38));
        p.setPen(QPen(QColor(40, 110, 220, 140), 1));
        p.setBrush(Qt::NoBrush);
        p.drawRect(r.adjusted(0, 0, -1, -1));
    }
    if (s.cursorColumn >= 0 && s.cursorColumn < g.steps) {
        p.setPen(QPen(s.hasFocus ? QColor(20, 90, 210) : QColor(120, 150, 200), 2));
        p.setBrush(Qt::NoBrush);
        p.drawRect(l.cellRect(s.cursorLeg, s.cursorColumn).adjusted(2, 2, -2, -2));
    }
}

void paintLegend(QPainter& p, const GaitDiagramLayout& l) {
    const int x = l.gridRight() + 24, top = l.headerHeight;
    QFont f = p.font();
    f.setBold(false);
    f = scaledFont(f, 0.9);
    p.setFont(f);
    int y = top + 4;
    auto row = [&](auto drawIcon, const QString& text) {
        drawIcon(QRect(x, y, 22, 18));
        p.setPen(QColor(70, 70, 70));
        p.drawText(QRect(x + 30, y, l.legendWidth - 30, 18), Qt::AlignVCenter, text);
        y += 24;
    };
    row(
        [&](QRect r) {
            p.setPen(Qt::NoPen);
            p.setBrush(QColor(20, 20, 20));
            p.drawEllipse(r.center(), 8, 8);
        },
        QObject::tr("support (states 0, 1, 5)"));
    row(
        [&](QRect r) {
            p.setPen(QColor(150, 150, 150));
            p.setBrush(QColor(214, 214, 214));
            p.drawEllipse(r.center(), 8, 8);
        },
        QObject::tr("transfer (states 2, 3, 4)"));
    row([&](QRect r) { p.fillRect(r, QBrush(QColor(200, 40, 40, 140), Qt::BDiagPattern)); },
        QObject::tr("fewer than 3 legs in support"));
    row([&](QRect r) { p.fillRect(r, QColor(222, 222, 222)); },
        QObject::tr("derived by a rule (not editable)"));
    row([&](QRect r) { p.fillRect(r, QColor(244, 244, 244)); },
        QObject::tr("beyond the cycle (repeats)"));
    p.setPen(QColor(120, 120, 120));
    const QStringList hints = {
        QObject::tr("Click: next state, drag: paint"), QObject::tr("0-5: set state, arrows: move"),
        QObject::tr("Header: select steps"), QObject::tr("Ctrl+C / Ctrl+V, Ins, Del, Ctrl+D"),
        QObject::tr("L: end the cycle here, Ctrl+Z: undo")};
    y += 6;
    for (const QString& hint : hints) {
        p.drawText(QRect(x, y, l.legendWidth, 16), Qt::AlignVCenter, hint);
        y += 16;
    }
}

} // namespace

void paintGaitDiagram(QPainter& p, const gait::Gait& g, const GaitDiagramLayout& l,
                      const GaitDiagramState& s) {
    p.setRenderHint(QPainter::Antialiasing, true);
    p.fillRect(QRect(0, 0, l.width(), l.height()), Qt::white);
    if (g.encoding != gait::Encoding::Discrete)
        return;
    paintBackgrounds(p, g, l);
    paintGrid(p, g, l);
    paintHeader(p, g, l);
    paintLabels(p, g, l);
    paintCells(p, g, l);
    paintFooter(p, g, l);
    paintSelection(p, g, l, s);
    if (l.legendWidth > 0)
        paintLegend(p, l);
}

} // namespace gs::widgets
