#pragma once
// Geometry of the gait diagram (paper Figs. 4 and 13): a row per leg, a column per control
// step, a header with step numbers and the cycle bracket, a footer with legs in support.
#include <QPoint>
#include <QRect>

namespace gs::widgets {

struct GaitDiagramLayout {
    int labelWidth = 70;
    int headerHeight = 42;
    int rowHeight = 40;
    int cellWidth = 34;
    int footerHeight = 24;
    int steps = 16;

    int legendWidth = 230;

    int gridRight() const { return labelWidth + steps * cellWidth; }
    int width() const { return gridRight() + 16 + legendWidth; }
    int height() const { return headerHeight + 6 * rowHeight + footerHeight + 4; }
    int gridBottom() const { return headerHeight + 6 * rowHeight; }

    QRect columnRect(int column) const {
        return {labelWidth + column * cellWidth, headerHeight, cellWidth, 6 * rowHeight};
    }
    QRect cellRect(int leg, int column) const {
        return {labelWidth + column * cellWidth, headerHeight + leg * rowHeight, cellWidth,
                rowHeight};
    }
    QPoint circleCentre(int leg, int column) const {
        return {labelWidth + column * cellWidth + cellWidth / 2,
                headerHeight + leg * rowHeight + 16};
    }
    int circleRadius() const { return 11; }
    /// Foot-height line of a leg row: y when lifted and when on the ground.
    int footLiftedY(int leg) const { return headerHeight + leg * rowHeight + 31; }
    int footGroundY(int leg) const { return headerHeight + leg * rowHeight + 37; }

    /// Column under x (-1 outside the grid).
    int columnAt(int x) const {
        const int c = (x - labelWidth) / cellWidth;
        return x < labelWidth || c >= steps ? -1 : c;
    }
    /// Leg under y (-1 outside the rows).
    int legAt(int y) const {
        const int leg = (y - headerHeight) / rowHeight;
        return y < headerHeight || leg >= 6 ? -1 : leg;
    }
    bool inHeader(const QPoint& p) const { return p.y() < headerHeight && p.x() >= labelWidth; }
};

} // namespace gs::widgets
