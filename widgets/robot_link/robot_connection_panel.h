#pragma once
// The Robot panel: connect to the robot (TCP or a serial/Bluetooth line) through
// link::RobotClient, watch the link and the joints live (table of all 18, chart of one, IMU),
// E-STOP (button and Esc, application-wide while connected), jog one joint, stream / upload /
// play the gait being edited (after the safety check, SafetyGate), and record experiments
// into a measurement data set for the reality-gap workbench (link::RecordingQueue). All link
// work is asynchronous: the GUI never waits for the robot.
#include "gait/gait.h"
#include "link/messages.h"
#include "sim/model.h"

#include <QWidget>
#include <functional>
#include <memory>
#include <optional>

class QLabel;
class QPushButton;
class QShortcut;

namespace gs::link {
class RobotClient;
class RecordingQueue;
struct Status;
} // namespace gs::link

namespace gs::widgets {

class JogControl;
class JointFeedbackTable;
class JointTraceChart;
class LinkStatusView;
class RobotAddressBar;
class RobotGaitControls;
class RobotRecordingBox;
class SafetyGate;

class RobotConnectionPanel : public QWidget {
    Q_OBJECT
public:
    explicit RobotConnectionPanel(QWidget* parent = nullptr);
    ~RobotConnectionPanel() override;

    /// The gait being edited (asked at the moment it is streamed, uploaded or recorded).
    void setGaitProvider(std::function<gait::Gait()> provider);
    /// The model the safety check simulates and whose robot the jog ranges follow.
    void setModel(const sim::SimModel& model);
    /// FEEDBACK rate asked for at the next connection (recording rows come at this rate).
    void setFeedbackRate(int hz) { feedbackRate_hz_ = hz; }

    void connectTo(const QString& url);
    void disconnectFromRobot();
    void emergencyStop();
    bool isConnected() const;
    /// "not connected", "connecting to …", "connected to Ragno at … · e-stopped", ...
    QString connectionText() const { return connectionText_; }

    link::RobotClient* client() const { return client_.get(); }
    const std::optional<link::Feedback>& lastFeedback() const { return lastFeedback_; }
    RobotAddressBar* addressBar() const { return address_; }
    LinkStatusView* linkStatus() const { return status_; }
    JointFeedbackTable* jointTable() const { return table_; }
    JointTraceChart* jointChart() const { return chart_; }
    JogControl* jog() const { return jog_; }
    RobotGaitControls* gaitControls() const { return gaitControls_; }
    RobotRecordingBox* recordingBox() const { return recording_; }
    SafetyGate* safetyGate() const { return gate_; }
    QPushButton* estopButton() const { return estop_; }
    QShortcut* estopShortcut() const { return estopKey_; }
    /// Puts the Esc = E-STOP key on `host` (a window that stays visible).
    void installEmergencyStopKey(QWidget* host);
    QLabel* imuLabel() const { return imu_; }

signals:
    void connectionChanged(bool connected, const QString& text);
    void message(const QString& text);
    /// "Open in workbench" for a recorded data set folder.
    void openDatasetRequested(const QString& folder);

private:
    QWidget* buildConnectionBox();
    QWidget* buildJointsBox();
    void setConnectionText(const QString& text);
    void clientConnected();
    void clientDisconnected(const QString& reason);
    void onFeedback(const link::Feedback& fb);
    void onStatus(const link::Status& status);
    void onCommandFinished(quint16 seq, bool ok, const QString& text);
    void refreshLive();
    void jogJoint(int joint, double offset_deg);
    void streamGait();
    void uploadGait(int slot, bool playAfter, int cycles);
    void playSlot(int slot, int cycles);
    void stopGait();
    void startRecording();
    void recordingFinished(bool complete, const QString& summary);
    void updateEnabled();
    std::optional<gait::Gait> currentGait();

    std::function<gait::Gait()> gaitProvider_;
    sim::SimModel model_;
    int feedbackRate_hz_ = 50;
    std::unique_ptr<link::RobotClient> client_;
    std::unique_ptr<link::RecordingQueue> queue_;
    QString url_;
    QString connectionText_;
    std::optional<link::Feedback> lastFeedback_;
    robot::JointArray lastRefs_deg_{};
    uint32_t firstFeedbackTime_ms_ = 0;
    bool haveFeedbackTime_ = false;
    bool feedbackDirty_ = false;
    // Streaming the edited gait: the references of one period, repeated until Stop.
    std::vector<link::JointCentideg> streamSteps_;
    bool streamingGait_ = false;
    // Upload verification: the slot to find valid in the next STATUS, then maybe PLAY.
    // The slot being uploaded; it becomes verifySlot_ only when the upload has finished, so
    // that the robot's periodic STATUS during the upload cannot be taken for the verification.
    int uploadSlot_ = -1;
    int verifySlot_ = -1;
    int playAfterVerify_cycles_ = -1;

    RobotAddressBar* address_;
    LinkStatusView* status_;
    QPushButton* estop_;
    QPushButton* clearEstop_;
    QShortcut* estopKey_ = nullptr;
    JointFeedbackTable* table_;
    JointTraceChart* chart_;
    QLabel* imu_;
    JogControl* jog_;
    RobotGaitControls* gaitControls_;
    RobotRecordingBox* recording_;
    SafetyGate* gate_;
};

} // namespace gs::widgets
