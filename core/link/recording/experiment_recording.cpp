#include "link/recording/experiment_recording.h"

#include "link/transport/link_text.h"

#include <stdexcept>

namespace gs::link {

namespace {

constexpr int kCommandTimeout_ms = 3000;

JointCentideg toCentideg(const robot::JointArray& deg) {
    JointCentideg out{};
    for (int j = 0; j < kJointCount; ++j)
        out[j] = centidegFromDeg(deg[j]);
    return out;
}

robot::JointArray toDeg(const JointCentideg& cdeg) {
    robot::JointArray out{};
    for (int j = 0; j < kJointCount; ++j)
        out[j] = degFromCentideg(cdeg[j]);
    return out;
}

} // namespace

ExperimentRecording::ExperimentRecording(RobotClient& client, PlannedExperiment plan,
                                         RecordOptions options, QObject* parent)
    : QObject(parent), client_(client), plan_(std::move(plan)), options_(std::move(options)) {
    outcome_.id = plan_.entry.id;
    timer_.setSingleShot(true);
    commandTimeout_.setSingleShot(true);
    connect(&client_, &RobotClient::commandFinished, this,
            [this](quint16 seq, MessageType, bool ok, const QString& message) {
                onCommandFinished(seq, ok, message);
            });
    connect(&client_, &RobotClient::disconnected, this, [this](const QString& reason) {
        if (!finished_)
            cancel(reason.isEmpty() ? "disconnected" : reason.toStdString());
    });
    connect(&commandTimeout_, &QTimer::timeout, this, [this] {
        const std::string what =
            "no answer from the robot within " + std::to_string(kCommandTimeout_ms / 1000) + " s";
        if (phase_ == Phase::Done) { // the STOP after the stream went unanswered
            if (!finished_) {
                finished_ = true;
                Q_EMIT finished();
            }
            return;
        }
        if (recorder_)
            end(what);
        else
            failStart(what);
    });
}

ExperimentRecording::~ExperimentRecording() {
    if (!finished_)
        cancel("recording abandoned");
}

void ExperimentRecording::start() {
    if (!client_.isConnected()) {
        failStart("not connected to the robot");
        return;
    }
    sendCommand(client_.stop(), Phase::Stopping);
}

void ExperimentRecording::sendCommand(uint16_t seq, Phase phase) {
    pendingSeq_ = seq;
    phase_ = phase;
    commandTimeout_.start(kCommandTimeout_ms);
}

void ExperimentRecording::onCommandFinished(quint16 seq, bool ok, const QString& message) {
    if (seq != pendingSeq_ || finished_)
        return;
    const Phase phase = phase_;
    if (phase != Phase::Stopping && phase != Phase::SettingUp && phase != Phase::Done)
        return;
    commandTimeout_.stop();
    if (phase == Phase::Done) { // the STOP after the stream
        finished_ = true;
        Q_EMIT finished();
        return;
    }
    if (!ok) {
        failStart(message.toStdString());
        return;
    }
    const bool stand = plan_.entry.setup == ident::Setup::Stand;
    if (phase == Phase::Stopping) {
        if (client_.robotHas(caps::kSimSetup)) {
            sendCommand(client_.setSetup(stand ? SimSetup::Stand : SimSetup::Floor),
                        Phase::SettingUp);
            return;
        }
        if (!options_.manualSetup) {
            failStart("the robot cannot select its setup (no SET_SETUP): put it " +
                      std::string(stand ? "on the stand" : "on the floor") +
                      " yourself and record with manual setup");
            return;
        }
        phase_ = Phase::WaitingForOperator;
        Q_EMIT setupNeeded(stand);
        return;
    }
    afterSetup();
}

void ExperimentRecording::continueAfterSetup() {
    if (phase_ == Phase::WaitingForOperator)
        afterSetup();
}

void ExperimentRecording::afterSetup() {
    ident::RecordingSpec spec;
    spec.folder = options_.folder;
    spec.experiment = plan_.entry;
    spec.measuredColumns = plan_.measuredColumns;
    spec.robot = options_.robotId;
    spec.description = options_.description;
    spec.overwrite = options_.overwrite;
    try {
        recorder_ = std::make_unique<ident::ExperimentRecorder>(spec);
    } catch (const std::exception& e) {
        failStart(e.what());
        return;
    }
    outcome_.csvPath = recorder_->csvPath();
    rows_ = std::make_unique<RowAssembler>(
        plan_.measuredColumns, client_.robotHas(caps::kMocap) && client_.options().requestMocap);
    client_.setReferences(JointCentideg{}); // rest in the neutral pose
    phase_ = Phase::Resting;
    disconnect(&timer_, nullptr, this, nullptr);
    connect(&timer_, &QTimer::timeout, this, &ExperimentRecording::beginStreaming);
    timer_.start(static_cast<int>(options_.rest_s * 1000));
}

void ExperimentRecording::beginStreaming() {
    phase_ = Phase::Streaming;
    streamConnections_.push_back(
        connect(&client_, &RobotClient::referencesSent, this,
                [this](quint16 seq, const JointCentideg& refs, int) { ours_[seq] = toDeg(refs); }));
    streamConnections_.push_back(
        connect(&client_, &RobotClient::feedbackReceived, this, &ExperimentRecording::onFeedback));
    streamConnections_.push_back(connect(&client_, &RobotClient::mocapReceived, this,
                                         [this](const Mocap& m) { append(rows_->mocap(m)); }));
    std::vector<JointCentideg> steps;
    for (const robot::JointArray& s : plan_.steps_deg)
        steps.push_back(toCentideg(s));
    disconnect(&timer_, nullptr, this, nullptr);
    connect(&timer_, &QTimer::timeout, this, [this] {
        end(started_ ? "FEEDBACK stopped before the end of the experiment"
                     : "no FEEDBACK named the experiment's references");
    });
    timer_.start(static_cast<int>((plan_.duration_s + 3.0) * 1000));
    client_.playSchedule(std::move(steps));
}

void ExperimentRecording::onFeedback(const Feedback& fb) {
    if (phase_ != Phase::Streaming)
        return;
    const auto it = ours_.find(fb.refSeq);
    if (!started_) {
        if (it == ours_.end())
            return; // still the rest, or an older reference
        started_ = true;
        t0_ms_ = fb.robotTime_ms;
    }
    const double t = static_cast<int64_t>(fb.robotTime_ms - t0_ms_) / 1000.0;
    if (t > plan_.duration_s + 1e-6) {
        append(rows_->flush());
        end(writeError_);
        return;
    }
    const robot::JointArray refs = it != ours_.end() ? it->second : ours_.rbegin()->second;
    append(rows_->feedback(t, fb, refs));
    Q_EMIT progress(t, plan_.duration_s);
}

void ExperimentRecording::append(const std::vector<RecordedRow>& ready) {
    for (const RecordedRow& r : ready) {
        if (r.t_s <= lastT_ + 0.5e-6 || !writeError_.empty())
            continue;
        try {
            recorder_->appendRow(r.t_s, r.refs_deg, r.measured);
            lastT_ = r.t_s;
        } catch (const std::exception& e) {
            writeError_ = "writing " + recorder_->csvPath() + " failed: " + e.what();
            end(writeError_);
            return;
        }
    }
}

void ExperimentRecording::failStart(const std::string& message) {
    if (finished_)
        return;
    timer_.stop();
    commandTimeout_.stop();
    phase_ = Phase::Done;
    outcome_.startFailed = true;
    outcome_.message = message;
    finished_ = true;
    Q_EMIT finished();
}

void ExperimentRecording::end(const std::string& message) {
    if (phase_ == Phase::Done)
        return;
    timer_.stop();
    for (const auto& c : streamConnections_)
        disconnect(c);
    streamConnections_.clear();
    phase_ = Phase::Done;
    // The robot first: whatever the disk does next (a full disk fails the rewrite of
    // dataset.json too), STOP is on its way before it.
    const bool stopping = client_.isConnected();
    if (stopping)
        sendCommand(client_.stop(), Phase::Done); // finished() once it is acknowledged
    outcome_.message = message;
    if (recorder_) {
        outcome_.rows = recorder_->rows();
        outcome_.complete = message.empty();
        // This runs in Qt slots: nothing may escape (it would end the program).
        try {
            recorder_->finish(outcome_.complete);
        } catch (const std::exception& e) {
            outcome_.complete = false;
            outcome_.message += (message.empty() ? "" : "; ") + std::string(e.what());
        }
    }
    if (!outcome_.complete)
        outcome_.message +=
            "; " + std::to_string(outcome_.rows) + " rows kept, experiment marked incomplete";
    if (stopping)
        return;
    finished_ = true;
    Q_EMIT finished();
}

void ExperimentRecording::cancel(const std::string& reason) {
    if (finished_)
        return;
    if (!recorder_) {
        failStart(reason);
        return;
    }
    end(reason);
    if (!finished_) { // do not wait for the STOP's answer
        commandTimeout_.stop();
        finished_ = true;
        Q_EMIT finished();
    }
}

} // namespace gs::link
