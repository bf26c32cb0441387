#pragma once
// Plays a Recording in real time (times a speed factor 0.1x..4x), looping; single steps and
// seeking for the timeline. Emits the frame to show; knows nothing about drawing.
#include "render/robot_recording.h"

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

namespace gs::widgets {

class PlaybackController : public QObject {
    Q_OBJECT
public:
    explicit PlaybackController(QObject* parent = nullptr);

    /// Keeps the current time (clamped) so that a re-simulated gait plays on smoothly.
    void setRecording(render::RecordingPtr recording);
    const render::RecordingPtr& recording() const { return recording_; }

    bool isPlaying() const { return timer_.isActive(); }
    double speed() const { return speed_; }
    int frame() const { return frame_; }
    int frameCount() const { return recording_ ? static_cast<int>(recording_->frames.size()) : 0; }
    double time_s() const;

    static constexpr double kMinSpeed = 0.1;
    static constexpr double kMaxSpeed = 4.0;

public slots:
    void play();
    void pause();
    void togglePlay();
    void stepForward();
    void stepBackward();
    void seek(int frame);
    void setSpeed(double factor);

signals:
    void frameChanged(int frame);
    void playingChanged(bool playing);
    void recordingChanged();
    void speedChanged(double factor);

private:
    void tick();

    render::RecordingPtr recording_;
    QTimer timer_;
    QElapsedTimer clock_;
    double speed_ = 1.0;
    double playTime_s_ = 0; // continuous time, wraps at the recording's end
    int frame_ = 0;
};

} // namespace gs::widgets
