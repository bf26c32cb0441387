#include "link/recording/recording_queue.h"

namespace gs::link {

RecordingQueue::RecordingQueue(RobotClient& client, std::vector<PlannedExperiment> plans,
                               RecordOptions options, QObject* parent)
    : QObject(parent), client_(client), plans_(std::move(plans)), options_(std::move(options)) {
    for (const PlannedExperiment& p : plans_)
        total_s_ += p.duration_s;
}

bool RecordingQueue::complete() const {
    if (outcomes_.size() != plans_.size())
        return false;
    for (const RecordOutcome& o : outcomes_)
        if (!o.complete)
            return false;
    return true;
}

void RecordingQueue::start() {
    outcomes_.clear();
    next_ = 0;
    done_s_ = 0;
    startNext();
}

void RecordingQueue::startNext() {
    if (next_ >= plans_.size()) {
        Q_EMIT finished(true, tr("recorded %1 experiment(s) into %2")
                                  .arg(outcomes_.size())
                                  .arg(QString::fromStdString(options_.folder)));
        return;
    }
    const PlannedExperiment& plan = plans_[next_];
    current_ = std::make_unique<ExperimentRecording>(client_, plan, options_);
    connect(current_.get(), &ExperimentRecording::progress, this, [this](double t, double) {
        if (total_s_ > 0)
            Q_EMIT progress(std::min(1.0, (done_s_ + t) / total_s_));
    });
    connect(current_.get(), &ExperimentRecording::setupNeeded, this, [this](bool stand) {
        Q_EMIT setupNeeded(QString::fromStdString(current_->plan().entry.id), stand);
    });
    connect(current_.get(), &ExperimentRecording::finished, this,
            &RecordingQueue::experimentFinished, Qt::QueuedConnection);
    Q_EMIT experimentStarted(static_cast<int>(next_), QString::fromStdString(plan.entry.id));
    current_->start();
}

void RecordingQueue::experimentFinished() {
    if (!current_)
        return;
    const RecordOutcome outcome = current_->outcome();
    done_s_ += current_->plan().duration_s;
    current_.reset();
    outcomes_.push_back(outcome);
    ++next_;
    if (!outcome.complete) {
        Q_EMIT finished(false, tr("%1: %2 (stopped after %3 of %4 experiments)")
                                   .arg(QString::fromStdString(outcome.id),
                                        QString::fromStdString(outcome.message))
                                   .arg(outcomes_.size())
                                   .arg(plans_.size()));
        return;
    }
    Q_EMIT progress(total_s_ > 0 ? done_s_ / total_s_ : 1.0);
    startNext();
}

void RecordingQueue::continueAfterSetup() {
    if (current_)
        current_->continueAfterSetup();
}

void RecordingQueue::cancel() {
    if (current_)
        current_->cancel("cancelled by the operator");
}

} // namespace gs::link
