#include "widgets/gait/gait_edits.h"

#include "gait/genotype.h"

#include <algorithm>

namespace gs::widgets {

using gait::Encoding;
using gait::Gait;

void normalise(Gait& g) {
    for (auto& row : g.states)
        row.resize(g.encoding == Encoding::Discrete ? size_t(g.steps) : row.size(), 0);
    if (g.encoding == Encoding::Continuous)
        g.refs_deg.resize(size_t(g.steps), robot::JointArray{});
    g.cycleLength = g.rules.periodic ? std::clamp(g.cycleLength, 2, g.steps) : g.steps;
    g.applyRules();
}

bool isEditableCell(const Gait& g, int leg, int column) {
    return leg >= 0 && leg < robot::kLegs && column >= 0 && column < g.steps &&
           g.cellRole(leg, column) == gait::CellRole::Free;
}

bool setCell(Gait& g, int leg, int column, int state) {
    if (g.encoding != Encoding::Discrete || !isEditableCell(g, leg, column) || state < 0 ||
        state >= robot::kLegStateCount || g.states[leg][column] == state)
        return false;
    g.states[leg][column] = state;
    g.applyRules();
    return true;
}

bool setReference(Gait& g, int joint, int column, double value_deg) {
    const int leg = joint / robot::kJointsPerLeg;
    if (g.encoding != Encoding::Continuous || joint < 0 || joint >= robot::kJoints ||
        !isEditableCell(g, leg, column))
        return false;
    const robot::JointRange range = robot::RobotDescription{}.range_deg[joint % 3];
    const double v = std::clamp(value_deg, range.min_deg, range.max_deg);
    if (g.refs_deg[column][joint] == v)
        return false;
    g.refs_deg[column][joint] = v;
    g.applyRules();
    return true;
}

GaitClip copyColumns(const Gait& g, int first, int count) {
    GaitClip clip;
    clip.encoding = g.encoding;
    first = std::clamp(first, 0, g.steps);
    const int last = std::clamp(first + count, first, g.steps);
    for (int c = first; c < last; ++c) {
        if (g.encoding == Encoding::Discrete) {
            std::array<int, robot::kLegs> col{};
            for (int leg = 0; leg < robot::kLegs; ++leg)
                col[leg] = g.states[leg][c];
            clip.states.push_back(col);
        } else {
            clip.refs_deg.push_back(g.refs_deg[c]);
        }
    }
    return clip;
}

void insertColumns(Gait& g, int at, const GaitClip& clip) {
    if (clip.encoding != g.encoding || clip.columns() == 0)
        return;
    const int n = std::min(clip.columns(), kMaxSteps - g.steps);
    if (n <= 0)
        return;
    at = std::clamp(at, 0, g.steps);
    const bool cycleCoversAll = g.cycleLength == g.steps;
    if (g.encoding == Encoding::Discrete) {
        for (int leg = 0; leg < robot::kLegs; ++leg)
            for (int i = 0; i < n; ++i)
                g.states[leg].insert(g.states[leg].begin() + at + i, clip.states[i][leg]);
    } else {
        g.refs_deg.insert(g.refs_deg.begin() + at, clip.refs_deg.begin(),
                          clip.refs_deg.begin() + n);
    }
    g.steps += n;
    // Columns inserted inside (or at the end of) the cycle lengthen it.
    if (cycleCoversAll || at <= g.cycleLength)
        g.cycleLength += n;
    normalise(g);
}

void insertBlankColumns(Gait& g, int at, int count) {
    GaitClip clip;
    clip.encoding = g.encoding;
    for (int i = 0; i < count; ++i) {
        clip.states.push_back({});
        clip.refs_deg.push_back({});
    }
    insertColumns(g, at, clip);
}

void pasteColumns(Gait& g, int at, const GaitClip& clip) {
    if (clip.encoding != g.encoding)
        return;
    for (int i = 0; i < clip.columns() && at + i < g.steps; ++i) {
        const int c = at + i;
        for (int leg = 0; leg < robot::kLegs; ++leg) {
            if (!isEditableCell(g, leg, c))
                continue;
            if (g.encoding == Encoding::Discrete)
                g.states[leg][c] = clip.states[i][leg];
            else
                for (int j = 0; j < robot::kJointsPerLeg; ++j)
                    g.refs_deg[c][leg * 3 + j] = clip.refs_deg[i][leg * 3 + j];
        }
    }
    normalise(g);
}

void deleteColumns(Gait& g, int first, int count) {
    first = std::clamp(first, 0, g.steps);
    count = std::clamp(count, 0, std::max(0, std::min(g.steps - first, g.steps - kMinSteps)));
    if (count == 0)
        return;
    if (g.encoding == Encoding::Discrete)
        for (auto& row : g.states)
            row.erase(row.begin() + first, row.begin() + first + count);
    else
        g.refs_deg.erase(g.refs_deg.begin() + first, g.refs_deg.begin() + first + count);
    const int inCycle = std::max(0, std::min(first + count, g.cycleLength) - first);
    g.steps -= count;
    g.cycleLength -= inCycle;
    normalise(g);
}

void duplicateColumns(Gait& g, int first, int count) {
    insertColumns(g, first + count, copyColumns(g, first, count));
}

void setSteps(Gait& g, int steps) {
    steps = std::clamp(steps, kMinSteps, kMaxSteps);
    if (steps > g.steps)
        insertBlankColumns(g, g.steps, steps - g.steps);
    else if (steps < g.steps)
        deleteColumns(g, steps, g.steps - steps);
}

void setCycleLength(Gait& g, int cycleLength) {
    g.cycleLength = cycleLength;
    normalise(g);
}

void setRules(Gait& g, const gait::GaitRules& rules) {
    if (rules == g.rules)
        return;
    g = gait::withRules(g, rules); // turning periodic on starts with L = steps
    normalise(g);
}

} // namespace gs::widgets
