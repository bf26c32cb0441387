#include "widgets/view3d/playback_controller.h"

#include <algorithm>
#include <cmath>

namespace gs::widgets {

PlaybackController::PlaybackController(QObject* parent) : QObject(parent) {
    timer_.setInterval(16);
    timer_.setTimerType(Qt::PreciseTimer);
    connect(&timer_, &QTimer::timeout, this, &PlaybackController::tick);
}

double PlaybackController::time_s() const {
    return recording_ && !recording_->empty() ? recording_->frames[frame_].t_s : 0.0;
}

void PlaybackController::setRecording(render::RecordingPtr recording) {
    recording_ = std::move(recording);
    const int n = frameCount();
    frame_ = n > 0 ? std::clamp(frame_, 0, n - 1) : 0;
    if (n > 0)
        playTime_s_ = std::min(playTime_s_, recording_->duration_s());
    emit recordingChanged();
    emit frameChanged(frame_);
}

void PlaybackController::play() {
    if (isPlaying())
        return;
    clock_.start();
    timer_.start();
    emit playingChanged(true);
}

void PlaybackController::pause() {
    if (!isPlaying())
        return;
    timer_.stop();
    emit playingChanged(false);
}

void PlaybackController::togglePlay() {
    isPlaying() ? pause() : play();
}

void PlaybackController::seek(int frame) {
    const int n = frameCount();
    if (n == 0)
        return;
    frame_ = ((frame % n) + n) % n;
    playTime_s_ = frame_ * recording_->period_s;
    emit frameChanged(frame_);
}

void PlaybackController::stepForward() {
    pause();
    seek(frame_ + 1);
}

void PlaybackController::stepBackward() {
    pause();
    seek(frame_ - 1);
}

void PlaybackController::setSpeed(double factor) {
    const double s = std::clamp(factor, kMinSpeed, kMaxSpeed);
    if (s == speed_)
        return;
    speed_ = s;
    emit speedChanged(speed_);
}

void PlaybackController::tick() {
    const int n = frameCount();
    const double elapsed_s = clock_.restart() * 1e-3;
    if (n < 2)
        return;
    const double length_s = recording_->duration_s() + recording_->period_s;
    playTime_s_ = std::fmod(playTime_s_ + elapsed_s * speed_, length_s);
    const int frame = std::clamp(static_cast<int>(playTime_s_ / recording_->period_s), 0, n - 1);
    if (frame != frame_) {
        frame_ = frame;
        emit frameChanged(frame_);
    }
}

} // namespace gs::widgets
