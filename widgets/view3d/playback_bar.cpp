#include "widgets/view3d/playback_bar.h"

#include "widgets/view3d/playback_controller.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QToolButton>

namespace gs::widgets {

namespace {
constexpr double kSpeeds[] = {0.1, 0.25, 0.5, 1.0, 2.0, 4.0};
}

PlaybackBar::PlaybackBar(PlaybackController* controller, QWidget* parent)
    : QWidget(parent), controller_(controller) {
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(6, 2, 6, 2);
    auto button = [this](QStyle::StandardPixmap icon, const QString& tip) {
        auto* b = new QToolButton(this);
        b->setIcon(style()->standardIcon(icon));
        b->setToolTip(tip);
        b->setAutoRaise(true);
        return b;
    };
    back_ = button(QStyle::SP_MediaSeekBackward, tr("Step back one frame (,)"));
    play_ = button(QStyle::SP_MediaPlay, tr("Play / pause (Space)"));
    forward_ = button(QStyle::SP_MediaSeekForward, tr("Step forward one frame (.)"));
    play_->setObjectName("playButton");
    speed_ = new QComboBox(this);
    speed_->setToolTip(tr("Playback speed"));
    for (double s : kSpeeds)
        speed_->addItem(QStringLiteral("%1\u00d7").arg(s), s);
    speed_->setCurrentIndex(3);
    timeline_ = new QSlider(Qt::Horizontal, this);
    timeline_->setObjectName("timeline");
    timeline_->setToolTip(tr("Timeline: drag to scrub"));
    time_ = new QLabel(this);
    time_->setMinimumWidth(96);
    time_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    layout->addWidget(back_);
    layout->addWidget(play_);
    layout->addWidget(forward_);
    layout->addWidget(speed_);
    layout->addWidget(timeline_, 1);
    layout->addWidget(time_);

    connect(play_, &QToolButton::clicked, controller_, &PlaybackController::togglePlay);
    connect(back_, &QToolButton::clicked, controller_, &PlaybackController::stepBackward);
    connect(forward_, &QToolButton::clicked, controller_, &PlaybackController::stepForward);
    connect(speed_, &QComboBox::currentIndexChanged, this,
            [this](int i) { controller_->setSpeed(speed_->itemData(i).toDouble()); });
    connect(timeline_, &QSlider::sliderMoved, controller_, &PlaybackController::seek);
    connect(timeline_, &QSlider::valueChanged, this, [this](int v) {
        if (timeline_->isSliderDown() || v != controller_->frame())
            controller_->seek(v);
    });
    connect(controller_, &PlaybackController::recordingChanged, this, &PlaybackBar::syncRange);
    connect(controller_, &PlaybackController::frameChanged, this, &PlaybackBar::syncFrame);
    connect(controller_, &PlaybackController::playingChanged, this, &PlaybackBar::syncPlaying);
    connect(controller_, &PlaybackController::speedChanged, this, [this](double s) {
        for (int i = 0; i < speed_->count(); ++i)
            if (speed_->itemData(i).toDouble() == s) {
                const QSignalBlocker block(speed_);
                speed_->setCurrentIndex(i);
            }
    });
    syncRange();
    syncPlaying(controller_->isPlaying());
}

void PlaybackBar::syncRange() {
    const QSignalBlocker block(timeline_);
    timeline_->setRange(0, std::max(0, controller_->frameCount() - 1));
    syncFrame(controller_->frame());
}

void PlaybackBar::syncFrame(int frame) {
    {
        const QSignalBlocker block(timeline_);
        timeline_->setValue(frame);
    }
    const render::RecordingPtr& rec = controller_->recording();
    const double total = rec ? rec->duration_s() : 0.0;
    time_->setText(
        QStringLiteral("%1 / %2 s").arg(controller_->time_s(), 0, 'f', 2).arg(total, 0, 'f', 2));
}

void PlaybackBar::syncPlaying(bool playing) {
    play_->setIcon(style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
}

} // namespace gs::widgets
