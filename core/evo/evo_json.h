#pragma once
// JSON forms of the EA's values (checkpoints, run folders). Doubles round-trip exactly;
// non-finite ones are written as the strings "inf", "-inf", "nan".
#include "common/json_util.h"
#include "evo/config.h"
#include "evo/fitness.h"

#include <cstdint>

namespace gs::evo {

Json numberToJson(double value);
double numberFromJson(const JsonReader& node); // a number or "inf" / "-inf" / "nan"
int64_t int64FromJson(const JsonReader& node);
uint64_t uint64FromJson(const JsonReader& node); // an unsigned number or a "0x..." string
Json hexJson(uint64_t value);                    // "0x0123456789abcdef"

Json fitnessToJson(const FitnessResult& result);
FitnessResult fitnessFromJson(const JsonReader& node);

/// All fields, seed gaits as embedded gait documents (docs/gait-format.md).
Json configToJson(const EvolutionConfig& config);
EvolutionConfig configFromJson(const JsonReader& node); // validated

} // namespace gs::evo
