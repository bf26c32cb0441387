#include "widgets/robot_link/robot_connection_panel.h"

#include "common/error.h"
#include "gait/gait_file.h"
#include "ident/standard_experiments.h"
#include "link/recording/recording_queue.h"
#include "link/transport/link_text.h"
#include "link/transport/robot_client.h"
#include "robot/leg_states.h"
#include "widgets/robot_link/jog_control.h"
#include "widgets/robot_link/joint_feedback_table.h"
#include "widgets/robot_link/joint_trace_chart.h"
#include "widgets/robot_link/link_status_view.h"
#include "widgets/robot_link/robot_address_bar.h"
#include "widgets/robot_link/robot_gait_controls.h"
#include "widgets/robot_link/robot_recording_box.h"
#include "widgets/robot_link/safety_gate.h"

#include <QGroupBox>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QShortcut>
#include <QTabWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>

namespace gs::widgets {

namespace {

robot::JointArray toDeg(const link::JointCentideg& cdeg) {
    robot::JointArray out{};
    for (int j = 0; j < link::kJointCount; ++j)
        out[j] = link::degFromCentideg(cdeg[j]);
    return out;
}

link::JointCentideg toCentideg(const robot::JointArray& deg) {
    link::JointCentideg out{};
    for (int j = 0; j < link::kJointCount; ++j)
        out[j] = link::centidegFromDeg(deg[j]);
    return out;
}

QString robotStateFromFlags(uint16_t flags) {
    if (flags & link::flags::kEStop)
        return QObject::tr("e-stopped");
    if (flags & link::flags::kWatchdog)
        return QObject::tr("watchdog tripped (at neutral)");
    if (flags & link::flags::kPlaying)
        return QObject::tr("playing");
    if (flags & link::flags::kStreaming)
        return QObject::tr("streaming");
    return QObject::tr("idle");
}

QGroupBox* group(const QString& title, QWidget* content) {
    auto* box = new QGroupBox(title);
    auto* layout = new QVBoxLayout(box);
    layout->setContentsMargins(6, 6, 6, 6);
    layout->addWidget(content);
    return box;
}

} // namespace

RobotConnectionPanel::RobotConnectionPanel(QWidget* parent)
    : QWidget(parent), model_(sim::defaultModel()) {
    setObjectName("robotConnectionPanel");
    gate_ = new SafetyGate(this);
    jog_ = new JogControl;
    jog_->setRobot(model_.robot);
    gaitControls_ = new RobotGaitControls;
    recording_ = new RobotRecordingBox;

    auto* content = new QWidget;
    auto* layout = new QVBoxLayout(content);
    layout->addWidget(buildConnectionBox());
    layout->addWidget(buildJointsBox(), 1);
    layout->addWidget(group(tr("Jog one joint"), jog_));
    layout->addWidget(group(tr("Gait being edited"), gaitControls_));
    layout->addWidget(group(tr("Record experiments"), recording_));
    auto* scroll = new QScrollArea;
    scroll->setWidget(content);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    outer->addWidget(scroll);

    installEmergencyStopKey(this);

    connect(address_, &RobotAddressBar::connectRequested, this, &RobotConnectionPanel::connectTo);
    connect(address_, &RobotAddressBar::disconnectRequested, this,
            &RobotConnectionPanel::disconnectFromRobot);
    connect(jog_, &JogControl::jogRequested, this, &RobotConnectionPanel::jogJoint);
    connect(gaitControls_, &RobotGaitControls::streamRequested, this,
            &RobotConnectionPanel::streamGait);
    connect(gaitControls_, &RobotGaitControls::uploadRequested, this,
            [this](int slot) { uploadGait(slot, false, 0); });
    connect(gaitControls_, &RobotGaitControls::playRequested, this,
            [this](int slot, int cycles) { uploadGait(slot, true, cycles); });
    connect(gaitControls_, &RobotGaitControls::stopRequested, this,
            &RobotConnectionPanel::stopGait);
    connect(recording_, &RobotRecordingBox::recordRequested, this,
            &RobotConnectionPanel::startRecording);
    connect(recording_, &RobotRecordingBox::cancelRequested, this, [this] {
        if (queue_)
            queue_->cancel();
    });
    connect(recording_, &RobotRecordingBox::openInWorkbenchRequested, this,
            &RobotConnectionPanel::openDatasetRequested);
    connect(gate_, &SafetyGate::message, this, &RobotConnectionPanel::message);
    connect(gate_, &SafetyGate::message, gaitControls_, &RobotGaitControls::setMessage);
    connect(gate_, &SafetyGate::checkingChanged, this, &RobotConnectionPanel::updateEnabled);

    auto* live = new QTimer(this);
    live->setInterval(100);
    connect(live, &QTimer::timeout, this, &RobotConnectionPanel::refreshLive);
    live->start();
    setConnectionText(tr("not connected"));
    updateEnabled();
}

RobotConnectionPanel::~RobotConnectionPanel() {
    queue_.reset();
    if (client_)
        client_->disconnectFromRobot();
}

QWidget* RobotConnectionPanel::buildConnectionBox() {
    address_ = new RobotAddressBar;
    status_ = new LinkStatusView;
    estop_ = new QPushButton(tr("E-STOP  (Esc)"));
    estop_->setObjectName("estopButton");
    estop_->setMinimumHeight(56);
    estop_->setStyleSheet("QPushButton { background: #c62828; color: white; font-weight: bold; "
                          "font-size: 18px; border-radius: 6px; }"
                          "QPushButton:disabled { background: #d9a3a3; }"
                          "QPushButton:pressed { background: #8e0000; }");
    estop_->setToolTip(tr("Freeze every joint now (ESTOP). Esc does the same while connected."));
    clearEstop_ = new QPushButton(tr("Clear e-stop"));
    clearEstop_->setObjectName("clearEstopButton");
    connect(estop_, &QPushButton::clicked, this, &RobotConnectionPanel::emergencyStop);
    connect(clearEstop_, &QPushButton::clicked, this, [this] {
        if (client_ && client_->isConnected())
            client_->clearEstop();
    });
    auto* box = new QWidget;
    auto* layout = new QVBoxLayout(box);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(address_);
    layout->addWidget(estop_);
    layout->addWidget(clearEstop_);
    layout->addWidget(status_);
    return group(tr("Connection"), box);
}

QWidget* RobotConnectionPanel::buildJointsBox() {
    table_ = new JointFeedbackTable;
    chart_ = new JointTraceChart;
    imu_ = new QLabel(tr("IMU: \u2014"));
    imu_->setObjectName("imuLabel");
    auto* tabs = new QTabWidget;
    tabs->addTab(table_, tr("All joints"));
    tabs->addTab(chart_, tr("Chart"));
    connect(table_, &QTableWidget::currentCellChanged, chart_,
            [this](int row) { chart_->setJoint(row); });
    auto* box = new QWidget;
    auto* layout = new QVBoxLayout(box);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(tabs, 1);
    layout->addWidget(imu_);
    box->setMinimumHeight(260);
    return group(tr("Joints: reference and measured"), box);
}

void RobotConnectionPanel::setGaitProvider(std::function<gait::Gait()> provider) {
    gaitProvider_ = std::move(provider);
}

void RobotConnectionPanel::setModel(const sim::SimModel& model) {
    model_ = model;
    jog_->setRobot(model.robot);
}

bool RobotConnectionPanel::isConnected() const {
    return client_ && client_->isConnected();
}

void RobotConnectionPanel::setConnectionText(const QString& text) {
    if (text == connectionText_)
        return;
    connectionText_ = text;
    status_->setState(text);
    emit connectionChanged(isConnected(), text);
}

void RobotConnectionPanel::installEmergencyStopKey(QWidget* host) {
    // Esc stops the robot wherever the focus is, but only while there is a robot to stop. Qt
    // ignores the shortcuts of hidden widgets, so the key lives on a window that is always
    // shown (the main window), not on this panel, which may sit behind another dock's tab.
    const bool enabled = estopKey_ && estopKey_->isEnabled();
    delete estopKey_;
    estopKey_ = new QShortcut(QKeySequence(Qt::Key_Escape), host);
    estopKey_->setContext(Qt::ApplicationShortcut);
    estopKey_->setEnabled(enabled);
    connect(estopKey_, &QShortcut::activated, this, &RobotConnectionPanel::emergencyStop);
}

void RobotConnectionPanel::connectTo(const QString& url) {
    if (client_) {
        queue_.reset();
        client_->disconnectFromRobot();
        client_.reset();
    }
    std::unique_ptr<link::Transport> transport;
    try {
        transport = link::createTransport(url);
    } catch (const std::exception& e) {
        setConnectionText(tr("cannot connect: %1").arg(QString::fromUtf8(e.what())));
        emit message(connectionText_);
        return;
    }
    link::RobotClient::Options o;
    o.hostName = QStringLiteral("gaitstudio 0.1");
    o.feedbackRate_hz = feedbackRate_hz_;
    o.requestMocap = true; // recording needs the foot and trunk columns
    o.token = address_->token();
    client_ = std::make_unique<link::RobotClient>(std::move(transport), o);
    url_ = url;
    lastFeedback_.reset();
    haveFeedbackTime_ = false;
    streamingGait_ = false;
    table_->clearValues();
    chart_->clear();
    link::RobotClient* c = client_.get();
    connect(c, &link::RobotClient::connected, this, &RobotConnectionPanel::clientConnected);
    connect(c, &link::RobotClient::disconnected, this, &RobotConnectionPanel::clientDisconnected);
    connect(c, &link::RobotClient::feedbackReceived, this, &RobotConnectionPanel::onFeedback);
    connect(c, &link::RobotClient::statusReceived, this, &RobotConnectionPanel::onStatus);
    connect(c, &link::RobotClient::errorOccurred, this,
            [this](const QString& text) { emit message(tr("Robot: %1").arg(text)); });
    connect(c, &link::RobotClient::commandFinished, this,
            [this](quint16 seq, link::MessageType, bool ok, const QString& text) {
                onCommandFinished(seq, ok, text);
            });
    connect(c, &link::RobotClient::referencesSent, this,
            [this](quint16, const link::JointCentideg& refs, int) { lastRefs_deg_ = toDeg(refs); });
    connect(c, &link::RobotClient::scheduleFinished, this, [this] {
        if (streamingGait_ && client_ && client_->isConnected())
            client_->playSchedule(streamSteps_); // the next cycle
    });
    connect(c, &link::RobotClient::uploadProgress, gaitControls_,
            &RobotGaitControls::setUploadProgress);
    connect(c, &link::RobotClient::uploadFinished, this, [this](bool ok, const QString& text) {
        gaitControls_->setMessage(ok ? tr("Uploaded: %1; verifying\u2026").arg(text)
                                     : tr("Upload failed: %1").arg(text));
        emit message(gaitControls_->message());
        verifySlot_ = ok ? uploadSlot_ : -1;
        uploadSlot_ = -1;
        if (ok && client_)
            client_->requestStatus();
        updateEnabled();
    });
    setConnectionText(tr("connecting to %1\u2026").arg(url));
    address_->setConnectionState(false, true);
    client_->connectToRobot();
    updateEnabled();
}

void RobotConnectionPanel::disconnectFromRobot() {
    if (!client_)
        return;
    if (queue_)
        queue_->cancel();
    streamingGait_ = false;
    client_->disconnectFromRobot();
    // The client reports disconnected(""); clientDisconnected() updates the panel.
}

void RobotConnectionPanel::clientConnected() {
    const link::HelloReply& r = client_->robotInfo();
    gaitControls_->setSlotCount(r.gaitSlots);
    address_->setConnectionState(true, false);
    estopKey_->setEnabled(true);
    setConnectionText(
        tr("connected to %1 at %2 \u00b7 idle").arg(QString::fromStdString(r.name), url_));
    emit message(tr("Robot: connected to %1 at %2 (FEEDBACK %3 Hz, capabilities %4)")
                     .arg(QString::fromStdString(r.name), url_)
                     .arg(r.feedbackRate_hz)
                     .arg(QString::fromStdString(link::capabilitiesText(r.capabilities))));
    client_->requestStatus();
    updateEnabled();
}

void RobotConnectionPanel::clientDisconnected(const QString& reason) {
    if (queue_)
        queue_->cancel(); // keeps the rows; recordingFinished() follows
    streamingGait_ = false;
    uploadSlot_ = -1;
    verifySlot_ = -1;
    estopKey_->setEnabled(false);
    address_->setConnectionState(false, false);
    setConnectionText(reason.isEmpty() ? tr("not connected") : tr("disconnected: %1").arg(reason));
    emit message(tr("Robot: %1").arg(connectionText_));
    status_->showStatistics({}, {});
    // The client emitted this signal: let it return before it is destroyed.
    if (client_)
        client_.release()->deleteLater();
    updateEnabled();
}

void RobotConnectionPanel::emergencyStop() {
    if (!isConnected())
        return;
    streamingGait_ = false;
    if (queue_)
        queue_->cancel();
    client_->estop();
    client_->stopStreaming();
    emit message(tr("Robot: E-STOP sent"));
}

void RobotConnectionPanel::onFeedback(const link::Feedback& fb) {
    if (!haveFeedbackTime_) {
        haveFeedbackTime_ = true;
        firstFeedbackTime_ms_ = fb.robotTime_ms;
    }
    lastFeedback_ = fb;
    feedbackDirty_ = true;
    const std::optional<link::JointCentideg> applied = client_->sentReferences(fb.refSeq);
    const robot::JointArray refs = applied ? toDeg(*applied) : lastRefs_deg_;
    const double t = static_cast<int64_t>(fb.robotTime_ms - firstFeedbackTime_ms_) / 1000.0;
    chart_->append(t, refs, toDeg(fb.angles_cdeg));
    lastRefs_deg_ = refs;
    setConnectionText(tr("connected to %1 at %2 \u00b7 %3")
                          .arg(QString::fromStdString(client_->robotInfo().name), url_,
                               robotStateFromFlags(fb.flags)));
}

void RobotConnectionPanel::onStatus(const link::Status& st) {
    if (verifySlot_ < 0)
        return;
    const int slot = verifySlot_;
    verifySlot_ = -1;
    if (!(st.validSlots & (1u << slot))) {
        gaitControls_->setMessage(
            tr("The robot acknowledged the upload but reports slot %1 as not valid").arg(slot));
        emit message(gaitControls_->message());
        return;
    }
    gaitControls_->setMessage(tr("Verified: slot %1 holds the gait").arg(slot));
    emit message(tr("Robot: %1").arg(gaitControls_->message()));
    if (playAfterVerify_cycles_ >= 0)
        playSlot(slot, playAfterVerify_cycles_);
    playAfterVerify_cycles_ = -1;
}

void RobotConnectionPanel::onCommandFinished(quint16, bool ok, const QString& text) {
    if (!ok) {
        gaitControls_->setMessage(tr("Refused: %1").arg(text));
        emit message(tr("Robot: %1").arg(text));
    }
}

void RobotConnectionPanel::refreshLive() {
    chart_->refresh();
    if (client_ && client_->isConnected())
        status_->showStatistics(client_->statistics(), client_->refLatency());
    if (!feedbackDirty_ || !lastFeedback_)
        return;
    feedbackDirty_ = false;
    const link::Feedback& fb = *lastFeedback_;
    table_->showJoints(lastRefs_deg_, toDeg(fb.angles_cdeg));
    imu_->setText(tr("IMU: acc %1, %2 m/s\u00b2 \u00b7 gyro %3, %4, %5 \u00b0/s")
                      .arg(fb.acc_cm_s2[0] / 100.0, 0, 'f', 2)
                      .arg(fb.acc_cm_s2[1] / 100.0, 0, 'f', 2)
                      .arg(fb.gyro_ddeg_s[0] / 10.0, 0, 'f', 1)
                      .arg(fb.gyro_ddeg_s[1] / 10.0, 0, 'f', 1)
                      .arg(fb.gyro_ddeg_s[2] / 10.0, 0, 'f', 1));
}

void RobotConnectionPanel::jogJoint(int joint, double offset_deg) {
    if (!isConnected())
        return;
    streamingGait_ = false;
    robot::JointArray refs{};
    refs[joint] = offset_deg;
    client_->setReferences(toCentideg(refs));
    gaitControls_->setMessage(tr("Jog: %1 to %2\u00b0 from neutral")
                                  .arg(QString::fromStdString(gait::jointLabel(joint)))
                                  .arg(offset_deg, 0, 'f', 1));
}

std::optional<gait::Gait> RobotConnectionPanel::currentGait() {
    if (!gaitProvider_) {
        gaitControls_->setMessage(tr("No gait to send: the studio has not given the panel one"));
        return std::nullopt;
    }
    return gaitProvider_();
}

void RobotConnectionPanel::streamGait() {
    const std::optional<gait::Gait> g = currentGait();
    if (!g || !isConnected())
        return;
    gate_->check(tr("streaming"), *g, model_, [this, gait = *g] {
        if (!isConnected())
            return;
        const robot::LegStateTable table = robot::makeLegStateTable(model_.robot);
        streamSteps_.clear();
        for (int k = 0; k < gait.period(); ++k)
            streamSteps_.push_back(toCentideg(gait.referencesAt(k, table)));
        streamingGait_ = true;
        client_->playSchedule(streamSteps_);
        gaitControls_->setMessage(
            tr("Streaming \"%1\" until Stop").arg(QString::fromStdString(gait.name)));
    });
}

void RobotConnectionPanel::uploadGait(int slot, bool playAfter, int cycles) {
    const std::optional<gait::Gait> g = currentGait();
    if (!g || !isConnected())
        return;
    gate_->check(playAfter ? tr("playing") : tr("uploading"), *g, model_,
                 [this, gait = *g, slot, playAfter, cycles] {
                     if (!isConnected())
                         return;
                     streamingGait_ = false;
                     uploadSlot_ = slot;
                     verifySlot_ = -1;
                     playAfterVerify_cycles_ = playAfter ? cycles : -1;
                     gaitControls_->setUploadProgress(0, 1);
                     client_->uploadGait(static_cast<uint8_t>(slot),
                                         QByteArray::fromStdString(gait::gaitToText(gait)));
                     updateEnabled();
                 });
}

void RobotConnectionPanel::playSlot(int slot, int cycles) {
    if (!isConnected())
        return;
    client_->play(static_cast<uint8_t>(slot), static_cast<uint16_t>(cycles));
    gaitControls_->setMessage(cycles == 0 ? tr("Playing slot %1 until Stop").arg(slot)
                                          : tr("Playing slot %1, %2 cycles").arg(slot).arg(cycles));
}

void RobotConnectionPanel::stopGait() {
    if (!isConnected())
        return;
    streamingGait_ = false;
    client_->stopStreaming();
    client_->stop();
    gaitControls_->setMessage(tr("Stopped: the robot walks back to neutral"));
}

void RobotConnectionPanel::startRecording() {
    if (!isConnected() || queue_)
        return;
    std::vector<link::PlannedExperiment> plans;
    const double tp = model_.robot.controlPeriod_s;
    const RecordSet set = recording_->recordSet();
    std::optional<gait::Gait> gait;
    try {
        if (set == RecordSet::CurrentGait) {
            gait = currentGait();
            if (!gait)
                return;
            const robot::LegStateTable table = robot::makeLegStateTable(model_.robot);
            const double duration = std::max(3.2, 2 * gait->cycleTime_s());
            plans.push_back(link::planForGait(*gait, table, "gait", duration));
        } else {
            const auto experiments = set == RecordSet::PaperExperiments
                                         ? ident::paperExperiments(model_.robot)
                                         : ident::standardExperiments(model_.robot);
            for (const ident::MeasurementPlan& e : experiments)
                plans.push_back(link::planFromExperiment(e.experiment, e.measuredColumns, tp));
        }
    } catch (const std::exception& e) {
        recording_->setStatus(tr("Cannot plan the recording: %1").arg(QString::fromUtf8(e.what())));
        return;
    }
    if (recording_->folder().isEmpty()) {
        recording_->setStatus(tr("Choose a data set folder first"));
        return;
    }
    link::RecordOptions o;
    o.folder = recording_->folder().toStdString();
    o.overwrite = recording_->overwrite();
    o.robotId = model_.robot.id;
    o.description = "Recorded by the Gait Studio Robot panel from \"" + client_->robotInfo().name +
                    "\" at " + url_.toStdString() + " (FEEDBACK " +
                    std::to_string(client_->robotInfo().feedbackRate_hz) + " Hz).";
    const auto run = [this, plans = std::move(plans), o] {
        if (!isConnected())
            return;
        streamingGait_ = false;
        queue_ = std::make_unique<link::RecordingQueue>(*client_, plans, o);
        connect(queue_.get(), &link::RecordingQueue::experimentStarted, this,
                [this](int index, const QString& id) {
                    recording_->setStatus(tr("Recording %1 (%2 of %3)\u2026")
                                              .arg(id)
                                              .arg(index + 1)
                                              .arg(queue_->count()));
                });
        connect(queue_.get(), &link::RecordingQueue::progress, recording_,
                &RobotRecordingBox::setProgress);
        connect(queue_.get(), &link::RecordingQueue::setupNeeded, this,
                [this](const QString& id, bool stand) {
                    QMessageBox::information(
                        this, tr("Set the robot up"),
                        tr("%1: put the robot %2 in the neutral pose, then press OK.")
                            .arg(id, stand ? tr("on the stand") : tr("on the floor")));
                    if (queue_)
                        queue_->continueAfterSetup();
                });
        connect(queue_.get(), &link::RecordingQueue::finished, this,
                &RobotConnectionPanel::recordingFinished, Qt::QueuedConnection);
        recording_->setRunning(true);
        queue_->start();
    };
    if (gait)
        gate_->check(tr("recording"), *gait, model_, run);
    else
        run();
}

void RobotConnectionPanel::recordingFinished(bool complete, const QString& summary) {
    const QString folder = queue_ ? QString::fromStdString(queue_->options().folder) : QString();
    const bool anyRows =
        queue_ && !queue_->outcomes().empty() && queue_->outcomes().front().rows > 0;
    queue_.reset();
    recording_->setRunning(false);
    recording_->setProgress(complete ? 1.0 : 0.0);
    recording_->setStatus(complete ? tr("Done: %1").arg(summary) : tr("Stopped: %1").arg(summary));
    if (anyRows || complete)
        recording_->setRecorded(folder);
    emit message(tr("Robot recording: %1").arg(summary));
}

void RobotConnectionPanel::updateEnabled() {
    const bool connected = isConnected();
    const bool busy = gate_->isChecking() || (client_ && client_->isUploading());
    estop_->setEnabled(connected);
    clearEstop_->setEnabled(connected);
    jog_->setEnabled(connected);
    gaitControls_->setEnabled(connected);
    gaitControls_->setBusy(busy);
    recording_->recordButton()->setEnabled(connected && !queue_);
}

} // namespace gs::widgets
