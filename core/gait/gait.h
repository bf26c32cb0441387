#pragma once
// A gait: the step grid the off-board controller plays, one column per control step Tp.
// Two encodings (paper, Fig. 6): DISCRETE, a leg state 0..5 per leg and step; CONTINUOUS, 18
// joint references (degrees relative to neutral) per step. The insect rules (rules.h) derive
// some legs from others; the cycle-length gene L makes the gait repeat its first L columns.
//
// A Gait is the phenotype-level value the simulator plays (`referencesAt`). It stores the full
// grid of `steps` columns; which cells matter is decided by the rules:
//  - derived legs are always computed from their free root leg (`stateAt`, `refAt_deg`); the
//    stored derived cells are kept in step by `applyRules()` for display and saving;
//  - in a periodic gait the columns L..steps-1 are inactive genes: kept (so a mutation of L can
//    bring them back) but never played; step t plays column t mod L;
//  - a non-periodic gait repeats its whole grid: step t plays column t mod steps (so simulating
//    longer than Ts = steps·Tp, e.g. 3.2 s for a 1.6 s gait, walks on rather than freezing).
// Continuous "180° shift": a shifted leg plays its root's references delayed by half of the
// root's stride P = period() (L when periodic, steps otherwise): ref[t] = root[(t − P/2) mod P]
// for an even P; for an odd P half a stride falls between two columns and the leg plays the
// mean of root[(t − ⌊P/2⌋) mod P] and root[(t − ⌊P/2⌋ − 1) mod P]. Two shifts cancel (leg 3 =
// leg 1 under the ipsilateral rule), as the discrete shift does. (Stage 6c evolves the stride
// as the cycle-length gene, so that the shift is always half of leg 1's own stride.)
#include "gait/rules.h"
#include "robot/leg_states.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace gs::gait {

enum class Encoding { Discrete, Continuous };
const char* encodingName(Encoding encoding); // "discrete" / "continuous"

/// n = ceil(Ts / Tp), robust to rounding (1.6 / 0.1 gives 16, not 17).
int stepsFor(double cycleTime_s, double controlPeriod_s);

/// The phenotype written out for a number of steps (see Gait::expand).
struct StepGrid {
    Encoding encoding = Encoding::Discrete;
    int steps = 0;
    std::array<std::vector<int>, robot::kLegs> states; // discrete: [leg][step]
    std::vector<robot::JointArray> refs_deg;           // continuous: [step], 18 values
};

/// What a cell of the stored grid is, for the editor.
enum class CellRole {
    Free,          // a gene: editable
    DerivedByRule, // computed from its root leg by the contralateral/ipsilateral rule
    Repeated,      // beyond the cycle: the gait plays column step mod period() here
};

struct Gait {
    std::string name;
    std::string notes;
    Encoding encoding = Encoding::Discrete;
    GaitRules rules;
    int steps = 16;               // n: columns of the grid (Ts = steps · Tp)
    double controlPeriod_s = 0.1; // Tp
    int cycleLength = 16;         // L: 2..steps when rules.periodic, == steps otherwise
    std::array<std::vector<int>, robot::kLegs> states; // discrete: [leg][column], `steps` each
    std::vector<robot::JointArray> refs_deg;           // continuous: [column], `steps` rows

    /// A grid of `steps` columns, every leg in state 0 / every reference 0 (neutral).
    static Gait makeDiscrete(int steps, double controlPeriod_s = 0.1);
    static Gait makeContinuous(int steps, double controlPeriod_s = 0.1);

    double cycleTime_s() const { return steps * controlPeriod_s; }
    /// Columns actually played before repeating: L when periodic, steps otherwise.
    int period() const { return rules.periodic ? cycleLength : steps; }
    /// The stored column played at control step `step` (>= 0, any size).
    int columnAt(int64_t step) const;

    /// Phenotype of one leg (0..5) at a control step: rules and periodicity applied. Discrete.
    int stateAt(int leg, int64_t step) const;
    /// Phenotype of one joint (leg*3 + j) at a control step, degrees. Continuous.
    double refAt_deg(int joint, int64_t step) const;

    /// The phenotype for `steps` control steps (0: this gait's own `steps`).
    StepGrid expand(int steps = 0) const;

    CellRole cellRole(int leg, int64_t step) const;
    /// True for cells the editor must not edit: derived by a rule or repeated by periodicity.
    bool isDerivedCell(int leg, int64_t step) const {
        return cellRole(leg, step) != CellRole::Free;
    }

    /// Legs in support (states 0, 1, 5) at a control step. Discrete only; -1 for continuous
    /// gaits (whose support is only known from a simulation).
    int supportCount(int64_t step) const;
    /// The minimum of supportCount over one period; -1 for continuous gaits.
    int minSupportLegs() const;

    /// The 18 references (degrees relative to neutral) to send at a control step. Discrete
    /// gaits look their states up in `table`; continuous gaits ignore it.
    robot::JointArray referencesAt(int64_t step, const robot::LegStateTable& table) const;

    /// Writes the derived cells of the stored grid from their root legs (all columns).
    void applyRules();

    bool operator==(const Gait&) const = default;
};

/// Where a cell of a continuous derived leg takes its root's value: the mean of two columns of
/// the root (the same column twice unless the leg is shifted and the period is odd).
struct ContinuousSource {
    int first = 0;
    int second = 0;
    /// The value of root joint `joint` (0..17) played through this source.
    double value(const std::vector<robot::JointArray>& refs, int joint) const;
};
ContinuousSource continuousSource(int period, bool shifted, int column);

} // namespace gs::gait
