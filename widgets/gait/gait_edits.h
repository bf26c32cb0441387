#pragma once
// Edits of a gait value for the editors: each takes a gait and returns the edited gait with
// its derived cells recomputed (rules) and its cycle length kept valid. Pure functions, no Qt;
// the undo stack stores the before/after values.
#include "gait/gait.h"

#include <array>
#include <vector>

namespace gs::widgets {

/// Columns cut or copied from a gait (one encoding only).
struct GaitClip {
    gait::Encoding encoding = gait::Encoding::Discrete;
    std::vector<std::array<int, robot::kLegs>> states; // discrete: [column][leg]
    std::vector<robot::JointArray> refs_deg;           // continuous: [column]
    int columns() const {
        return encoding == gait::Encoding::Discrete ? int(states.size()) : int(refs_deg.size());
    }
};

inline constexpr int kMinSteps = 2;
inline constexpr int kMaxSteps = 64;

/// Whether the cell may be edited (a gene in an active column).
bool isEditableCell(const gait::Gait& g, int leg, int column);
/// Sets a leg state; false (gait unchanged) when the cell is derived, repeated or out of range.
bool setCell(gait::Gait& g, int leg, int column, int state);
/// Sets one joint reference (degrees, clamped to `min..max`); false when not editable.
bool setReference(gait::Gait& g, int joint, int column, double value_deg);

GaitClip copyColumns(const gait::Gait& g, int first, int count);
/// Inserts the clip before column `at` (0..steps).
void insertColumns(gait::Gait& g, int at, const GaitClip& clip);
/// Inserts `count` neutral columns (state 0 / reference 0) before `at`.
void insertBlankColumns(gait::Gait& g, int at, int count);
/// Overwrites columns from `at` with the clip (clipped at the end); free cells only.
void pasteColumns(gait::Gait& g, int at, const GaitClip& clip);
/// Removes columns (keeps at least kMinSteps).
void deleteColumns(gait::Gait& g, int first, int count);
/// Inserts a copy of the columns right after them.
void duplicateColumns(gait::Gait& g, int first, int count);

/// Number of columns n (truncating or appending neutral columns).
void setSteps(gait::Gait& g, int steps);
/// L (2..steps); only meaningful for periodic gaits.
void setCycleLength(gait::Gait& g, int cycleLength);
/// Other rules, keeping what the gait plays where possible (gait::withRules).
void setRules(gait::Gait& g, const gait::GaitRules& rules);

/// Keeps cycleLength within 2..steps (== steps when not periodic) and applies the rules.
void normalise(gait::Gait& g);

} // namespace gs::widgets
