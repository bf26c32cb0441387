#pragma once
// Carries out an ExperimentPlan on a worker thread: the runs one after another, each an
// evo::Evolution with the simulator fitness. The engine's progress callback is the only link:
// it appends a history point under a mutex in one short step and returns false once Cancel
// was pressed. A GUI timer (10 Hz) moves the new points out in one locked swap and emits them,
// so a fast run never waits for the GUI and the GUI never waits for the run. After each run
// the worker walks its best gait on the other engine (evaluation::crossEngineCheck).
#include "evaluation/cross_engine.h"
#include "evo/result.h"
#include "widgets/evolution/experiment_plan.h"

#include <QObject>
#include <QTimer>

#include <atomic>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace gs::widgets {

struct RunOutcome {
    int run = 0;
    uint64_t seed = 0;
    QString label;
    sim::Engine engine{}; // the engine the run evolved on
    evo::EvolutionResult result;
    /// The best gait re-simulated on the other engine (not done for a cancelled run, or when
    /// this build lacks the other engine: see its note).
    evaluation::CrossEngineCheck crossEngine;
    QString error; // non-empty when the run could not start (bad configuration)
};

class EvolutionRunner : public QObject {
    Q_OBJECT
public:
    explicit EvolutionRunner(QObject* parent = nullptr);
    ~EvolutionRunner() override; ///< cancels and joins

    /// Starts the plan; false if a plan is already running.
    bool start(const ExperimentPlan& plan);
    void cancel();
    bool isRunning() const { return running_; }
    const ExperimentPlan& plan() const { return plan_; }
    const std::vector<RunOutcome>& outcomes() const { return outcomes_; }
    void setDrainInterval(int ms) { drain_.setInterval(ms); }
    /// The longest time one hand-over took on the GUI thread, listeners included (ms).
    double longestDrain_ms() const { return longestDrain_ms_; }

signals:
    void runStarted(int run, const QString& label);
    void progress(int run, const std::vector<gs::evo::HistoryPoint>& points, double fractionDone);
    void runFinished(const gs::widgets::RunOutcome& outcome);
    void finished(bool cancelled);

private:
    /// What the worker hands over, in order: a run starts, a point, a run ends.
    struct Event {
        enum Kind { Started, Point, Finished } kind = Point;
        int run = 0;
        evo::HistoryPoint point;
        std::shared_ptr<RunOutcome> outcome;
    };
    struct Shared {
        std::mutex mutex;
        std::vector<Event> events;
        double fraction = 0;
        bool finished = false;
    };
    void work(ExperimentPlan plan, std::shared_ptr<Shared> shared);
    /// On the worker: the run's best gait walked on the other engine.
    evaluation::CrossEngineCheck crossCheck(const sim::SimModel& model, double time_s,
                                            const evo::EvolutionResult& result);
    void drain();

    ExperimentPlan plan_;
    std::shared_ptr<Shared> shared_;
    std::thread thread_;
    std::atomic<bool> cancel_{false};
    bool running_ = false;
    QTimer drain_;
    std::vector<RunOutcome> outcomes_;
    double longestDrain_ms_ = 0;
};

QString runLabel(const ExperimentPlan& plan, uint64_t seed);

} // namespace gs::widgets
