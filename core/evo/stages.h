#pragma once
// The paper's learning stages (section 4.3) as presets of the encoding and the insect rules.
#include "evo/config.h"

#include <optional>
#include <string>
#include <vector>

namespace gs::evo {

struct StagePreset {
    std::string name;        // "1".."6", "6c"
    std::string title;       // short, for a combo box
    std::string description; // one sentence, for the GUI
    gait::Encoding encoding = gait::Encoding::Discrete;
    gait::GaitRules rules;
    std::optional<double> paperSpeed_mps; // the speed the paper reports for the stage, if any
};

/// All presets in stage order.
const std::vector<StagePreset>& stagePresets();
/// The place of a stage name among the presets; none for an unknown name.
std::optional<size_t> stageIndex(const std::string& name);
/// The preset of a stage name; throws gs::InputError listing the known names.
const StagePreset& stagePreset(const std::string& name);
/// Default configuration with the preset's stage, encoding and rules applied.
EvolutionConfig configForStage(const std::string& name);

} // namespace gs::evo
