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

Genotype toGenotype(const Gait& gait) {
    Genotype g = makeGenotype(gait.encoding, gait.rules, gait.steps, gait.controlPeriod_s);
    g.cycleLength = gait.rules.periodic ? gait.cycleLength : gait.steps;
    const size_t k = g.legs.size();
    for (size_t c = 0; c < static_cast<size_t>(gait.steps); ++c) {
        for (size_t i = 0; i < k; ++i) {
            const size_t leg = static_cast<size_t>(g.legs[i]);
            if (gait.encoding == Encoding::Discrete) {
                g.states[c * k + i] = gait.states[leg].at(c);
            } else {
                for (size_t j = 0; j < robot::kJointsPerLeg; ++j)
                    g.refs_deg[(c * k + i) * robot::kJointsPerLeg + j] =
                        gait.refs_deg.at(c)[leg * robot::kJointsPerLeg + j];
            }
        }
    }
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
    const size_t k = genotype.legs.size();
    for (size_t c = 0; c < static_cast<size_t>(genotype.steps); ++c) {
        for (size_t i = 0; i < k; ++i) {
            const size_t leg = static_cast<size_t>(genotype.legs[i]);
            if (genotype.encoding == Encoding::Discrete) {
                gait.states[leg][c] = genotype.states.at(c * k + i);
            } else {
                for (size_t j = 0; j < robot::kJointsPerLeg; ++j)
                    gait.refs_deg[c][leg * robot::kJointsPerLeg + j] =
                        genotype.refs_deg.at((c * k + i) * robot::kJointsPerLeg + j);
            }
        }
    }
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
