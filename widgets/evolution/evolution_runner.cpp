#include "widgets/evolution/evolution_runner.h"

#include "evo/evolution.h"
#include "evo/sim_fitness.h"

#include <QElapsedTimer>

#include <algorithm>

namespace gs::widgets {

QString runLabel(const ExperimentPlan& plan, uint64_t seed) {
    const QString label =
        QObject::tr("stage %1, seed %2").arg(QString::fromStdString(plan.stage)).arg(seed);
    // the paper's engine keeps the labels of earlier projects
    return plan.runModel().engine == sim::Engine::Ode ? label
                                                      : QObject::tr("%1 on MuJoCo").arg(label);
}

evaluation::CrossEngineCheck EvolutionRunner::crossCheck(const sim::SimModel& model, double time_s,
                                                         const evo::EvolutionResult& result) {
    evaluation::CrossEngineCheck c;
    c.engine = evaluation::otherEngine(model.engine);
    if (cancel_) {
        c.note = "not done: the run was cancelled";
        return c;
    }
    try {
        return evaluation::crossEngineCheck(model, result.best, time_s,
                                            result.bestFitness.speed_mps);
    } catch (const std::exception& e) { // the evolved run stays valid without its check
        c.note = std::string("not done: ") + e.what();
        return c;
    }
}

EvolutionRunner::EvolutionRunner(QObject* parent) : QObject(parent) {
    drain_.setInterval(100);
    connect(&drain_, &QTimer::timeout, this, &EvolutionRunner::drain);
}

EvolutionRunner::~EvolutionRunner() {
    cancel_ = true;
    if (thread_.joinable())
        thread_.join();
}

bool EvolutionRunner::start(const ExperimentPlan& plan) {
    if (running_)
        return false;
    if (thread_.joinable())
        thread_.join();
    plan_ = plan;
    outcomes_.clear();
    cancel_ = false;
    running_ = true;
    shared_ = std::make_shared<Shared>();
    thread_ = std::thread(&EvolutionRunner::work, this, plan, shared_);
    drain_.start();
    return true;
}

void EvolutionRunner::cancel() {
    cancel_ = true;
}

void EvolutionRunner::work(ExperimentPlan plan, std::shared_ptr<Shared> shared) {
    const std::vector<evo::EvolutionConfig> configs = configsFor(plan);
    const sim::SimModel model = plan.runModel();
    const evo::FitnessFactory factory =
        evo::simFitnessFactory(model, plan.cycleTime_s, plan.fitness);
    const std::string key = fitnessModelKey(plan);
    const size_t runs = configs.size();
    for (size_t i = 0; i < runs && !cancel_; ++i) {
        auto outcome = std::make_shared<RunOutcome>();
        outcome->run = int(i);
        outcome->seed = configs[i].seed;
        outcome->label = runLabel(plan, configs[i].seed);
        outcome->engine = model.engine;
        {
            const std::lock_guard lock(shared->mutex);
            shared->events.push_back({Event::Started, int(i), {}, outcome});
        }
        try {
            evo::Evolution evolution(configs[i], factory, key);
            outcome->result = evolution.run([&](const Progress&) {
                const evo::EvolutionStatus p = evolution.status();
                Event e{Event::Point, int(i), {}, nullptr};
                e.point.iteration = p.iterations;
                e.point.evaluations = p.simulations; // new work, as in the history
                e.point.bestFitness = p.best.fitness;
                e.point.meanFitness = p.meanFitness;
                e.point.populationSize = p.populationSize;
                e.point.bestSpeed_mps = p.best.speed_mps;
                const std::lock_guard lock(shared->mutex);
                shared->events.push_back(std::move(e));
                shared->fraction = (double(i) + p.fractionDone) / double(runs);
                return !cancel_.load();
            });
        } catch (const std::exception& e) {
            outcome->error = QString::fromStdString(e.what());
        }
        if (outcome->error.isEmpty())
            outcome->crossEngine = crossCheck(model, plan.cycleTime_s, outcome->result);
        const std::lock_guard lock(shared->mutex);
        shared->events.push_back({Event::Finished, int(i), {}, outcome});
    }
    const std::lock_guard lock(shared->mutex);
    shared->finished = true;
}

void EvolutionRunner::drain() {
    if (!shared_)
        return;
    QElapsedTimer clock;
    clock.start();
    std::vector<Event> events;
    double fraction = 0;
    bool allDone = false;
    {
        const std::lock_guard lock(shared_->mutex); // one short step: swap and go
        events.swap(shared_->events);
        fraction = shared_->fraction;
        allDone = shared_->finished;
    }
    std::vector<evo::HistoryPoint> points;
    int pointsRun = -1;
    auto flush = [&] {
        if (!points.empty())
            emit progress(pointsRun, points, fraction);
        points.clear();
    };
    for (Event& e : events) {
        if (e.kind == Event::Point) {
            if (e.run != pointsRun)
                flush();
            pointsRun = e.run;
            points.push_back(e.point);
            continue;
        }
        flush();
        if (e.kind == Event::Started) {
            emit runStarted(e.run, e.outcome->label);
        } else {
            outcomes_.push_back(*e.outcome);
            emit runFinished(*e.outcome);
        }
    }
    flush();
    longestDrain_ms_ = std::max(longestDrain_ms_, clock.nsecsElapsed() * 1e-6);
    if (allDone) {
        drain_.stop();
        if (thread_.joinable())
            thread_.join();
        running_ = false;
        emit finished(cancel_.load());
    }
}

} // namespace gs::widgets
