#include "screenshot.h"

#include "main_window.h"
#include "widgets/gait/gait_editor_panel.h"
#include "widgets/gait/live_simulator.h"
#include "widgets/reality_gap/reality_gap_panel.h"
#include "widgets/reality_gap/reality_gap_runner.h"
#include "widgets/view3d/playback_controller.h"
#include "widgets/view3d/robot_view_panel.h"

#include <QApplication>
#include <QDeadlineTimer>
#include <QImage>
#include <QPixmap>
#include <QThread>

#include <cstdio>

namespace gs::studio {

int takeScreenshot(MainWindow& window, const QString& path, int timeout_ms) {
    QDeadlineTimer deadline(timeout_ms);
    while (!deadline.hasExpired() &&
           (!window.hasShownRecording() || window.gaitPanel()->simulator()->busy() ||
            window.realityGapPanel()->runner()->isBusy())) {
        QApplication::processEvents(QEventLoop::AllEvents, 50);
        QThread::msleep(10);
    }
    widgets::PlaybackController* playback = window.robotPanel()->playback();
    playback->pause();
    playback->seek(int(1.3 / 0.02)); // t = 1.3 s: mid-stride, trails drawn
    for (int i = 0; i < 5; ++i)
        QApplication::processEvents();
    const QImage image = window.grab().toImage();
    if (image.isNull() || !image.save(path)) {
        std::fprintf(stderr, "gaitstudio: cannot write the screenshot %s\n", qPrintable(path));
        return 1;
    }
    if (!window.hasShownRecording())
        std::fprintf(stderr, "gaitstudio: warning: the simulation was not ready in time\n");
    std::printf("%s\n", qPrintable(path));
    return 0;
}

} // namespace gs::studio
