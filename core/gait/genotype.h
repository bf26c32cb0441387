#pragma once
// The genotype: only the free genes of a gait. Columns are stored column-major so that a
// crossover can exchange whole control-step columns (all free legs' genes of a column together).
//   discrete:   states[c * legs.size() + k]            = state of free leg legs[k] in column c
//   continuous: refs_deg[(c * legs.size() + k) * 3 + j] = joint j of free leg legs[k], degrees
// The cycle-length gene is `cycleLength` (only a gene when rules.periodic; else == steps).
#include "gait/gait.h"

#include <string>
#include <vector>

namespace gs::gait {

struct Genotype {
    Encoding encoding = Encoding::Discrete;
    GaitRules rules;
    int steps = 16;
    double controlPeriod_s = 0.1;
    int cycleLength = 16;
    std::vector<int> legs;        // the free legs (freeLegs(rules)), the layout of a column
    std::vector<int> states;      // discrete genes, steps × columnWidth()
    std::vector<double> refs_deg; // continuous genes, steps × columnWidth()

    /// Genes per column: the number of free legs (discrete) or three times that (continuous).
    int columnWidth() const;
    /// Columns the gait plays: cycleLength when periodic, steps otherwise.
    int activeColumns() const { return rules.periodic ? cycleLength : steps; }

    bool operator==(const Genotype&) const = default;
};

/// An all-zero genotype (state 0 / neutral references), L = steps.
Genotype makeGenotype(Encoding encoding, const GaitRules& rules, int steps, double controlPeriod_s);

/// The free genes of a gait (its stored derived cells are dropped).
Genotype toGenotype(const Gait& gait);
/// The phenotype-level gait of a genotype: free cells copied, derived cells computed.
Gait toGait(const Genotype& genotype, std::string name = {}, std::string notes = {});

/// The gait recast under other rules with the same encoding and steps: its played sequence over
/// `steps` columns is kept for the new free legs (and the period, when both are periodic);
/// derived legs are recomputed. Unchanged when the gait already satisfies `rules`.
Gait withRules(const Gait& gait, const GaitRules& rules);

} // namespace gs::gait
