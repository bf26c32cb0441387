#include "widgets/gait/live_simulator.h"

#include <QElapsedTimer>

#include <limits>
#include <memory>

namespace gs::widgets {

namespace {

/// One evaluator per worker thread, rebuilt when the model changes.
evaluation::GaitEvaluator& threadEvaluator(const sim::SimModel& model) {
    thread_local std::unique_ptr<evaluation::GaitEvaluator> evaluator;
    thread_local std::string key;
    const std::string k = sim::modelKey(model);
    if (!evaluator || key != k) {
        evaluator = std::make_unique<evaluation::GaitEvaluator>(model);
        key = k;
    }
    return *evaluator;
}

} // namespace

LiveSimulator::LiveSimulator(QObject* parent) : QObject(parent), model_(sim::defaultModel()) {
    pool_.setMaxThreadCount(1);
    debounce_.setSingleShot(true);
    debounce_.setInterval(150);
    connect(&debounce_, &QTimer::timeout, this, &LiveSimulator::launch);
}

LiveSimulator::~LiveSimulator() {
    latest_ = std::numeric_limits<uint64_t>::max();
    pool_.waitForDone();
}

void LiveSimulator::setModel(const sim::SimModel& model) {
    model_ = model;
}

void LiveSimulator::request(const gait::Gait& gait) {
    pending_ = gait;
    ++latest_; // an older run in flight stops at its next frame
    debounce_.start();
}

void LiveSimulator::requestNow(const gait::Gait& gait) {
    pending_ = gait;
    debounce_.stop();
    launch();
}

void LiveSimulator::launch() {
    const uint64_t generation = ++latest_;
    ++running_;
    emit started(generation);
    const sim::SimModel model = model_;
    const gait::Gait gait = pending_;
    const double recordDuration = std::max(recordDuration_s_, 2.0 * gait.cycleTime_s());
    pool_.start([this, model, gait, generation, recordDuration] {
        QElapsedTimer clock;
        clock.start();
        const auto current = [this, generation] { return latest_.load() == generation; };
        try {
            evaluation::GaitEvaluator& evaluator = threadEvaluator(model);
            LiveEvaluation result;
            result.generation = generation;
            result.cycleTime_s = gait.cycleTime_s();
            if (current())
                result.evaluation = evaluator.evaluate(gait, gait.cycleTime_s());
            result.elapsed_ms = double(clock.elapsed());
            if (current())
                QMetaObject::invokeMethod(this, [this, result] {
                    if (latest_.load() == result.generation)
                        emit evaluated(result);
                });
            std::shared_ptr<render::Recording> rec;
            if (current())
                rec = std::make_shared<render::Recording>(
                    render::recordGait(evaluator, gait, recordDuration, 0.02,
                                       [&current](const Progress&) { return current(); }));
            QMetaObject::invokeMethod(this, [this, rec, generation] {
                if (rec && !rec->run.cancelled && latest_.load() == generation)
                    emit recorded(rec);
                finishJob();
            });
        } catch (const std::exception& e) {
            const QString message = QString::fromStdString(e.what());
            QMetaObject::invokeMethod(this, [this, message] {
                emit failed(message);
                finishJob();
            });
        }
    });
}

void LiveSimulator::finishJob() {
    --running_;
    if (!busy())
        emit idle();
}

} // namespace gs::widgets
