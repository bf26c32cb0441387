#pragma once
// Plays an uploaded gait on the robot's own clock: column t mod period at control step t
// (gait.referencesAt), for a number of cycles or until stopped. Plain C++.
#include "gait/gait.h"
#include "robot/leg_states.h"

#include <optional>

namespace gs::robotd {

class GaitPlayer {
public:
    /// Starts `gait` at robot time `now_ms`; cycles = 0 plays until stop().
    void start(const gait::Gait& gait, int slot, uint16_t cycles, int64_t now_ms,
               const robot::LegStateTable& table);
    void stop() { playing_ = false; }

    /// The references to apply if a new control step began at `now_ms`, else nothing. Ends
    /// playing (playing() false) once the requested cycles are complete.
    std::optional<robot::JointArray> update(int64_t now_ms);

    bool playing() const { return playing_; }
    int slot() const { return playing_ ? slot_ : -1; }
    uint16_t cyclesDone() const { return cyclesDone_; }

private:
    gait::Gait gait_;
    robot::LegStateTable table_{};
    int slot_ = -1;
    uint16_t cycles_ = 0;
    uint16_t cyclesDone_ = 0;
    int64_t start_ms_ = 0;
    int64_t step_ms_ = 100;
    int64_t lastStep_ = -1;
    bool playing_ = false;
};

} // namespace gs::robotd
