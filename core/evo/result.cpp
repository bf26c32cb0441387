#include "evo/result.h"
#include "gait/phenotype_key.h"

#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace gs::evo {

const char* stopReasonName(StopReason reason) {
    switch (reason) {
    case StopReason::NotStarted:
        return "not_started";
    case StopReason::MaxIterations:
        return "max_iterations";
    case StopReason::MaxEvaluations:
        return "max_evaluations";
    case StopReason::Patience:
        return "patience";
    case StopReason::Cancelled:
        return "cancelled";
    }
    return "unknown";
}

StopReason stopReasonFromName(const std::string& name) {
    for (StopReason r : {StopReason::NotStarted, StopReason::MaxIterations,
                         StopReason::MaxEvaluations, StopReason::Patience, StopReason::Cancelled})
        if (name == stopReasonName(r))
            return r;
    throw std::invalid_argument("unknown stop reason '" + name + "'");
}

namespace {

struct Fnv {
    uint64_t h = 0xcbf29ce484222325ULL;
    void bytes(const void* data, size_t n) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (size_t i = 0; i < n; ++i) {
            h ^= p[i];
            h *= 0x100000001b3ULL;
        }
    }
    void add(int64_t v) { bytes(&v, sizeof v); }
    void add(double v) { bytes(&v, sizeof v); }
    void add(const std::string& s) {
        add(static_cast<int64_t>(s.size()));
        bytes(s.data(), s.size());
    }
    void add(const FitnessResult& f) {
        add(f.fitness);
        add(f.speed_mps);
        add(f.distance_m);
        add(static_cast<int64_t>(f.feasible) * 2 + static_cast<int64_t>(f.fell));
        add(static_cast<int64_t>(f.minSupportLegs));
        add(f.maxTorque_nm);
        add(f.reason);
    }
    void add(const gait::Gait& g) { // the stored grid, inactive genes included
        add(gait::phenotypeKey(g));
        add(static_cast<int64_t>(g.cycleLength));
        for (const auto& row : g.states)
            for (int s : row)
                add(static_cast<int64_t>(s));
        for (const auto& row : g.refs_deg)
            for (double v : row)
                add(v);
    }
};

} // namespace

std::string resultFingerprint(const EvolutionResult& r) {
    Fnv f;
    f.add(r.best);
    f.add(r.bestFitness);
    f.add(r.evaluations);
    f.add(r.simulations);
    f.add(r.iterations);
    for (const ScoredGait& s : r.finalPopulation) {
        f.add(s.gait);
        f.add(s.fitness);
    }
    for (const HistoryPoint& h : r.history) {
        f.add(h.iteration);
        f.add(h.evaluations);
        f.add(h.bestFitness);
        f.add(h.meanFitness);
        f.add(static_cast<int64_t>(h.populationSize));
        f.add(h.bestSpeed_mps);
    }
    f.add(r.events.meetings);
    f.add(r.events.reproductions);
    f.add(r.events.fights);
    f.add(r.events.clones);
    f.add(r.events.expectedMeetings);
    f.add(r.events.expectedReproductions);
    f.add(std::string(stopReasonName(r.stopReason)));
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(f.h));
    return text;
}

} // namespace gs::evo
