#include "gait/genotype.h"

namespace gs::gait {

int Genotype::columnWidth() const {
    const int k = static_cast<int>(legs.size());
    return encoding == Encoding::Discrete ? k : k * robot::kJointsPerLeg;
}

Genotype makeGenotype(Encoding encoding, const GaitRules& rules, int steps,
                      double controlPeriod_s) {
    Genotype g;
    g.encoding = encoding;
    g.rules = rules;
    g.steps = steps;
    g.controlPeriod_s = controlPeriod_s;
    g.cycleLength = steps;
    g.legs = freeLegs(rules);
    const size_t genes = static_cast<size_t>(steps) * static_cast<size_t>(g.columnWidth());
    if (encoding == Encoding::Discrete)
        g.states.assign(genes, 0);
    else
        g.refs_deg.assign(genes, 0.0);
    return g;
}

namespace {

// Calls fn(gene, leg, step, joint) for every gene of a genotype: its index in states (discrete)
// or refs_deg (continuous), the free leg and control step it sets, and the joint of the leg
// (-1 for a discrete gene, which sets the leg's state).
template <class Fn> void forEachGene(const Genotype& g, Fn&& fn) {
    const size_t k = g.legs.size();
    for (size_t c = 0; c < static_cast<size_t>(g.steps); ++c)
        for (size_t i = 0; i < k; ++i) {
            const size_t leg = static_cast<size_t>(g.legs[i]);
            if (g.encoding == Encoding::Discrete) {
                fn(c * k + i, leg, c, -1);
                continue;
            }
            for (int j = 0; j < robot::kJointsPerLeg; ++j)
                fn((c * k + i) * robot::kJointsPerLeg + static_cast<size_t>(j), leg, c, j);
        }
}

size_t jointIndex(size_t leg, int j) {
    return leg * robot::kJointsPerLeg + static_cast<size_t>(j);
}

} // namespace

Genotype toGenotype(const Gait& gait) {
    Genotype g = makeGenotype(gait.encoding, gait.rules, gait.steps, gait.controlPeriod_s);
    g.cycleLength = gait.rules.periodic ? gait.cycleLength : gait.steps;
    forEachGene(g, [&](size_t gene, size_t leg, size_t c, int j) {
        if (j < 0)
            g.states[gene] = gait.states[leg].at(c);
        else
            g.refs_deg[gene] = gait.refs_deg.at(c)[jointIndex(leg, j)];
    });
    return g;
}

Gait toGait(const Genotype& genotype, std::string name, std::string notes) {
    Gait gait = genotype.encoding == Encoding::Discrete
                    ? Gait::makeDiscrete(genotype.steps, genotype.controlPeriod_s)
                    : Gait::makeContinuous(genotype.steps, genotype.controlPeriod_s);
    gait.name = std::move(name);
    gait.notes = std::move(notes);
    gait.rules = genotype.rules;
    gait.cycleLength = genotype.rules.periodic ? genotype.cycleLength : genotype.steps;
    forEachGene(genotype, [&](size_t gene, size_t leg, size_t c, int j) {
        if (j < 0)
            gait.states[leg][c] = genotype.states.at(gene);
        else
            gait.refs_deg[c][jointIndex(leg, j)] = genotype.refs_deg.at(gene);
    });
    gait.applyRules();
    return gait;
}

Gait withRules(const Gait& gait, const GaitRules& rules) {
    if (gait.rules == rules)
        return gait;
    Gait out = gait;
    out.rules = rules;
    // Both periodic: keep L and the inactive columns; otherwise the played `steps` columns.
    const bool keepCycle = rules.periodic && gait.rules.periodic;
    out.cycleLength = keepCycle ? gait.cycleLength : gait.steps;
    const StepGrid played = gait.expand(out.cycleLength);
    for (size_t c = 0; c < static_cast<size_t>(out.cycleLength); ++c) {
        for (size_t leg = 0; leg < robot::kLegs; ++leg) {
            if (gait.encoding == Encoding::Discrete) {
                out.states[leg][c] = played.states[leg][c];
            } else {
                for (size_t j = 0; j < robot::kJointsPerLeg; ++j)
                    out.refs_deg[c][leg * robot::kJointsPerLeg + j] =
                        played.refs_deg[c][leg * robot::kJointsPerLeg + j];
            }
        }
    }
    out.applyRules();
    return out;
}

} // namespace gs::gait
