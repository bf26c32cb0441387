// gaitstudio-cli evolve --stage N [...]: the paper's staged evolution from the command line.
#include "cli_output.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "evo/evo_json.h"
#include "evo/evolution.h"
#include "evo/sim_fitness.h"
#include "evo/stages.h"
#include "gait/gait_file.h"

#include <chrono>
#include <filesystem>
#include <sstream>

namespace gs::cli {

namespace {

struct EvolveArgs {
    std::string stage;
    uint64_t seed = 1;
    int maxPopulation = 200;
    int64_t maxIterations = 0;
    int64_t maxEvaluations = 3000;
    int64_t patience = 0;
    int threads = 0;
    double time_s = 1.6;
    std::string modelPath, seedFrom, out, history, checkpoint;
    int checkpointEvery = 200;
    bool json = false;
};

std::string historyCsv(const evo::EvolutionResult& r) {
    std::ostringstream s;
    s.precision(9);
    s << "iteration,evaluations,best,mean,population,best_speed_mps\n";
    for (const auto& h : r.history)
        s << h.iteration << "," << h.evaluations << "," << h.bestFitness << "," << h.meanFitness
          << "," << h.populationSize << "," << h.bestSpeed_mps << "\n";
    return s.str();
}

int runEvolve(const EvolveArgs& a) {
    installInterruptHandler();
    const sim::SimModel model =
        a.modelPath.empty() ? sim::defaultModel() : sim::loadModel(a.modelPath);
    const std::string key = evo::fitnessKey(model, a.time_s);
    const auto factory = evo::simFitnessFactory(model, a.time_s);
    const bool resuming = !a.checkpoint.empty() && std::filesystem::exists(a.checkpoint);
    std::unique_ptr<evo::Evolution> run;
    if (resuming) {
        run = std::make_unique<evo::Evolution>(evo::Evolution::resume(a.checkpoint, factory, key));
        run->setLimits(a.maxIterations, a.maxEvaluations, a.patience);
        std::fprintf(stderr, "resuming from %s\n", a.checkpoint.c_str());
    } else {
        if (a.stage.empty())
            throwInputError("", "--stage", "required (1..6 or 6c) unless resuming a checkpoint");
        evo::EvolutionConfig config = evo::configForStage(a.stage);
        config.seed = a.seed;
        config.maxPopulation = a.maxPopulation;
        config.maxIterations = a.maxIterations;
        config.maxEvaluations = a.maxEvaluations;
        config.patience = a.patience;
        config.cycleTime_s = a.time_s;
        config.controlPeriod_s = model.robot.controlPeriod_s;
        config.jointRanges_deg = model.robot.range_deg;
        if (!a.seedFrom.empty())
            config.seedGaits.push_back(gait::loadGait(a.seedFrom, model.robot.range_deg));
        run = std::make_unique<evo::Evolution>(config, factory, key);
    }
    run->setThreads(a.threads);
    const auto t0 = std::chrono::steady_clock::now();
    int64_t lastCheckpoint = 0;
    auto progress = [&](const evo::EvolutionProgress& p) {
        std::ostringstream s;
        s.precision(4);
        s << "evolve: " << p.evaluations << " evaluations (" << p.simulations
          << " simulated), iteration " << p.iterations << ", population " << p.populationSize << "/"
          << p.maxPopulation << ", best " << p.best.speed_mps << " m/s"
          << (p.best.feasible ? "" : " (infeasible)");
        progressLine(s.str());
        if (!a.checkpoint.empty() && p.evaluations - lastCheckpoint >= a.checkpointEvery) {
            run->saveCheckpoint(a.checkpoint);
            lastCheckpoint = p.evaluations;
        }
        return !interrupted();
    };
    const evo::EvolutionResult r = run->run(progress);
    endProgress();
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!a.checkpoint.empty())
        run->saveCheckpoint(a.checkpoint);
    if (interrupted()) {
        std::fprintf(stderr, "interrupted%s\n",
                     a.checkpoint.empty() ? " (no --checkpoint given: state not saved)"
                                          : (": checkpoint written to " + a.checkpoint).c_str());
    }
    if (!a.out.empty())
        gait::saveGait(r.best, a.out);
    if (!a.history.empty())
        writeFileAtomically(a.history, historyCsv(r));
    Json out = {
        {"stage", run->config().stage},
        {"seed", run->config().seed},
        {"best_speed_mps", r.bestFitness.speed_mps},
        {"best_fitness", r.bestFitness.fitness},
        {"evaluations", r.evaluations},
        {"simulations", r.simulations},
        {"iterations", r.iterations},
        {"population_final", static_cast<int64_t>(r.finalPopulation.size())},
        {"max_population", run->config().maxPopulation},
        {"population_share",
         static_cast<double>(r.finalPopulation.size()) / run->config().maxPopulation},
        {"wall_s", wall},
        {"feasible", r.bestFitness.feasible},
        {"reason", r.bestFitness.reason},
        {"stop_reason", evo::stopReasonName(r.stopReason)},
        {"interrupted", interrupted()},
        {"gait", gait::gaitToJson(r.best)},
        {"warnings", r.warnings},
    };
    std::ostringstream h;
    h.precision(4);
    h << "stage " << run->config().stage << ", seed " << run->config().seed << ": best "
      << r.bestFitness.speed_mps << " m/s ("
      << (r.bestFitness.feasible ? "feasible" : "NOT feasible") << ") after " << r.evaluations
      << " evaluations (" << r.simulations << " simulated), " << r.iterations
      << " iterations, population " << r.finalPopulation.size() << "/"
      << run->config().maxPopulation << ", " << wall << " s\n"
      << gait::gaitToText(r.best);
    emit(a.json, out, h.str());
    return kExitOk;
}

} // namespace

void addEvolveCommand(CLI::App& app, std::function<int()>& selected) {
    auto a = std::make_shared<EvolveArgs>();
    CLI::App* sub =
        app.add_subcommand("evolve", "Evolve a gait with the paper's population-level EA");
    sub->add_option("--stage", a->stage, "Stage preset: 1..6 or 6c (paper, section 4.3)");
    sub->add_option("--seed", a->seed, "Random seed (default 1)");
    sub->add_option("--max-population", a->maxPopulation, "Mp (default 200)");
    sub->add_option("--max-iterations", a->maxIterations,
                    "Stop after this many iterations (0: no limit)");
    sub->add_option("--max-evaluations", a->maxEvaluations,
                    "Stop after this many evaluations (default 3000)");
    sub->add_option("--patience", a->patience,
                    "Stop when the best has not improved for this many iterations");
    sub->add_option("--threads", a->threads,
                    "Worker threads (0: all cores); results do not depend on it");
    sub->add_option("--time", a->time_s, "Ts, simulated seconds per evaluation (default 1.6)");
    sub->add_option("--model", a->modelPath, "Model file (default: bundled Ragno)");
    sub->add_option("--seed-from", a->seedFrom, "Gait to put into the initial population");
    sub->add_option("--out", a->out, "Write the best gait here");
    sub->add_option("--history", a->history, "Write iteration,best,mean,population CSV here");
    sub->add_option("--checkpoint", a->checkpoint,
                    "Checkpoint file: resumed if it exists, written periodically and on Ctrl-C");
    sub->add_option("--checkpoint-every", a->checkpointEvery,
                    "Evaluations between checkpoints (default 200)");
    sub->add_flag("--json", a->json, "One JSON object on stdout");
    sub->callback([a, &selected] { selected = [a] { return runEvolve(*a); }; });
}

} // namespace gs::cli
