#include "ident/dataset.h"
#include "common/error.h"

#include <stdexcept>

namespace gs::ident {

std::string setupName(Setup setup) {
    switch (setup) {
    case Setup::Stand:
        return "stand";
    case Setup::Floor:
        return "floor";
    case Setup::Bench:
        return "bench";
    }
    return "stand";
}

std::string scoreName(Score score) {
    return score == Score::Trajectory ? "trajectory" : "end_position";
}

std::optional<Setup> parseSetup(const std::string& text) {
    if (text == "stand")
        return Setup::Stand;
    if (text == "floor")
        return Setup::Floor;
    if (text == "bench")
        return Setup::Bench;
    return std::nullopt;
}

std::optional<Score> parseScore(const std::string& text) {
    if (text == "trajectory")
        return Score::Trajectory;
    if (text == "end_position")
        return Score::EndPosition;
    return std::nullopt;
}

const std::vector<std::string>& knownMeasuredChannels() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> out;
        for (int joint = 0; joint < robot::kJoints; ++joint)
            out.push_back(angleColumnName(joint));
        for (int leg = 1; leg <= robot::kLegs; ++leg)
            for (const char* axis : {"x", "y", "z"})
                out.push_back("foot" + std::to_string(leg) + "_" + axis);
        for (const char* name : {"trunk_x", "trunk_y", "trunk_z", "trunk_roll", "trunk_pitch",
                                 "trunk_yaw", "acc_x", "acc_y", "gyro_x", "gyro_y", "gyro_z"})
            out.emplace_back(name);
        for (const auto& name : benchMeasuredChannels())
            out.push_back(name);
        return out;
    }();
    return names;
}

const std::vector<std::string>& benchMeasuredChannels() {
    static const std::vector<std::string> names = {kBenchTorqueEnable, kBenchSpeed, kBenchCurrent,
                                                   kBenchVolts, kBenchTemp};
    return names;
}

int canonicalChannelIndex(const std::string& name) {
    static const std::map<std::string, int> index = [] {
        std::map<std::string, int> out;
        const auto& names = knownMeasuredChannels();
        for (size_t i = 0; i < names.size(); ++i)
            out.emplace(names[i], static_cast<int>(i));
        return out;
    }();
    auto it = index.find(name);
    return it == index.end() ? -1 : it->second;
}

bool isKnownMeasuredColumn(const std::string& name) {
    return canonicalChannelIndex(name) >= 0;
}

namespace {
std::string jointColumnName(const char* prefix, int jointIndex) {
    if (jointIndex < 0 || jointIndex >= robot::kJoints)
        throw std::out_of_range(std::string(prefix) + " column: joint index " +
                                std::to_string(jointIndex) + " is not in 0..17");
    return prefix + std::to_string(jointIndex / robot::kJointsPerLeg + 1) + "_" +
           std::to_string(jointIndex % robot::kJointsPerLeg + 1);
}
} // namespace

std::string refColumnName(int jointIndex) {
    return jointColumnName("ref", jointIndex);
}

std::string angleColumnName(int jointIndex) {
    return jointColumnName("q", jointIndex);
}

bool ExperimentTable::has(const std::string& name) const {
    return measured.count(name) > 0;
}

const std::vector<double>& ExperimentTable::column(const std::string& name) const {
    auto it = measured.find(name);
    if (it == measured.end()) {
        std::string present;
        for (const auto& [key, values] : measured)
            present += (present.empty() ? "" : ", ") + key;
        throw std::out_of_range("measured column " + name + " is not in the table (present: " +
                                (present.empty() ? "none" : present) + ")");
    }
    return it->second;
}

const Experiment* Dataset::find(const std::string& id) const {
    for (const auto& e : experiments)
        if (e.id == id)
            return &e;
    return nullptr;
}

Experiment* Dataset::find(const std::string& id) {
    for (auto& e : experiments)
        if (e.id == id)
            return &e;
    return nullptr;
}

Dataset Dataset::subset(const std::vector<std::string>& ids) const {
    Dataset d;
    d.format = format;
    d.version = version;
    d.robot = robot;
    d.description = description;
    d.folder = folder;
    for (const auto& id : ids) {
        const Experiment* e = find(id);
        if (!e)
            throwInputError(folder, "experiments", "no experiment with this id", id);
        d.experiments.push_back(*e);
    }
    return d;
}

} // namespace gs::ident
