#pragma once
// Makes a data set from any model (with any effects): the standard experiments replayed in
// the model, measured with realistic noise. The studio's tests make hidden-effect data with
// it; the CLI's `synthesize` writes it.
#include "ident/dataset.h"
#include "ident/noise_levels.h"
#include "sim/model.h"

#include <cstdint>
#include <functional>

namespace gs::ident {

struct SynthesizeOptions {
    uint64_t seed = 1;
    NoiseLevels noise;
    int threads = 0;
    std::string description;
    /// Experiments to make (empty: all 25 standard ones).
    std::vector<std::string> only;
};

Dataset synthesizeDataset(const sim::SimModel& truth, const SynthesizeOptions& options = {});

/// Adds the noise of `levels` to every measured column (deterministic for a seed).
void addMeasurementNoise(Dataset& data, const NoiseLevels& levels, uint64_t seed);

} // namespace gs::ident
