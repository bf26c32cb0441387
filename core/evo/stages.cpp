#include "evo/stages.h"
#include "common/error.h"

namespace gs::evo {

namespace {

StagePreset preset(const char* name, const char* title, const char* description,
                   gait::Encoding encoding, gait::GaitRules rules, std::optional<double> speed) {
    return StagePreset{name, title, description, encoding, rules, speed};
}

} // namespace

const std::vector<StagePreset>& stagePresets() {
    using gait::Encoding;
    static const std::vector<StagePreset> presets = {
        preset("1", "Continuous from scratch",
               "Evolve the 18 joint references of every control step directly, without any "
               "insect rule (the paper found no feasible gait this way: its best, 0.125 m/s, "
               "was chaotic).",
               Encoding::Continuous, {false, false, false, false}, 0.125),
        preset("2", "Discrete from scratch",
               "Evolve a leg state for every leg and control step with no constraint on the "
               "genotype.",
               Encoding::Discrete, {false, false, false, false}, 0.073),
        preset("3", "Periodic",
               "Add the cycle-length gene: the gait repeats its first L control steps.",
               Encoding::Discrete, {true, false, false, false}, 0.08),
        preset("4", "Contralateral, periodic",
               "Derive the left legs from the right ones by the 180 degree phase shift, "
               "halving the genotype, and keep the cycle-length gene.",
               Encoding::Discrete, {true, true, false, false}, 0.093),
        preset("5", "Ipsilateral (right side), periodic",
               "Shift neighbouring right legs by 180 degrees and keep the cycle-length gene: "
               "leg 1 and the three left legs are free, so a left/right opposition must emerge.",
               Encoding::Discrete, {true, false, true, true}, 0.086),
        preset("6", "Tripod (contralateral + ipsilateral)",
               "Apply both rules so that only leg 1 is free and the result is the alternating "
               "tripod {1,3,5}/{2,4,6}.",
               Encoding::Discrete, {false, true, true, false}, 0.098),
        preset("6c", "Continuous tripod",
               "Evolve the joint references of leg 1 and its stride (the cycle-length gene) "
               "under the stage-6 rules; the other legs play leg 1 or leg 1 delayed by half "
               "its stride.",
               Encoding::Continuous, {true, true, true, false}, 0.099),
    };
    return presets;
}

std::optional<size_t> stageIndex(const std::string& name) {
    const std::vector<StagePreset>& presets = stagePresets();
    for (size_t i = 0; i < presets.size(); ++i)
        if (presets[i].name == name)
            return i;
    return std::nullopt;
}

const StagePreset& stagePreset(const std::string& name) {
    std::string known;
    for (const StagePreset& p : stagePresets()) {
        if (p.name == name)
            return p;
        known += (known.empty() ? "" : ", ") + p.name;
    }
    throwInputError("", "stage", "unknown stage (known: " + known + ")", "\"" + name + "\"");
}

EvolutionConfig configForStage(const std::string& name) {
    const StagePreset& p = stagePreset(name);
    EvolutionConfig config;
    config.stage = p.name;
    config.encoding = p.encoding;
    config.rules = p.rules;
    return config;
}

} // namespace gs::evo
