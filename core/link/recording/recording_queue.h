#pragma once
// Records planned experiments one after another into one data set folder (the studio's Robot
// panel; the CLI loops itself). Stops at the first experiment that does not complete: the link
// or the disk failed, and going on would only add more incomplete experiments.
#include "link/recording/experiment_recording.h"

#include <QObject>
#include <memory>
#include <vector>

namespace gs::link {

class RecordingQueue : public QObject {
    Q_OBJECT
public:
    RecordingQueue(RobotClient& client, std::vector<PlannedExperiment> plans, RecordOptions options,
                   QObject* parent = nullptr);

    void start();
    void cancel();
    /// Forwards to the experiment waiting for its setup (setupNeeded()).
    void continueAfterSetup();

    bool isRunning() const { return current_ != nullptr; }
    int count() const { return static_cast<int>(plans_.size()); }
    const std::vector<RecordOutcome>& outcomes() const { return outcomes_; }
    /// Every planned experiment recorded complete.
    bool complete() const;
    const RecordOptions& options() const { return options_; }

Q_SIGNALS:
    void experimentStarted(int index, const QString& id);
    /// Share of the whole plan done, 0..1, by experiment time.
    void progress(double fraction);
    void setupNeeded(const QString& id, bool stand);
    /// All done, or stopped; `summary` for people.
    void finished(bool complete, const QString& summary);

private:
    void startNext();
    void experimentFinished();

    RobotClient& client_;
    std::vector<PlannedExperiment> plans_;
    RecordOptions options_;
    std::vector<RecordOutcome> outcomes_;
    std::unique_ptr<ExperimentRecording> current_;
    size_t next_ = 0;
    double total_s_ = 0, done_s_ = 0;
};

} // namespace gs::link
