#pragma once
// Helpers shared by the widget tests: the bundled gaits, mouse events with buttons held (for
// drags), and golden-image comparison with a per-pixel tolerance.
#include "common/resources.h"
#include "gait/gait_file.h"
#include "render/png.h"

#include <QAbstractSpinBox>
#include <QImage>
#include <QMouseEvent>
#include <QWidget>
#include <QtTest>

#include <filesystem>
#include <string>

namespace gs::test {

inline gait::Gait handTripod() {
    return gait::loadGait(resourcePath("gaits/hand-tripod.json"));
}

/// Types `text` into a spin box as a user does: focus, select all, type, Tab away.
inline void typeInto(QAbstractSpinBox* box, const QString& text) {
    box->setFocus();
    box->selectAll();
    QTest::keyClicks(box, text);
    QTest::keyClick(box, Qt::Key_Tab);
}

/// Sends a mouse event with the given buttons held (QTest::mouseMove carries none).
inline void sendMouse(QWidget* w, QEvent::Type type, QPoint pos, Qt::MouseButton button,
                      Qt::MouseButtons buttons, Qt::KeyboardModifiers mods = Qt::NoModifier) {
    QMouseEvent e(type, QPointF(pos), w->mapToGlobal(QPointF(pos)), button, buttons, mods);
    QApplication::sendEvent(w, &e);
}

inline render::Image toImage(const QImage& source) {
    const QImage img = source.convertToFormat(QImage::Format_RGBA8888);
    render::Image out;
    out.width = img.width();
    out.height = img.height();
    out.rgba.resize(size_t(out.width) * out.height * 4);
    for (int y = 0; y < out.height; ++y)
        std::memcpy(out.rgba.data() + size_t(y) * out.width * 4, img.constScanLine(y),
                    size_t(out.width) * 4);
    return out;
}

/// Golden tolerance: a pixel differs when a channel differs by more than 12/255; at most
/// 0.5 % of the pixels may differ (font hinting and antialiasing noise).
inline constexpr int kChannelTolerance = 12;
inline constexpr double kMaxFractionOver = 0.005;

/// Compares `actual` with tests/widgets/golden/NAME.png. GS_UPDATE_GOLDEN=1 writes it instead.
/// A failed comparison writes NAME.actual.png and NAME.diff.png into GS_WIDGETS_OUTPUT_DIR.
inline bool matchesGolden(const QImage& actual, const std::string& name, std::string* why) {
    const std::string golden =
        std::string(GS_SOURCE_DIR) + "/tests/widgets/golden/" + name + ".png";
    const render::Image a = toImage(actual);
    std::string error;
    if (qEnvironmentVariableIsSet("GS_UPDATE_GOLDEN")) {
        if (!render::writePng(golden, a, &error)) {
            *why = error;
            return false;
        }
        qInfo("golden written: %s", golden.c_str());
        return true;
    }
    render::Image expected;
    if (!render::readPng(golden, &expected, &error)) {
        *why = error + " (GS_UPDATE_GOLDEN=1 regenerates it)";
        return false;
    }
    render::Image diffImage;
    const render::ImageDiff d = render::compareImages(a, expected, kChannelTolerance, &diffImage);
    if (d.within(kMaxFractionOver))
        return true;
    std::filesystem::create_directories(GS_WIDGETS_OUTPUT_DIR);
    const std::string stem = std::string(GS_WIDGETS_OUTPUT_DIR) + "/" + name;
    render::writePng(stem + ".actual.png", a, &error);
    if (!d.sizeMismatch)
        render::writePng(stem + ".diff.png", diffImage, &error);
    *why = name + ": " + std::to_string(d.pixelsOver) + " of " + std::to_string(d.pixelCount) +
           " pixels differ by more than the tolerance (max channel diff " +
           std::to_string(d.maxChannelDiff) + (d.sizeMismatch ? ", size mismatch" : "") +
           "); see " + stem + ".actual.png and .diff.png";
    return false;
}

} // namespace gs::test
