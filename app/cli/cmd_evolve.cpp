// gaitstudio-cli evolve --stage N [...]: the paper's staged evolution from the command line.
#include "cli_output.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "engine_option.h"
#include "evaluation/cross_engine.h"
#include "evo/campaign_summary.h"
#include "evo/evo_json.h"
#include "evo/evolution.h"
#include "evo/history_csv.h"
#include "evo/sim_fitness.h"
#include "evo/stage_run.h"
#include "evo/stages.h"
#include "evolve_runs.h"
#include "gait/gait_file.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#ifdef GS_CLI_HAS_MPI
#include "mpi/evo_backend.h"
#endif

namespace gs::cli {

namespace {

struct EvolveArgs {
    std::string stage;
    uint64_t seed = 1;
    int maxPopulation = 200;
    int64_t maxIterations = 0;
    int64_t maxEvaluations = 10000;
    int64_t patience = evo::kPaperPatience;
    int threads = 0;
    double time_s = 1.6;
    std::string fitness = "paper";
    std::string modelPath, seedFrom, out, history, checkpoint, engine;
    int checkpointEvery = 200;
    bool json = false;
    // several runs in one call, the coach, and MPI
    std::string seeds, stages, summary;
    int64_t summaryStep = 0;
    bool summaryByIterations = false;
    bool noCoach = false;
    bool mpi = false;
    double mpiTimeout_s = 60;
};

// What one run needs besides the arguments.
struct RunContext {
    const sim::SimModel& model;
    const std::string& key;
    const evo::FitnessFactory& factory;
    std::shared_ptr<evo::BatchEvaluator> backend; // null: threads
    bool several = false;                         // file names get -stageS-seedN
};

// The coach's pick from an earlier stage of the same seed.
struct CoachGaits {
    std::string fromStage;
    std::vector<gait::Gait> gaits;
};

struct RunOutput {
    int code = kExitOk;
    Json json;
    std::string human;
    std::string stage;
    uint64_t seed = 0;
    evo::EvolutionResult result;
};

std::unique_ptr<evo::Evolution> makeRun(const EvolveArgs& a, const RunContext& ctx,
                                        const CoachGaits& coach, std::vector<std::string>& notes) {
    if (!a.checkpoint.empty() && std::filesystem::exists(a.checkpoint)) {
        auto run = std::make_unique<evo::Evolution>(
            evo::Evolution::resume(a.checkpoint, ctx.factory, ctx.key));
        run->setLimits(a.maxIterations, a.maxEvaluations, a.patience);
        std::fprintf(stderr, "resuming from %s\n", a.checkpoint.c_str());
        return run;
    }
    if (a.stage.empty())
        throwInputError("", "--stage", "required (1..6 or 6c) unless resuming a checkpoint");
    evo::StageRunSettings s;
    s.stage = a.stage;
    s.seed = a.seed;
    s.maxPopulation = a.maxPopulation;
    s.maxIterations = a.maxIterations;
    s.maxEvaluations = a.maxEvaluations;
    s.patience = a.patience;
    s.cycleTime_s = a.time_s;
    s.threads = a.threads;
    s.seedGaits = coach.gaits;
    evo::EvolutionConfig config = evo::stageRunConfig(s, ctx.model, &notes);
    // --seed-from is checked by validateConfig (a gait that does not fit is an error)
    if (!a.seedFrom.empty())
        config.seedGaits.insert(config.seedGaits.begin(),
                                gait::loadGait(a.seedFrom, ctx.model.robot.range_deg));
    return std::make_unique<evo::Evolution>(config, ctx.factory, ctx.key);
}

// Runs to a stop condition with a progress line and periodic checkpoints. False: the MPI job
// is being torn down (the state of the last complete batch is saved when it can be).
bool runWithProgress(evo::Evolution& run, const EvolveArgs& a, evo::EvolutionResult& r) {
    int64_t lastCheckpoint = 0;
    auto progress = [&](const Progress&) {
        const evo::EvolutionStatus p = run.status();
        std::ostringstream s;
        s.precision(4);
        s << "evolve: " << p.simulations << " new evaluations (" << p.evaluations
          << " requests), iteration " << p.iterations << ", population " << p.populationSize << "/"
          << p.maxPopulation << ", best " << p.best.speed_mps << " m/s"
          << (p.best.feasible ? "" : " (infeasible)");
        progressLine(s.str());
        if (!a.checkpoint.empty() && p.evaluations - lastCheckpoint >= a.checkpointEvery) {
            run.saveCheckpoint(a.checkpoint);
            lastCheckpoint = p.evaluations;
        }
        return !interrupted();
    };
#ifndef GS_CLI_HAS_MPI
    r = run.run(progress);
#else
    try {
        r = run.run(progress);
    } catch (const mpi::FarmAborted& e) {
        // The MPI job is being torn down (mpirun's SIGTERM after a rank died, or Ctrl-C): the
        // state of the last complete batch is what a resumed run continues from.
        endProgress();
        if (!a.checkpoint.empty())
            run.saveCheckpoint(a.checkpoint);
        std::fprintf(stderr, "evolve: %s; %s\n", e.what(),
                     a.checkpoint.empty()
                         ? "no --checkpoint given: state not saved"
                         : ("checkpoint of the last complete batch written to " + a.checkpoint +
                            " (run the same command again to resume; start mpirun with "
                            "--enable-recovery to survive a dead rank)")
                               .c_str());
        return false;
    }
#endif
    endProgress();
    return true;
}

// The fastest feasible gait of the final population (sorted by fitness), or null.
Json bestFeasibleSpeed(const evo::EvolutionResult& r) {
    double best = -1e9;
    bool any = false;
    for (const evo::ScoredGait& s : r.finalPopulation)
        if (s.fitness.feasible && (!any || s.fitness.speed_mps > best)) {
            best = s.fitness.speed_mps;
            any = true;
        }
    return any ? Json(best) : Json(nullptr);
}

/// The best gait walked on the other engine (evaluation/cross_engine.h).
Json crossEngineJson(const sim::SimModel& model, const evo::EvolutionResult& r, double time_s) {
    const evaluation::CrossEngineCheck c =
        evaluation::crossEngineCheck(model, r.best, time_s, r.bestFitness.speed_mps);
    return {{"engine", sim::engineName(c.engine)},
            {"done", c.done},
            {"speed_mps", c.done ? Json(c.speed_mps) : Json(nullptr)},
            {"difference", c.done ? Json(c.difference) : Json(nullptr)},
            {"flagged", c.flagged},
            {"note", c.note}};
}

Json runJson(const evo::Evolution& run, const evo::EvolutionResult& r, const EvolveArgs& a,
             const RunContext& ctx, const CoachGaits& coach, double wall) {
    const evo::EvolutionConfig& c = run.config();
    return Json{
        {"stage", c.stage},
        {"seed", c.seed},
        {"model", ctx.model.name},
        {"fitness_mode", a.fitness},
        {"best_speed_mps", r.bestFitness.speed_mps},
        {"best_fitness", r.bestFitness.fitness},
        {"best_feasible_speed_mps", bestFeasibleSpeed(r)},
        {"evaluations_used", r.simulations},
        {"evaluations", r.evaluations},
        {"simulations", r.simulations},
        {"cache_answers", r.evaluations - r.simulations},
        {"iterations", r.iterations},
        {"patience", c.patience},
        {"max_evaluations", c.maxEvaluations},
        {"population_final", static_cast<int64_t>(r.finalPopulation.size())},
        {"max_population", c.maxPopulation},
        {"population_share", static_cast<double>(r.finalPopulation.size()) / c.maxPopulation},
        {"feasible_share", evo::feasibleShare(r)},
        {"coach_from_stage", coach.gaits.empty() ? Json(nullptr) : Json(coach.fromStage)},
        {"seed_gaits", static_cast<int64_t>(c.seedGaits.size())},
        {"wall_s", wall},
        {"feasible", r.bestFitness.feasible},
        {"reason", r.bestFitness.reason},
        {"stop_reason", evo::stopReasonName(r.stopReason)},
        {"interrupted", interrupted()},
        {"gait", gait::gaitToJson(r.best)},
        {"warnings", r.warnings},
        {"engine", sim::engineName(ctx.model.engine)},
        {"cross_engine", crossEngineJson(ctx.model, r, a.time_s)},
    };
}

std::string runText(const evo::Evolution& run, const evo::EvolutionResult& r, double wall) {
    std::ostringstream h;
    h.precision(4);
    h << "stage " << run.config().stage << ", seed " << run.config().seed << ": best "
      << r.bestFitness.speed_mps << " m/s ("
      << (r.bestFitness.feasible ? "feasible" : "NOT feasible") << ") after " << r.simulations
      << " new evaluations (" << r.evaluations - r.simulations << " answered by the cache), "
      << r.iterations << " iterations (" << evo::stopReasonName(r.stopReason) << "), population "
      << r.finalPopulation.size() << "/" << run.config().maxPopulation << ", "
      << std::lround(100 * evo::feasibleShare(r)) << " % of it feasible, " << wall << " s\n"
      << gait::gaitToText(r.best);
    return h.str();
}

RunOutput runOne(const EvolveArgs& args, const RunContext& ctx, const std::string& stage,
                 uint64_t seed, const CoachGaits& coach = {}) {
    EvolveArgs a = args;
    a.stage = stage;
    a.seed = seed;
    if (ctx.several) {
        a.out = perRunPath(args.out, stage, seed);
        a.history = perRunPath(args.history, stage, seed);
        a.checkpoint = perRunPath(args.checkpoint, stage, seed);
    }
    std::vector<std::string> notes;
    std::unique_ptr<evo::Evolution> run = makeRun(a, ctx, coach, notes);
    for (const std::string& note : notes)
        std::fprintf(stderr, "evolve: %s\n", note.c_str());
    run->setThreads(a.threads);
    run->setBatchEvaluator(ctx.backend);
    const auto t0 = std::chrono::steady_clock::now();
    evo::EvolutionResult r;
    if (!runWithProgress(*run, a, r)) {
        RunOutput failed;
        failed.code = kExitFailure;
        return failed;
    }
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
        writeFileAtomically(a.history, evo::historyCsv(r.history));
    RunOutput o;
    o.json = runJson(*run, r, a, ctx, coach, wall);
    o.human = runText(*run, r, wall) +
              "  cross-engine check: " + o.json["cross_engine"]["note"].get<std::string>() + "\n";
    o.stage = run->config().stage;
    o.seed = run->config().seed;
    o.result = std::move(r);
    return o;
}

// The coach's pick for `stage` from the latest earlier stage of the same seed whose gaits fit
// (same encoding: stage 6c learns from stage 1, the discrete stages from each other).
CoachGaits coachFor(const std::vector<std::pair<std::string, std::vector<gait::Gait>>>& earlier,
                    const std::string& stage) {
    const gait::Encoding encoding = evo::stagePreset(stage).encoding;
    for (auto it = earlier.rbegin(); it != earlier.rend(); ++it)
        if (evo::stagePreset(it->first).encoding == encoding)
            return {it->first, it->second};
    return {};
}

int runAll(const EvolveArgs& a, const RunContext& ctx) {
    const bool several = !a.seeds.empty() || !a.stages.empty();
    if (!several) {
        if (!a.summary.empty())
            throwInputError("", "--summary", "needs --seeds or --stages");
        RunOutput o = runOne(a, ctx, a.stage, a.seed);
        if (o.code == kExitOk)
            emit(a.json, o.json, o.human);
        return o.code;
    }
    const std::vector<uint64_t> seeds =
        a.seeds.empty() ? std::vector<uint64_t>{a.seed} : parseSeedList(a.seeds, "--seeds");
    std::vector<std::string> stages;
    if (!a.stages.empty())
        stages = parseStageList(a.stages, "--stages");
    else if (!a.stage.empty())
        stages = {a.stage};
    else
        throwInputError("", "--stages", "--stage or --stages is required with --seeds");
    RunContext c = ctx;
    c.several = true;
    Json runs = Json::array();
    std::string human;
    std::vector<evo::StageHistory> finished;
    // per seed: the stages run so far and the coach's pick of each
    std::map<uint64_t, std::vector<std::pair<std::string, std::vector<gait::Gait>>>> learned;
    for (const std::string& stage : stages) {
        if (interrupted())
            break;
        for (uint64_t seed : seeds) {
            const CoachGaits coach = a.noCoach ? CoachGaits{} : coachFor(learned[seed], stage);
            RunOutput o = runOne(a, c, stage, seed, coach);
            if (o.code != kExitOk)
                return o.code;
            learned[seed].emplace_back(o.stage, evo::coachPick(o.result));
            runs.push_back(std::move(o.json));
            human += o.human + "\n";
            finished.push_back({o.stage, std::move(o.result.history)});
            if (interrupted())
                break;
        }
    }
    Json out = {{"runs", runs}};
    if (!a.summary.empty()) {
        const evo::HistoryAxis axis =
            a.summaryByIterations ? evo::HistoryAxis::Iterations : evo::HistoryAxis::Evaluations;
        writeFileAtomically(a.summary, evo::campaignSummaryCsv(
                                           evo::summarizeCampaign(finished, a.summaryStep, axis)));
        out["summary"] = a.summary;
        human += "summary over seeds written to " + a.summary + "\n";
    }
    emit(a.json, out, human);
    return kExitOk;
}

int runEvolve(const EvolveArgs& a) {
    installInterruptHandler();
    sim::SimModel model = a.modelPath.empty() ? sim::defaultModel() : sim::loadModel(a.modelPath);
    applyEngine(model, a.engine);
    const evo::FitnessMode mode = evaluation::fitnessModeFromName(a.fitness, "--fitness");
    const std::string key = evo::fitnessKey(model, a.time_s, mode);
    const auto factory = evo::simFitnessFactory(model, a.time_s, mode);
    RunContext ctx{model, key, factory, nullptr, false};
    if (!a.mpi)
        return runAll(a, ctx);
#ifdef GS_CLI_HAS_MPI
    mpi::Session session;
    mpi::Session::catchTermination();
    const mpi::TaskHandler handler = mpi::evaluationHandler(key, factory, model.robot.range_deg);
    if (!session.isRoot()) {
        mpi::serveTasks(session, handler);
        return kExitOk;
    }
    if (session.size() > 1 && !mpi::Session::launcherSurvivesRankFailure())
        std::fprintf(stderr,
                     "evolve: %d MPI ranks; a rank that dies aborts the whole job "
                     "(mpirun --enable-recovery lets rank 0 re-issue its work)\n",
                     session.size());
    mpi::FarmOptions fo;
    fo.timeout_s = a.mpiTimeout_s;
    fo.abortRequested = [] { return mpi::Session::terminating() || interrupted(); };
    mpi::TaskFarm farm(session, fo, handler);
    ctx.backend = std::make_shared<mpi::MpiBatchEvaluator>(farm, key);
    const int code = runAll(a, ctx);
    ctx.backend.reset();
    farm.stop();
    return code;
#else
    throwInputError("", "--mpi", "this gaitstudio-cli was built without MPI");
#endif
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
                    "Safety cap: stop after this many new evaluations (the cache's answers are "
                    "no work; default 10000, 0: none)");
    sub->add_option("--patience", a->patience,
                    "The paper's stop: when the best has not improved for this many iterations "
                    "(default 1000, 0: never)");
    sub->add_option("--fitness", a->fitness,
                    "paper: eq. 5, distance/time, feasible or not (default); feasible: "
                    "infeasible gaits get speed - 1 m/s (feasibility is reported either way)");
    sub->add_flag("--no-coach", a->noCoach,
                  "With --stages: do not hand each stage's best gaits to the next stage of the "
                  "same seed (the coach, paper section 4.3, is on by default)");
    sub->add_option("--threads", a->threads,
                    "Worker threads (0: all cores); results do not depend on it");
    sub->add_option("--time", a->time_s, "Ts, simulated seconds per evaluation (default 1.6)");
    sub->add_option("--model", a->modelPath,
                    "Model file (default: bundled Ragno), e.g. one written by identify --out "
                    "(section 7: evolving on the identified model)");
    addEngineOption(sub, a->engine);
    sub->add_option("--seed-from", a->seedFrom, "Gait to put into the initial population");
    sub->add_option("--out", a->out, "Write the best gait here");
    sub->add_option("--history", a->history, "Write iteration,best,mean,population CSV here");
    sub->add_option("--checkpoint", a->checkpoint,
                    "Checkpoint file: resumed if it exists, written periodically and on Ctrl-C");
    sub->add_option("--checkpoint-every", a->checkpointEvery,
                    "Evaluations between checkpoints (default 200)");
    sub->add_flag("--json", a->json, "One JSON object on stdout");
    sub->add_option("--seeds", a->seeds,
                    "Several runs: seeds like 1-10 or 1,3,5-7 (output: a JSON array \"runs\"; "
                    "--out/--history/--checkpoint get -stageS-seedN)");
    sub->add_option("--stages", a->stages, "Several runs: stages like 2-6 or 1,3,6c");
    sub->add_option("--summary", a->summary,
                    "With --seeds/--stages: CSV of the mean best fitness over seeds per stage "
                    "and evaluation count (sd, min, max; the paper's Fig. 14)");
    addSummaryRowOptions(sub, "--summary-", a->summaryStep, a->summaryByIterations);
    sub->add_flag("--mpi", a->mpi,
                  "Distribute the evaluations over MPI ranks (mpirun -n N ... --mpi); rank 0 "
                  "runs the EA, results as with threads");
    sub->add_option("--mpi-timeout", a->mpiTimeout_s,
                    "Seconds without an answer after which a rank counts as dead and its work "
                    "is re-issued (default 60; at least 20x the slowest evaluation)");
    sub->callback([a, &selected] { selected = [a] { return runEvolve(*a); }; });
}

} // namespace gs::cli
