#include "ident/synthesize.h"
#include "common/rng.h"
#include "ident/replay.h"
#include "ident/standard_experiments.h"

#include <algorithm>

namespace gs::ident {

void addMeasurementNoise(Dataset& data, const NoiseLevels& levels, uint64_t seed) {
    for (size_t e = 0; e < data.experiments.size(); ++e) {
        // one stream per experiment and column: adding an experiment changes no other's noise
        for (auto& [name, values] : data.experiments[e].table.measured) {
            uint64_t s = seed ^ (0x9e3779b97f4a7c15ULL * (e + 1));
            for (char c : name)
                s = s * 131 + static_cast<unsigned char>(c);
            Rng rng(s);
            const double sigma = noiseSigma(name, levels);
            if (sigma <= 0)
                continue;
            for (double& v : values)
                if (std::isfinite(v))
                    v += sigma * rng.normal();
        }
    }
}

Dataset synthesizeDataset(const sim::SimModel& truth, const SynthesizeOptions& opt) {
    std::vector<MeasurementPlan> plans = standardExperiments(truth.robot);
    if (!opt.only.empty())
        plans.erase(std::remove_if(plans.begin(), plans.end(),
                                   [&](const MeasurementPlan& p) {
                                       return std::find(opt.only.begin(), opt.only.end(),
                                                        p.experiment.id) == opt.only.end();
                                   }),
                    plans.end());
    Dataset data;
    data.robot = truth.robot.id;
    data.description = opt.description.empty()
                           ? "Synthesized by gaitstudio-cli from model '" + truth.name + "'"
                           : opt.description;
    data.experiments.resize(plans.size());
    std::vector<const Experiment*> experiments;
    for (const auto& p : plans)
        experiments.push_back(&p.experiment);
    ReplayOptions ro;
    ro.allLegs = true;
    replayAll(truth, experiments, opt.threads, ro, [&](size_t i, ExperimentReplay&& r) {
        Experiment e = plans[i].experiment;
        for (const auto& col : plans[i].measuredColumns) {
            auto it = r.simulated.find(col);
            if (it != r.simulated.end()) {
                e.table.measured[col] = it->second;
                e.table.columns.push_back(col);
            }
        }
        data.experiments[i] = std::move(e);
        return true;
    });
    addMeasurementNoise(data, opt.noise, opt.seed);
    return data;
}

} // namespace gs::ident
