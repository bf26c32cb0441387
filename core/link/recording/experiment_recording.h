#pragma once
// Records one planned experiment from the robot into a data set folder, asynchronously (for the
// studio; the CLI runs the event loop until finished()): STOP, the setup (SET_SETUP on a
// simulated robot, or the operator: setupNeeded() then continueAfterSetup()), a rest in the
// neutral pose, then the references streamed at 10 Hz, row by row as the link delivers them
// (ident::ExperimentRecorder). t = 0 is the first FEEDBACK that applied the first reference;
// each row carries the references the robot applied (FEEDBACK.refSeq). A link lost on the way
// keeps the rows that arrived; the experiment stays marked incomplete.
#include "ident/dataset_recorder.h"
#include "link/recording/recording_plan.h"
#include "link/recording/row_assembler.h"
#include "link/transport/robot_client.h"

#include <QObject>
#include <QTimer>
#include <map>
#include <memory>
#include <string>

namespace gs::link {

struct RecordOptions {
    std::string folder;
    bool overwrite = false;
    double rest_s = 0.5;      // neutral pose, at rest, before t = 0
    bool manualSetup = false; // the operator sets the robot up (robots without SET_SETUP)
    std::string robotId = "ragno-v1";
    std::string description; // dataset.json description when the file is new
};

struct RecordOutcome {
    std::string id;
    size_t rows = 0;
    bool complete = false;
    /// The experiment never started (robot refused the setup, the CSV exists without
    /// `overwrite`, ...): nothing was recorded.
    bool startFailed = false;
    std::string message; // why it is incomplete or did not start
    std::string csvPath;
};

class ExperimentRecording : public QObject {
    Q_OBJECT
public:
    ExperimentRecording(RobotClient& client, PlannedExperiment plan, RecordOptions options,
                        QObject* parent = nullptr);
    ~ExperimentRecording() override;

    void start();
    /// The operator has put the robot where setupNeeded() asked.
    void continueAfterSetup();
    /// Ends now (kept rows, marked incomplete) with `reason`; finished() follows at once.
    void cancel(const std::string& reason);

    bool isFinished() const { return finished_; }
    const RecordOutcome& outcome() const { return outcome_; }
    const PlannedExperiment& plan() const { return plan_; }

Q_SIGNALS:
    /// manualSetup: put the robot on the stand (`stand`) or the floor, neutral pose.
    void setupNeeded(bool stand);
    /// Experiment time reached, s, of the plan's duration.
    void progress(double t_s, double duration_s);
    void finished();

private:
    enum class Phase { Idle, Stopping, SettingUp, WaitingForOperator, Resting, Streaming, Done };
    void sendCommand(uint16_t seq, Phase phase);
    void onCommandFinished(quint16 seq, bool ok, const QString& message);
    void afterSetup();
    void beginStreaming();
    void onFeedback(const Feedback& fb);
    void append(const std::vector<RecordedRow>& rows);
    void failStart(const std::string& message);
    void end(const std::string& message);

    RobotClient& client_;
    PlannedExperiment plan_;
    RecordOptions options_;
    RecordOutcome outcome_;
    Phase phase_ = Phase::Idle;
    uint16_t pendingSeq_ = 0;
    bool finished_ = false;
    std::unique_ptr<ident::ExperimentRecorder> recorder_;
    std::unique_ptr<RowAssembler> rows_;
    std::map<uint16_t, robot::JointArray> ours_; // SET_REFS of this experiment, by seq
    bool started_ = false;
    uint32_t t0_ms_ = 0;
    double lastT_ = -1;
    std::string writeError_;
    QTimer timer_; // rest, then the deadline of the stream
    QTimer commandTimeout_;
    std::vector<QMetaObject::Connection> streamConnections_;
};

} // namespace gs::link
