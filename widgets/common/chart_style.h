#pragma once
// The look the evolution charts share (QCustomPlot): the series palette and the grey axes.
#include <QColor>

class QCPAxis;

namespace gs::widgets {

/// The i-th series colour (eight, then again).
QColor seriesColour(int i);
/// Grey base line, ticks and labels, a light grid without sub-grid.
void styleAxis(QCPAxis* axis);

} // namespace gs::widgets
