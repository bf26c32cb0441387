#pragma once
// `gaitstudio --screenshot FILE.png`: waits until the first simulation of the current gait is
// on screen (or a timeout), stops playback at a fixed time so that the image is reproducible,
// and writes a grab of the whole main window.
#include <QString>

namespace gs::studio {

class MainWindow;

/// Returns 0 on success, 1 (with a message on stderr) on failure.
int takeScreenshot(MainWindow& window, const QString& path, int timeout_ms = 30000);

} // namespace gs::studio
