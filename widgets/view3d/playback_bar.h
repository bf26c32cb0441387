#pragma once
// Transport controls for a PlaybackController: play/pause, single step back and forward,
// a speed selector (0.1x..4x) and a timeline scrubber with the time shown.
#include <QWidget>

class QComboBox;
class QLabel;
class QSlider;
class QToolButton;

namespace gs::widgets {

class PlaybackController;

class PlaybackBar : public QWidget {
    Q_OBJECT
public:
    explicit PlaybackBar(PlaybackController* controller, QWidget* parent = nullptr);

    QToolButton* playButton() const { return play_; }
    QSlider* timeline() const { return timeline_; }
    QComboBox* speedBox() const { return speed_; }

private:
    void syncRange();
    void syncFrame(int frame);
    void syncPlaying(bool playing);

    PlaybackController* controller_;
    QToolButton* play_;
    QToolButton* back_;
    QToolButton* forward_;
    QComboBox* speed_;
    QSlider* timeline_;
    QLabel* time_;
};

} // namespace gs::widgets
