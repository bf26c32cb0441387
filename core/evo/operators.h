#pragma once
// The genetic operators of the population-level EA (paper, section 4.1), on genotypes.
#include "common/rng.h"
#include "evo/config.h"
#include "gait/genotype.h"

#include <utility>

namespace gs::evo {

/// A random individual: leg states uniform in 0..5 / references uniform in the joint ranges,
/// the cycle-length gene (periodic) uniform in 2..steps.
gait::Genotype randomGenotype(const EvolutionConfig& config, Rng& rng);

/// Changes exactly one gene, chosen uniformly among the genes of the played columns
/// (0..L−1, so that the phenotype changes) and the cycle-length gene: a leg state becomes one
/// of the 5 other states; a reference is redrawn or perturbed within its joint range
/// (EvolutionConfig::continuousRedrawProbability / continuousMutationSigma); L becomes another
/// value in 2..steps.
void mutate(gait::Genotype& genotype, const EvolutionConfig& config, Rng& rng);

/// Two-point crossover on whole control-step columns, drawn over the active columns only:
/// with n = the fewer of the parents' played columns (L when periodic, steps otherwise), two
/// distinct cut points 1 <= a < b <= n, and the children exchange columns a..b−1 — all free
/// legs' genes of a column (18/… continuous values) travel together. (Cuts over all `steps`
/// columns would make most children of short-cycle parents copies of a parent.) Inactive
/// columns stay with their parent. The cycle-length gene stays with column 0: the first child
/// has the first parent's L.
std::pair<gait::Genotype, gait::Genotype> crossover(const gait::Genotype& first,
                                                    const gait::Genotype& second, Rng& rng);

} // namespace gs::evo
