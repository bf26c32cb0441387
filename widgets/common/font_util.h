#pragma once
// Scaling a font whether it was given in points or in pixels.
#include <QFont>

#include <algorithm>

namespace gs::widgets {

inline QFont scaledFont(QFont f, double factor) {
    if (f.pointSizeF() > 0)
        f.setPointSizeF(f.pointSizeF() * factor);
    else if (f.pixelSize() > 0)
        f.setPixelSize(std::max(1, int(f.pixelSize() * factor + 0.5)));
    return f;
}

} // namespace gs::widgets
