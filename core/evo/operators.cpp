#include "evo/operators.h"

#include <algorithm>
#include <stdexcept>

namespace gs::evo {

namespace {

const robot::JointRange& rangeOfGene(const EvolutionConfig& config, size_t gene) {
    return config.jointRanges_deg[gene % robot::kJointsPerLeg];
}

} // namespace

gait::Genotype randomGenotype(const EvolutionConfig& config, Rng& rng) {
    gait::Genotype g =
        gait::makeGenotype(config.encoding, config.rules, config.steps(), config.controlPeriod_s);
    for (int& s : g.states)
        s = rng.intIn(0, robot::kLegStateCount - 1);
    for (size_t i = 0; i < g.refs_deg.size(); ++i) {
        const robot::JointRange& r = rangeOfGene(config, i);
        g.refs_deg[i] = rng.uniform(r.min_deg, r.max_deg);
    }
    if (config.rules.periodic)
        g.cycleLength = rng.intIn(2, g.steps);
    return g;
}

void mutate(gait::Genotype& g, const EvolutionConfig& config, Rng& rng) {
    const bool cycleGene = g.rules.periodic && g.steps > 2;
    const uint64_t cellGenes =
        static_cast<uint64_t>(g.activeColumns()) * static_cast<uint64_t>(g.columnWidth());
    const uint64_t pick = rng.below(cellGenes + (cycleGene ? 1 : 0));
    if (pick == cellGenes) {
        // another value in 2..steps
        const int other = rng.intIn(2, g.steps - 1);
        g.cycleLength = other >= g.cycleLength ? other + 1 : other;
        return;
    }
    const size_t i = static_cast<size_t>(pick);
    if (g.encoding == gait::Encoding::Discrete) {
        g.states[i] =
            (g.states[i] + rng.intIn(1, robot::kLegStateCount - 1)) % robot::kLegStateCount;
        return;
    }
    const robot::JointRange& r = rangeOfGene(config, i);
    if (rng.chance(config.continuousRedrawProbability)) {
        g.refs_deg[i] = rng.uniform(r.min_deg, r.max_deg);
    } else {
        const double step = rng.normal() * config.continuousMutationSigma * (r.max_deg - r.min_deg);
        g.refs_deg[i] = std::clamp(g.refs_deg[i] + step, r.min_deg, r.max_deg);
    }
}

std::pair<gait::Genotype, gait::Genotype> crossover(const gait::Genotype& first,
                                                    const gait::Genotype& second, Rng& rng) {
    if (first.steps != second.steps || first.columnWidth() != second.columnWidth() ||
        first.encoding != second.encoding)
        throw std::invalid_argument("crossover: parents of different layouts");
    // Only the columns both children play can make them differ from their parents.
    const int n = std::min(first.activeColumns(), second.activeColumns());
    std::pair<gait::Genotype, gait::Genotype> children{first, second};
    if (n < 2)
        return children;
    // two distinct cut points in 1..n: the segment a..b−1 of the columns 1..n−1
    int a = rng.intIn(1, n);
    int b = rng.intIn(1, n - 1);
    if (b >= a)
        ++b;
    if (b < a)
        std::swap(a, b);
    const size_t w = static_cast<size_t>(first.columnWidth());
    const size_t from = static_cast<size_t>(a) * w, to = static_cast<size_t>(b) * w;
    if (first.encoding == gait::Encoding::Discrete) {
        std::swap_ranges(children.first.states.begin() + static_cast<std::ptrdiff_t>(from),
                         children.first.states.begin() + static_cast<std::ptrdiff_t>(to),
                         children.second.states.begin() + static_cast<std::ptrdiff_t>(from));
    } else {
        std::swap_ranges(children.first.refs_deg.begin() + static_cast<std::ptrdiff_t>(from),
                         children.first.refs_deg.begin() + static_cast<std::ptrdiff_t>(to),
                         children.second.refs_deg.begin() + static_cast<std::ptrdiff_t>(from));
    }
    return children;
}

} // namespace gs::evo
