#pragma once
// Re-simulates a gait off the GUI thread after each edit: requests are debounced (150 ms by
// default), run on the simulator's own thread pool with one GaitEvaluator per worker thread,
// and superseded by newer requests (an outdated run is cancelled through its progress
// callback). Two results per request: the judgement over Ts first (speed, feasibility,
// warnings), then a longer recording for the 3D view.
#include "evaluation/gait_evaluator.h"
#include "render/robot_recording.h"
#include "sim/model.h"

#include <QObject>
#include <QThreadPool>
#include <QTimer>

#include <atomic>
#include <cstdint>

namespace gs::widgets {

struct LiveEvaluation {
    uint64_t generation = 0;
    sim::RunResult evaluation; // judged, fitness set
    double cycleTime_s = 1.6;
    double elapsed_ms = 0; // from the request to the judgement
};

class LiveSimulator : public QObject {
    Q_OBJECT
public:
    explicit LiveSimulator(QObject* parent = nullptr);
    ~LiveSimulator() override; ///< cancels and waits for the running job

    void setModel(const sim::SimModel& model);
    const sim::SimModel& model() const { return model_; }
    void setDebounce(int ms) { debounce_.setInterval(ms); }
    /// Simulated time of the recording for the 3D view (at least two cycles of the gait).
    void setRecordingDuration(double seconds) { recordDuration_s_ = seconds; }

    /// Simulate `gait` after the debounce interval (restarted by each request).
    void request(const gait::Gait& gait);
    /// Simulate now, without waiting.
    void requestNow(const gait::Gait& gait);
    bool busy() const { return running_ > 0 || debounce_.isActive(); }

signals:
    void started(uint64_t generation);
    void evaluated(const gs::widgets::LiveEvaluation& result);
    void recorded(gs::render::RecordingPtr recording);
    void failed(const QString& message);
    void idle();

private:
    void launch();
    void finishJob();

    sim::SimModel model_;
    gait::Gait pending_;
    QTimer debounce_;
    QThreadPool pool_;
    std::atomic<uint64_t> latest_{0};
    int running_ = 0;
    double recordDuration_s_ = 3.2;
};

} // namespace gs::widgets
