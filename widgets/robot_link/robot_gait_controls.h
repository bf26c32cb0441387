#pragma once
// What to do with the gait being edited on the robot: stream it (SET_REFS at 10 Hz, repeated
// until Stop), upload it into a slot (progress, verified by the robot), play a slot, stop.
#include <QWidget>

class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace gs::widgets {

class RobotGaitControls : public QWidget {
    Q_OBJECT
public:
    explicit RobotGaitControls(QWidget* parent = nullptr);

    void setUploadProgress(int chunksDone, int chunkCount);
    void setMessage(const QString& text);
    QString message() const;
    /// Busy: a check or an upload is running, so nothing else is started.
    void setBusy(bool busy);
    void setSlotCount(int slots);

    QPushButton* streamButton() const { return stream_; }
    QPushButton* uploadButton() const { return upload_; }
    QPushButton* playButton() const { return play_; }
    QPushButton* stopButton() const { return stop_; }
    QProgressBar* uploadBar() const { return bar_; }

signals:
    void streamRequested();
    void uploadRequested(int slot);
    void playRequested(int slot, int cycles); // cycles 0: until Stop
    void stopRequested();

private:
    QSpinBox* slot_;
    QSpinBox* cycles_;
    QPushButton *stream_, *upload_, *play_, *stop_;
    QProgressBar* bar_;
    QLabel* message_;
};

} // namespace gs::widgets
