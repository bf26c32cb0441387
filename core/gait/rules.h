#pragma once
// The insect rules of the paper (section 4.3) as constraints on a gait's legs: which legs are
// free (carry genes) and how every other leg is derived from a free one by the 180° phase shift.
#include "robot/robot.h"

#include <vector>

namespace gs::gait {

/// Constraints on the genotype; any combination is allowed.
struct GaitRules {
    bool periodic = false;      // the cycle-length gene L: the gait repeats its first L columns
    bool contralateral = false; // leg 4 = shift(leg 1), 5 = shift(2), 6 = shift(3)
    bool ipsilateral = false;   // leg 2 = shift(leg 1), 3 = shift(2); 5 = shift(4), 6 = shift(5)
    /// The ipsilateral rule on the right side (legs 1..3) only; the left legs 4..6 stay free
    /// (paper, section 5.5: simulation 5 evolves leg 1 and the three left legs).
    bool ipsilateralRightOnly = false;

    bool operator==(const GaitRules&) const = default;
};

/// How one leg (0..5) is obtained. A free leg has source == -1, root == leg, shifts == 0.
struct LegDerivation {
    int source = -1;            // the leg it is derived from directly by one rule, or -1
    const char* rule = nullptr; // "contralateral" or "ipsilateral" (nullptr for a free leg)
    int root = 0;               // the free leg at the end of the chain
    bool shifted = false;       // odd number of 180° shifts between root and this leg
};

/// The direct rule wins in this order: contralateral (legs 4..6 from 1..3), then ipsilateral
/// (on the left side only when !ipsilateralRightOnly).
/// With both rules only leg 1 is free: {1,3,5} equal leg 1, {2,4,6} its shift (strict tripod).
LegDerivation legDerivation(const GaitRules& rules, int leg);
inline bool isFreeLeg(const GaitRules& rules, int leg) {
    return legDerivation(rules, leg).source < 0;
}
/// The free legs in increasing order (1, 2, 3, 4 or 6 legs).
std::vector<int> freeLegs(const GaitRules& rules);

/// "periodic+contralateral", "ipsilateral-right", "none", ...: for messages and names.
std::string rulesText(const GaitRules& rules);

} // namespace gs::gait
