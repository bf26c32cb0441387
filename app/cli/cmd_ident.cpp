// gaitstudio-cli compare | identify | diagnose | synthesize: the reality-gap workbench.
#include "cli_output.h"
#include "cmd_bench_diagnose.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "engine_option.h"
#include "ident/bench_compare.h"
#include "ident/bench_identify.h"
#include "ident/diagnose.h"
#include "ident/diagnose_loop.h"
#include "ident/identify.h"
#include "ident/synthesize.h"
#include "ident/table1.h"
#include "sim/bench_model.h"
#include "sim/parameters.h"

#include <cstdio>
#include <sstream>

#ifdef GS_CLI_HAS_MPI
#include "mpi/ident_backend.h"
#endif

namespace gs::cli {

namespace {

sim::SimModel modelOrDefault(const std::string& path, const std::string& engine) {
    sim::SimModel model = path.empty() ? sim::defaultModel() : sim::loadModel(path);
    applyEngine(model, engine);
    return model;
}

std::vector<std::string> splitList(const std::string& s) {
    std::vector<std::string> out;
    std::stringstream ss(s);
    std::string item;
    while (std::getline(ss, item, ','))
        if (!item.empty())
            out.push_back(item);
    return out;
}

/// The servo bench's model (sim/bench_simulator.h) is a one-joint ODE world of its own.
void requireOdeForBench(const std::string& engine) {
    if (!engine.empty() && engine != "ode")
        throwInputError("", "--engine",
                        "a servo bench data set is simulated by the bench's own ODE model only",
                        engine);
}

struct CommonArgs {
    std::string dataset, modelPath, engine;
    int threads = 0;
    bool json = false;
};

/// compare on a data set of bench experiments: the bench model (--model names a bench robot
/// file; default the bundled sts3215-bench), mean absolute angle error in rad.
int runCompareBench(const CommonArgs& a, const ident::Dataset& data) {
    const sim::BenchModel model =
        a.modelPath.empty() ? sim::loadDefaultBenchModel() : sim::loadBenchModel(a.modelPath);
    const ident::BenchComparison r = ident::compareBench(model, data, a.threads);
    Json experiments = Json::array();
    std::ostringstream h;
    h.precision(4);
    h << "bench model '" << model.name << "' (effects " << r.effects << ") vs " << data.folder
      << ": mean absolute angle error " << r.angleMae_rad << " rad over " << r.samples
      << " samples (mean of experiments " << r.angleMaeOfExperiments_rad << ")\n";
    for (const auto& x : r.experiments) {
        experiments.push_back({{"id", x.id},
                               {"trajectory", x.trajectory},
                               {"kp", x.kp},
                               {"mass_kg", x.mass_kg},
                               {"length_m", x.length_m},
                               {"samples", x.samples},
                               {"angle_mae_rad", x.angleMae_rad},
                               {"angle_max_rad", x.angleMax_rad},
                               {"blew_up", x.blewUp}});
        h << "  " << x.id << ": " << x.angleMae_rad << " rad" << (x.blewUp ? " (blew up)" : "")
          << "\n";
    }
    emit(a.json,
         {{"setup", "bench"},
          {"model", model.name},
          {"model_file", model.sourceFile},
          {"friction", r.friction},
          {"effects", r.effects},
          {"angle_mae_rad", r.angleMae_rad},
          {"angle_mae_rad_mean_of_experiments", r.angleMaeOfExperiments_rad},
          {"samples", r.samples},
          {"wall_s", r.wall_s},
          {"experiments", experiments}},
         h.str());
    return kExitOk;
}

int runCompare(const CommonArgs& a) {
    const ident::Dataset data = ident::loadDataset(a.dataset);
    if (ident::isBenchDataset(data)) {
        requireOdeForBench(a.engine);
        return runCompareBench(a, data);
    }
    const sim::SimModel model = modelOrDefault(a.modelPath, a.engine);
    ident::CompareOptions o;
    o.threads = a.threads;
    const ident::ComparisonResult r = ident::compareModel(model, data, o);
    std::ostringstream h;
    h.precision(4);
    h << "model '" << model.name << "' vs " << data.folder << ": total error (eq. 8) "
      << r.totalError << ", held-out " << r.heldOutError << "\n";
    for (const auto& s : r.experiments)
        h << "  " << s.id << (s.weight == 0 ? " (held out)" : "") << ": error " << s.error
          << " m, rms distance " << s.rmsDistance * 1000 << " mm\n";
    h << "worst windows:\n";
    for (const auto& w : r.worstWindows)
        h << "  " << w.activity << " (mean residual " << w.meanResidual << ")\n";
    int adequate = 0;
    for (const auto& t : r.residualTests)
        adequate += t.adequate();
    h << adequate << " of " << r.residualTests.size()
      << " scored channels pass the residual tests\n";
    emit(a.json, ident::comparisonToJson(r), h.str());
    return kExitOk;
}

struct IdentifyArgs : CommonArgs {
    std::string effects, optimizer = "cmaes", out, parameters, holdOut;
    int maxEvaluations = -1; // -1: 60 for the robot, 400 for a bench data set
    int refine = 10;
    uint64_t seed = 1;
    bool table = false;
    int repetitions = 1;
    std::string method = "staged";
};

/// identify on a data set of bench experiments: the bench model's servo and friction
/// parameters (ident/bench_identify.h); --out writes a bench robot file.
int runIdentifyBench(const IdentifyArgs& a, const ident::Dataset& data) {
    const sim::BenchModel start =
        a.modelPath.empty() ? sim::loadDefaultBenchModel() : sim::loadBenchModel(a.modelPath);
    ident::BenchFitOptions o;
    o.parameters = splitList(a.parameters);
    o.maxEvaluations = a.maxEvaluations < 0 ? 400 : a.maxEvaluations;
    o.threads = a.threads;
    if (!a.holdOut.empty())
        o.holdOut = ident::parseBenchHoldOut(a.holdOut);
    o.progress = [](const Progress& p) {
        progressLine("identify (bench): " + std::to_string(p.done) +
                     " evaluations, best angle error " + std::to_string(p.best) + " rad");
        return !interrupted();
    };
    installInterruptHandler();
    const ident::BenchFitResult r = ident::identifyBench(start, data, o);
    endProgress();
    if (!a.out.empty()) {
        sim::BenchModel m = r.model;
        m.robot.name = "identified from " + data.folder;
        writeFileAtomically(a.out, sim::benchModelToJson(m));
    }
    Json params = Json::array();
    std::ostringstream h;
    h.precision(4);
    h << "bench fit on " << r.fitIds.size() << " experiments: angle error " << r.fitBefore_rad
      << " -> " << r.fitAfter_rad << " rad; held out (" << r.heldOutIds.size()
      << "): " << r.heldOutBefore_rad << " -> " << r.heldOutAfter_rad << " rad; " << r.evaluations
      << " evaluations, " << r.wall_s << " s\n";
    for (const auto& p : r.parameters) {
        params.push_back({{"name", p.name},
                          {"unit", p.unit},
                          {"start", p.start},
                          {"value", p.value},
                          {"min", p.min},
                          {"max", p.max}});
        h << "  " << p.name << " = " << p.value << " " << p.unit << "  (start " << p.start << ")\n";
    }
    Json out = {{"setup", "bench"},
                {"friction", sim::bamFrictionName(r.model)},
                {"effects", sim::benchEffectList(r.model)},
                {"fit_angle_mae_rad_before", r.fitBefore_rad},
                {"fit_angle_mae_rad_after", r.fitAfter_rad},
                {"heldout_angle_mae_rad_before", r.heldOutBefore_rad},
                {"heldout_angle_mae_rad_after", r.heldOutAfter_rad},
                {"fit_experiments", r.fitIds},
                {"heldout_experiments", r.heldOutIds},
                {"parameters", params},
                {"evaluations", r.evaluations},
                {"wall_s", r.wall_s}};
    if (!a.holdOut.empty())
        out["hold_out"] = ident::benchHoldOutText(o.holdOut);
    emit(a.json, out, h.str());
    return kExitOk;
}

/// --hold-out chooses the bench split; a robot data set has its own (weight 0).
void requireBenchForHoldOut(const std::string& holdOut) {
    if (!holdOut.empty())
        throwInputError("", "--hold-out", "applies to bench data sets (setup bench) only", holdOut);
}

int runIdentify(const IdentifyArgs& a) {
    const ident::Dataset data = ident::loadDataset(a.dataset);
    if (ident::isBenchDataset(data)) {
        requireOdeForBench(a.engine);
        return runIdentifyBench(a, data);
    }
    requireBenchForHoldOut(a.holdOut);
    sim::SimModel model = modelOrDefault(a.modelPath, a.engine);
    for (const auto& e : splitList(a.effects)) {
        if (!sim::findEffect(e))
            throwInputError("", "--effects", "unknown effect", e);
        sim::setEffectEnabled(model, e, true);
    }
    ident::IdentifyOptions o;
    if (a.optimizer == "ea")
        o.optimizer = ident::Optimizer::EA;
    else if (a.optimizer == "cmaes")
        o.optimizer = ident::Optimizer::CMAES;
    else
        throwInputError("", "--optimizer", "must be ea or cmaes", a.optimizer);
    if (a.method == "paper")
        o.optimizer = ident::Optimizer::Paper;
    else if (a.method != "staged")
        throwInputError("", "--method", "must be staged or paper", a.method);
    o.parameters = splitList(a.parameters);
    for (const auto& p : o.parameters)
        sim::parameterInfo(p); // names an unknown one
    o.maxEvaluations = a.maxEvaluations < 0 ? 60 : a.maxEvaluations;
    o.refineIterations = a.refine;
    o.seed = a.seed;
    o.threads = a.threads;
    o.progress = [](const Progress& p) {
        progressLine("identify: " + p.stage + ", " + std::to_string(p.done) + " evaluations (" +
                     std::to_string(static_cast<int>(100 * p.fraction)) + " %), best error " +
                     std::to_string(p.best));
        return !interrupted();
    };
    if (a.repetitions < 1)
        throwInputError("", "--repetitions", "must be at least 1", std::to_string(a.repetitions));
    installInterruptHandler();
    std::vector<uint64_t> seeds;
    const std::vector<ident::IdentifyResult> runs =
        ident::identifyRepeated(model, data, o, a.repetitions, &seeds);
    endProgress();
    // The run with the lowest fit error is the one reported in full and written by --out.
    size_t bestRun = 0;
    for (size_t k = 1; k < runs.size(); ++k)
        if (runs[k].errorAfter < runs[bestRun].errorAfter)
            bestRun = k;
    const ident::IdentifyResult& r = runs[bestRun];
    const ident::Table1 table = ident::paperTable1(runs, seeds);
    if (!a.out.empty()) {
        sim::SimModel m = r.model;
        m.name = "identified from " + data.folder;
        sim::saveModel(m, a.out);
    }
    std::ostringstream h;
    h.precision(4);
    h << "error " << r.errorBefore << " -> " << r.errorAfter << " (held-out " << r.heldOutBefore
      << " -> " << r.heldOutAfter << "), " << r.evaluations << " evaluations, " << r.wall_s << " s"
      << (runs.size() > 1 ? " (best of " + std::to_string(runs.size()) + " runs, seed " +
                                std::to_string(seeds[bestRun]) + ")"
                          : std::string())
      << "\n";
    for (const auto& p : r.parameters)
        h << "  " << p.name << " = " << p.value << " " << p.unit << "  [" << p.ciLow << ", "
          << p.ciHigh << "]" << (p.identifiable ? "" : "  (not identifiable from these data)")
          << "\n";
    if (a.table) {
        h << ident::table1Text(table);
    } else {
        h << "experiment        measured  before   after   error% before -> after\n";
        for (const auto& t : r.table)
            h << "  " << t.id << "  " << t.measured << "  " << t.simulatedBefore << "  "
              << t.simulatedAfter << "  " << t.errorPercentBefore << " -> " << t.errorPercentAfter
              << "\n";
    }
    Json out = ident::identifyToJson(r);
    if (interrupted() && static_cast<int>(runs.size()) < a.repetitions) {
        const std::string warning = "interrupted: Table 1 averages the " +
                                    std::to_string(runs.size()) + " of " +
                                    std::to_string(a.repetitions) + " repetitions that completed";
        out["cancelled"] = true;
        out["warnings"].push_back(warning);
        h << "warning: " << warning << "\n";
    }
    out["table1"] = ident::table1ToJson(table);
    Json perRun = Json::array();
    for (size_t k = 0; k < runs.size(); ++k) {
        Json params = Json::object();
        for (const auto& p : runs[k].parameters)
            params[p.name] = p.value;
        perRun.push_back({{"seed", seeds[k]},
                          {"error_after", runs[k].errorAfter},
                          {"heldout_after", runs[k].heldOutAfter},
                          {"evaluations", runs[k].evaluations},
                          {"wall_s", runs[k].wall_s},
                          {"parameters", params}});
    }
    out["runs"] = perRun;
    emit(a.json, out, h.str());
    return kExitOk;
}

struct DiagnoseArgs : CommonArgs {
    std::string candidates, out, holdOut;
    bool loop = false;
    int maxSteps = 4;
    int candidateEvaluations = 100, refitEvaluations = 400, refineEvaluations = 300;
    std::string channels = "all";
    bool mpi = false;
    double mpiTimeout_s = 3600;
};

int runDiagnose(const DiagnoseArgs& a) {
    const ident::Dataset data = ident::loadDataset(a.dataset);
    if (ident::isBenchDataset(data)) {
        requireOdeForBench(a.engine);
        return runDiagnoseBench({a.modelPath, a.out, a.candidates, a.threads, a.json, a.loop,
                                 a.candidateEvaluations, a.refitEvaluations, a.refineEvaluations,
                                 a.holdOut},
                                data);
    }
    requireBenchForHoldOut(a.holdOut);
    if (!a.out.empty() && !a.loop)
        throwInputError("", "--out", "on Ragno data sets --out writes the model --loop ends with");
    const sim::SimModel model = modelOrDefault(a.modelPath, a.engine);
    ident::DiagnoseOptions o;
    o.threads = a.threads;
    o.candidates = splitList(a.candidates);
    o.allChannels = a.channels == "all";
    const ProgressCallback progress = [](const Progress& p) {
        progressLine("diagnose: " + std::to_string(static_cast<int>(100 * p.fraction)) + " % " +
                     p.stage);
        return !interrupted();
    };
    installInterruptHandler();
    ident::DiagnoseResult r;
    ident::DiagnoseLoopResult loop;
    const auto run = [&] {
        if (!a.loop) {
            o.progress = progress;
            r = ident::diagnose(model, data, o);
            return;
        }
        ident::DiagnoseLoopOptions lo;
        lo.diagnose = o;
        lo.maxSteps = a.maxSteps;
        lo.progress = progress;
        loop = ident::diagnoseLoop(model, data, lo);
    };
    if (!a.mpi) {
        run();
    } else {
#ifdef GS_CLI_HAS_MPI
        // Every rank loads the data set; rank 0 diagnoses, the others fit candidates.
        mpi::Session session;
        mpi::Session::catchTermination();
        const mpi::TaskHandler handler = mpi::candidateHandler(data, a.threads);
        if (!session.isRoot()) {
            mpi::serveTasks(session, handler);
            return kExitOk;
        }
        mpi::FarmOptions fo;
        fo.timeout_s = a.mpiTimeout_s;
        fo.unit = "candidate fit";
        fo.abortRequested = [] { return mpi::Session::terminating() || interrupted(); };
        mpi::TaskFarm farm(session, fo, handler);
        o.candidateBackend = mpi::candidateBackend(farm);
        run();
        farm.stop();
#else
        throwInputError("", "--mpi", "this gaitstudio-cli was built without MPI");
#endif
    }
    endProgress();
    std::ostringstream h;
    h.precision(3);
    const auto rankingText = [&h](const ident::DiagnoseResult& d) {
        h << "ranking (" << d.wall_s << " s):\n";
        for (const auto& c : d.ranking)
            h << "  " << c.effect << (c.significant ? " *" : "  ") << " score " << c.score
              << ", held-out " << c.heldoutBefore << " -> " << c.heldoutAfter << " ("
              << ident::errorMeasureName(c.measure) << "), fit " << c.errorBefore << " -> "
              << c.errorAfter << ", dBIC " << c.deltaBic << "\n";
    };
    if (!a.loop) {
        h << "verdict: " << r.verdict << "\n" << r.explanation << "\n\n";
        rankingText(r);
        emit(a.json, ident::diagnoseToJson(r), h.str());
        return kExitOk;
    }
    for (size_t i = 0; i < loop.steps.size(); ++i) {
        const ident::DiagnoseLoopStep& s = loop.steps[i];
        h << "step " << i + 1 << ": " << s.added << (s.joint.empty() ? "" : " on " + s.joint)
          << ", held-out " << s.heldoutBefore << " -> " << s.heldoutAfter << " ("
          << ident::errorMeasureName(s.measure) << ")\n"
          << s.diagnosis.explanation << "\n";
        rankingText(s.diagnosis);
        h << "\n";
    }
    const auto named = [&loop](const char* separator) {
        std::string text;
        for (const auto& e : loop.named)
            text += (text.empty() ? "" : separator) + e;
        return text.empty() ? std::string("nothing") : text;
    };
    h << "named: " << named(", ")
      << (loop.cancelled     ? " (cancelled)"
          : loop.endedAtNone ? ", then none"
                             : " (steps ran out before none)")
      << " in " << loop.wall_s << " s\n";
    Json out = ident::diagnoseLoopToJson(loop);
    if (!a.out.empty()) {
        sim::SimModel final_ = loop.model;
        final_.name = model.name + " + " + named(" + ");
        sim::saveModel(final_, a.out);
        out["out"] = a.out;
        h << "wrote the final model to " << a.out << "\n";
    }
    emit(a.json, out, h.str());
    return kExitOk;
}

struct SynthesizeArgs {
    std::string truth, out, noise = "default", engine;
    uint64_t seed = 1;
    bool json = false;
};

int runSynthesize(const SynthesizeArgs& a) {
    sim::SimModel truth = sim::loadModel(a.truth);
    applyEngine(truth, a.engine); // data from the other engine: an engine gap of known size
    ident::SynthesizeOptions o;
    o.seed = a.seed;
    if (a.noise == "none")
        o.noise = ident::NoiseLevels::none();
    else if (a.noise != "default")
        throwInputError("", "--noise", "must be default or none", a.noise);
    const ident::Dataset d = ident::synthesizeDataset(truth, o);
    ident::saveDataset(d, a.out);
    emit(a.json,
         {{"out", a.out},
          {"experiments", d.experiments.size()},
          {"noise", a.noise},
          {"seed", a.seed}},
         "wrote " + std::to_string(d.experiments.size()) + " experiments to " + a.out + "\n");
    return kExitOk;
}

void addCommon(CLI::App* sub, CommonArgs& a) {
    sub->add_option("dataset", a.dataset, "Data set folder (or its dataset.json)")->required();
    sub->add_option("--model", a.modelPath,
                    "Model file (default: bundled Ragno, no effects; for a bench data set a "
                    "bench robot file, default the bundled sts3215-bench)");
    sub->add_option("--threads", a.threads, "Worker threads (0: all cores)");
    addEngineOption(sub, a.engine);
    sub->add_flag("--json", a.json, "One JSON object on stdout");
}

} // namespace

void addIdentCommands(CLI::App& app, std::function<int()>& selected) {
    auto c = std::make_shared<CommonArgs>();
    CLI::App* compare = app.add_subcommand("compare", "Compare a model with measurements");
    addCommon(compare, *c);
    compare->callback([c, &selected] { selected = [c] { return runCompare(*c); }; });

    auto i = std::make_shared<IdentifyArgs>();
    CLI::App* identify =
        app.add_subcommand("identify", "Fit the model's parameters to measurements");
    addCommon(identify, *i);
    identify->add_option("--effects", i->effects, "Effects to enable first, e.g. backlash,latency");
    identify->add_option("--optimizer", i->optimizer, "ea (the paper's) or cmaes (default)");
    identify->add_option("--method", i->method,
                         "staged (default: --optimizer over the whole box, then over the box "
                         "narrowed where the best agree) or paper (the paper's procedure: three "
                         "EA runs with Mp = 100, then the search space narrowed strongly for k "
                         "and omega_max, slightly for the masses, and a fourth run)");
    identify->add_option("--parameters", i->parameters,
                         "Parameters to fit (default: base + enabled effects')");
    identify->add_option("--max-evaluations", i->maxEvaluations,
                         "Global search budget (default 60; 0: local only; bench data: Nelder-Mead "
                         "evaluations, default 400)");
    identify->add_option(
        "--hold-out", i->holdOut,
        "Bench data: which logs are held out of the fit (rank and judge): kp[=GAIN,...] "
        "(default 12,32), trajectory[=NAME,...] (default sin_sin); without it, "
        "weight 0, else kp 12 and 32");
    identify->add_option("--refine-iterations", i->refine,
                         "Levenberg-Marquardt iterations (default 10)");
    identify->add_option("--seed", i->seed, "Random seed");
    identify->add_option("--out", i->out,
                         "Write the identified model here (of several repetitions: the one with "
                         "the lowest fit error)");
    identify->add_flag("--table", i->table,
                       "Print the paper's Table 1: per gait experiment the measured forward "
                       "speed, simulated before and after, relative error % (always in --json)");
    identify->add_option("--repetitions", i->repetitions,
                         "Identification runs (seeds --seed, --seed + 1, ...) Table 1 averages "
                         "over, with the standard deviation (default 1; the paper: 10)");
    identify->callback([i, &selected] { selected = [i] { return runIdentify(*i); }; });

    auto d = std::make_shared<DiagnoseArgs>();
    CLI::App* diag =
        app.add_subcommand("diagnose", "Find the physical effect the model is missing");
    addCommon(diag, *d);
    diag->add_option("--candidates", d->candidates,
                     "Effects to try (default: all not in the model)");
    diag->add_option("--channels", d->channels,
                     "What floor candidates are fitted and judged on: 'all' (every measured "
                     "channel in units of the sensor noise, default) or 'scored' (paper eq. 8)")
        ->check(CLI::IsMember({"scored", "all"}));
    diag->add_flag("--loop", d->loop, "Add the winner, re-identify, diagnose again until none");
    diag->add_option("--out", d->out,
                     "With --loop: write the final model (a model file; on bench data a bench "
                     "robot file)");
    diag->add_option("--max-steps", d->maxSteps,
                     "With --loop on Ragno data: diagnoses at most (default 4)")
        ->check(CLI::Range(1, 12));
    diag->add_option("--candidate-evaluations", d->candidateEvaluations,
                     "Bench data: Nelder-Mead evaluations per candidate fit (default 100)");
    diag->add_option("--refine-evaluations", d->refineEvaluations,
                     "Bench data: evaluations that fit the three best candidates on (default "
                     "300; 0: rank by the first fits)");
    diag->add_option("--refit-evaluations", d->refitEvaluations,
                     "Bench data: evaluations of each re-identification (default 400)");
    diag->add_option(
        "--hold-out", d->holdOut,
        "Bench data: which logs are held out of the fit (rank and judge): kp[=GAIN,...] "
        "(default 12,32), trajectory[=NAME,...] (default sin_sin); without it, "
        "weight 0, else kp 12 and 32");
    diag->add_flag("--mpi", d->mpi,
                   "Fit the candidates on MPI ranks (mpirun -n N ... --mpi); same result");
    diag->add_option("--mpi-timeout", d->mpiTimeout_s,
                     "Seconds without an answer after which a rank counts as dead (default 3600)");
    diag->callback([d, &selected] { selected = [d] { return runDiagnose(*d); }; });

    auto s = std::make_shared<SynthesizeArgs>();
    CLI::App* syn = app.add_subcommand("synthesize",
                                       "Make a data set of the standard experiments from a model");
    syn->add_option("--model", s->truth, "The 'true' model (any effects)")->required();
    syn->add_option("--out", s->out, "Data set folder to write")->required();
    syn->add_option("--seed", s->seed, "Noise seed");
    syn->add_option("--noise", s->noise, "default or none");
    addEngineOption(syn, s->engine);
    syn->add_flag("--json", s->json, "One JSON object on stdout");
    syn->callback([s, &selected] { selected = [s] { return runSynthesize(*s); }; });
}

} // namespace gs::cli
