#include "evo/evolution.h"
#include "evo/operators.h"
#include "evo/worker_pool.h"
#include "gait/phenotype_key.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <thread>

namespace gs::evo {

namespace {

constexpr int64_t kListedFailures = 20;
constexpr int64_t kRequestsPerEvaluation = 10;

int resolveThreads(int threads) {
    if (threads > 0)
        return threads;
    const unsigned hw = std::thread::hardware_concurrency();
    return hw > 0 ? static_cast<int>(hw) : 1;
}

double meanFitness(const std::vector<Individual>& population) {
    double sum = 0;
    int64_t n = 0;
    for (const Individual& i : population)
        if (std::isfinite(i.fitness.fitness)) {
            sum += i.fitness.fitness;
            ++n;
        }
    return n > 0 ? sum / static_cast<double>(n) : 0.0;
}

std::string shortNumber(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.4g", v);
    return text;
}

} // namespace

Evolution::Evolution(EvolutionConfig config, FitnessFactory factory, std::string modelKey)
    : config_(std::move(config)), factory_(std::move(factory)), cache_(std::move(modelKey)) {
    validateConfig(config_);
    Rng rng(config_.seed);
    state_.rng = rng.state();
}

Evolution::Evolution(EvolutionConfig config, FitnessFactory factory, EvaluationCache cache,
                     EvolutionState state)
    : config_(std::move(config)), factory_(std::move(factory)), cache_(std::move(cache)),
      state_(std::move(state)) {
    validateConfig(config_);
}

void Evolution::setLimits(int64_t maxIterations, int64_t maxEvaluations, int64_t patience) {
    EvolutionConfig c = config_;
    c.maxIterations = maxIterations;
    c.maxEvaluations = maxEvaluations;
    c.patience = patience;
    validateConfig(c);
    config_ = std::move(c);
}

void Evolution::setThreads(int threads) {
    EvolutionConfig c = config_;
    c.threads = threads;
    validateConfig(c);
    config_ = std::move(c);
}

gait::Gait Evolution::phenotypeOf(const Individual& individual, const std::string& name) const {
    return gait::toGait(individual.genotype, name);
}

void Evolution::evaluate(std::vector<Individual>& individuals, BatchEvaluator& pool) {
    // Cache first; equal phenotypes within the list are simulated once.
    std::vector<gait::Gait> missing;
    std::vector<std::string> missingKeys;
    std::map<std::string, size_t> pending;
    for (Individual& ind : individuals) {
        const gait::Gait phenotype = phenotypeOf(ind, "candidate");
        ind.phenotypeKey = gait::phenotypeKey(phenotype);
        if (cache_.find(ind.phenotypeKey) || pending.count(ind.phenotypeKey))
            continue;
        pending.emplace(ind.phenotypeKey, missing.size());
        missing.push_back(phenotype);
        missingKeys.push_back(ind.phenotypeKey);
    }
    std::vector<std::pair<size_t, std::string>> failures;
    std::vector<FitnessResult> results = pool.evaluate(missing, &failures);
    for (const auto& [index, message] : failures) {
        ++state_.failedEvaluations;
        if (state_.failedEvaluations <= kListedFailures)
            state_.warnings.push_back("evaluation of phenotype " + missingKeys[index] +
                                      " failed (unfit): " + message);
        else if (state_.failedEvaluations == kListedFailures + 1)
            state_.warnings.push_back("further failed evaluations are not listed");
    }
    for (size_t i = 0; i < results.size(); ++i) {
        if (std::isnan(results[i].fitness)) { // NaN would break every comparison
            results[i].fitness = -std::numeric_limits<double>::infinity();
            results[i].feasible = false;
            results[i].reason +=
                results[i].reason.empty() ? "fitness was NaN" : "; fitness was NaN";
        }
        cache_.insert(missingKeys[i], results[i]);
    }
    for (Individual& ind : individuals)
        ind.fitness = *cache_.find(ind.phenotypeKey);
    state_.evaluations += static_cast<int64_t>(individuals.size());
    state_.simulations += static_cast<int64_t>(missing.size());
}

void Evolution::recordHistory() {
    HistoryPoint h;
    h.iteration = state_.iterations;
    h.evaluations = state_.simulations; // new work: the cache's answers are not counted
    h.populationSize = static_cast<int>(state_.population.size());
    h.meanFitness = meanFitness(state_.population);
    if (state_.best) {
        h.bestFitness = state_.best->fitness.fitness;
        h.bestSpeed_mps = state_.best->fitness.speed_mps;
    }
    state_.history.push_back(h);
}

void Evolution::initialise(BatchEvaluator& pool) {
    Rng rng;
    rng.setState(state_.rng);
    const int mp = config_.maxPopulation;
    size_t size = static_cast<size_t>(rng.intIn(2, mp - 1));

    std::vector<Individual> population;
    for (size_t i = 0; i < config_.seedGaits.size(); ++i) {
        const gait::Gait& seed = config_.seedGaits[i];
        if (population.size() + 1 >= static_cast<size_t>(mp)) {
            state_.warnings.push_back("only the first " + std::to_string(population.size()) +
                                      " seed gaits fit below the maximum population");
            break;
        }
        const gait::Gait recast = gait::withRules(seed, config_.rules);
        if (gait::phenotypeKey(recast) != gait::phenotypeKey(seed))
            state_.warnings.push_back("seed gait " + std::to_string(i) + " (" + seed.name +
                                      ") plays differently under the rules " +
                                      gait::rulesText(config_.rules));
        Individual ind;
        ind.genotype = gait::toGenotype(recast);
        population.push_back(std::move(ind));
    }
    size = std::max(size, population.size());
    while (population.size() < size) {
        Individual ind;
        ind.genotype = randomGenotype(config_, rng);
        population.push_back(std::move(ind));
    }
    for (Individual& ind : population)
        ind.id = state_.nextId++;
    evaluate(population, pool);

    state_.population = std::move(population);
    for (const Individual& ind : state_.population)
        if (!state_.best || ind.fitness.fitness > state_.best->fitness.fitness)
            state_.best = ind;
    state_.bestIteration = 0;
    state_.rng = rng.state();
    state_.initialised = true;
    recordHistory();
}

void Evolution::runBatch(BatchEvaluator& pool) {
    Rng rng;
    rng.setState(state_.rng);
    EventCounts events = state_.events;
    const std::vector<Individual>& pop = state_.population;
    const double mp = config_.maxPopulation;

    std::vector<size_t> alive(pop.size());
    for (size_t i = 0; i < alive.size(); ++i)
        alive[i] = i;
    std::vector<bool> removed(pop.size(), false);
    std::vector<Individual> newborns;
    int64_t projected = static_cast<int64_t>(pop.size());
    int done = 0;

    for (; done < config_.batchSize; ++done) {
        const int64_t iteration = state_.iterations + done + 1;
        if (alive.size() < 2) {
            if (!(done == 0 && alive.size() == 1))
                break;
            // A population of one cannot meet: clone and mutate it.
            Individual mutant;
            mutant.genotype = pop[alive[0]].genotype;
            mutate(mutant.genotype, config_, rng);
            mutant.born = iteration;
            newborns.push_back(std::move(mutant));
            ++events.clones;
            ++projected;
            continue;
        }
        const double p = static_cast<double>(projected) / mp;
        const double pm = std::min(1.0, p);
        const double pr = std::max(0.0, 1.0 - p);
        events.expectedMeetings += pm;
        events.expectedReproductions += pm * pr;

        const size_t ia = static_cast<size_t>(rng.below(alive.size()));
        size_t ib = static_cast<size_t>(rng.below(alive.size() - 1));
        if (ib >= ia)
            ++ib;
        const size_t first = alive[ia], second = alive[ib];

        if (rng.chance(pm)) {
            ++events.meetings;
            if (rng.chance(pr)) {
                ++events.reproductions;
                auto children = crossover(pop[first].genotype, pop[second].genotype, rng);
                for (gait::Genotype* g : {&children.first, &children.second}) {
                    Individual child;
                    child.genotype = std::move(*g);
                    child.born = iteration;
                    newborns.push_back(std::move(child));
                }
                projected += 2;
            } else {
                ++events.fights;
                const bool firstLoses = pop[first].fitness.fitness < pop[second].fitness.fitness;
                const size_t loser = firstLoses ? ia : ib;
                removed[alive[loser]] = true;
                alive.erase(alive.begin() + static_cast<std::ptrdiff_t>(loser));
                --projected;
            }
        } else {
            ++events.clones;
            Individual mutant;
            mutant.genotype = pop[first].genotype;
            mutate(mutant.genotype, config_, rng);
            mutant.born = iteration;
            newborns.push_back(std::move(mutant));
            ++projected;
        }
    }

    evaluate(newborns, pool);
    commitBatch(removed, newborns, projected, done, events, rng);
}

void Evolution::commitBatch(const std::vector<bool>& removed, std::vector<Individual>& newborns,
                            int64_t projected, int done, const EventCounts& events,
                            const Rng& rng) {
    const std::vector<Individual>& pop = state_.population;
    std::vector<Individual> next;
    next.reserve(static_cast<size_t>(projected));
    for (size_t i = 0; i < pop.size(); ++i)
        if (!removed[i])
            next.push_back(pop[i]);
    for (Individual& ind : newborns) {
        ind.id = state_.nextId++;
        if (!state_.best || ind.fitness.fitness > state_.best->fitness.fitness) {
            state_.best = ind;
            state_.bestIteration = ind.born;
        }
        next.push_back(std::move(ind));
    }
    state_.population = std::move(next);
    state_.events = events;
    state_.iterations += done;
    state_.rng = rng.state();
    recordHistory();
}

StopReason Evolution::limitReached() const {
    if (config_.maxIterations > 0 && state_.iterations >= config_.maxIterations)
        return StopReason::MaxIterations;
    // The budget is new work: a request the cache answers costs nothing. A run whose offspring
    // the cache nearly always knows stops after kRequestsPerEvaluation × the budget requests.
    if (config_.maxEvaluations > 0 &&
        (state_.simulations >= config_.maxEvaluations ||
         state_.evaluations >= kRequestsPerEvaluation * config_.maxEvaluations))
        return StopReason::MaxEvaluations;
    if (config_.patience > 0 && state_.iterations - state_.bestIteration >= config_.patience)
        return StopReason::Patience;
    return StopReason::NotStarted;
}

EvolutionStatus Evolution::status() const {
    EvolutionStatus p;
    p.iterations = state_.iterations;
    p.evaluations = state_.evaluations;
    p.simulations = state_.simulations;
    p.populationSize = static_cast<int>(state_.population.size());
    p.maxPopulation = config_.maxPopulation;
    p.maxIterations = config_.maxIterations;
    p.maxEvaluations = config_.maxEvaluations;
    if (state_.best)
        p.best = state_.best->fitness;
    p.meanFitness = meanFitness(state_.population);
    if (config_.maxIterations > 0)
        p.fractionDone =
            static_cast<double>(state_.iterations) / static_cast<double>(config_.maxIterations);
    if (config_.maxEvaluations > 0)
        p.fractionDone = std::max(p.fractionDone, static_cast<double>(state_.simulations) /
                                                      static_cast<double>(config_.maxEvaluations));
    p.fractionDone = std::min(1.0, p.fractionDone);
    return p;
}

namespace {

Progress progressOf(const EvolutionStatus& status) {
    Progress p;
    p.stage = "evolve";
    p.done = status.simulations;
    p.total = status.maxEvaluations;
    p.fraction = status.fractionDone;
    if (status.populationSize > 0 || status.iterations > 0)
        p.best = status.best.fitness;
    return p;
}

} // namespace

EvolutionResult Evolution::run(const ProgressCallback& callback) {
    std::unique_ptr<WorkerPool> threads;
    if (!backend_)
        threads = std::make_unique<WorkerPool>(resolveThreads(config_.threads), factory_);
    BatchEvaluator& pool = backend_ ? *backend_ : *threads;
    if (!state_.initialised)
        initialise(pool);
    StopReason stop = StopReason::NotStarted;
    while ((stop = limitReached()) == StopReason::NotStarted) {
        if (config_.maxIterations == 0 && config_.maxEvaluations == 0 && config_.patience == 0 &&
            !callback) {
            state_.warnings.push_back("no stop condition and no progress callback: not run");
            stop = StopReason::Cancelled;
            break;
        }
        runBatch(pool);
        if (callback && !callback(progressOf(status()))) {
            stop = StopReason::Cancelled;
            break;
        }
    }
    state_.stopReason = stop;
    return result();
}

EvolutionResult Evolution::result() const {
    EvolutionResult r;
    r.evaluations = state_.evaluations;
    r.simulations = state_.simulations;
    r.iterations = state_.iterations;
    r.history = state_.history;
    r.events = state_.events;
    r.stopReason = state_.stopReason;
    r.warnings = state_.warnings;
    const std::string stage = config_.stage.empty() ? "custom" : "stage " + config_.stage;
    if (state_.best) {
        const Individual& b = *state_.best;
        r.best =
            phenotypeOf(b, "Evolved gait (" + stage + ", seed " + std::to_string(config_.seed) +
                               ", iteration " + std::to_string(b.born) + ")");
        r.best.notes = "fitness " + shortNumber(b.fitness.fitness) + ", speed " +
                       shortNumber(b.fitness.speed_mps) + " m/s, " +
                       (b.fitness.feasible ? "feasible" : "infeasible") + "; model " + modelKey() +
                       "; rules " + gait::rulesText(config_.rules);
        r.bestFitness = b.fitness;
    }
    std::vector<const Individual*> order;
    for (const Individual& ind : state_.population)
        order.push_back(&ind);
    std::stable_sort(order.begin(), order.end(), [](const Individual* a, const Individual* b) {
        if (a->fitness.fitness != b->fitness.fitness)
            return a->fitness.fitness > b->fitness.fitness;
        return a->id < b->id;
    });
    for (const Individual* ind : order)
        r.finalPopulation.push_back(
            {phenotypeOf(*ind, "individual " + std::to_string(ind->id)), ind->fitness});
    return r;
}

} // namespace gs::evo
