#pragma once
// A key for "what the robot does": two gaits get the same key exactly when they command the same
// references at every control step forever (same encoding, same Tp). Genotype details that are
// never played (inactive columns, stored derived cells, name, rules) do not enter the key, and a
// cycle [a b a b] has the key of [a b]. Used as the evaluation cache key (with the model's key).
#include "gait/gait.h"

#include <string>

namespace gs::gait {

/// The smallest number of steps after which the played sequence repeats (divides period()).
int minimalPeriod(const Gait& gait);

/// 128-bit hash of (encoding, Tp, minimal period, the played columns), as 32 hex digits.
std::string phenotypeKey(const Gait& gait);

} // namespace gs::gait
