#include "gait_player.h"

#include <algorithm>
#include <cmath>

namespace gs::robotd {

void GaitPlayer::start(const gait::Gait& gait, int slot, uint16_t cycles, int64_t now_ms,
                       const robot::LegStateTable& table) {
    gait_ = gait;
    table_ = table;
    slot_ = slot;
    cycles_ = cycles;
    cyclesDone_ = 0;
    start_ms_ = now_ms;
    step_ms_ = std::max<int64_t>(1, std::llround(gait.controlPeriod_s * 1000.0));
    lastStep_ = -1;
    playing_ = true;
}

std::optional<robot::JointArray> GaitPlayer::update(int64_t now_ms) {
    if (!playing_)
        return std::nullopt;
    const int64_t step = (now_ms - start_ms_) / step_ms_;
    if (step == lastStep_)
        return std::nullopt;
    lastStep_ = step;
    const int64_t period = std::max(1, gait_.period());
    cyclesDone_ = static_cast<uint16_t>(std::min<int64_t>(step / period, 0xFFFF));
    if (cycles_ > 0 && cyclesDone_ >= cycles_) {
        playing_ = false; // the robot holds the last column's pose
        return std::nullopt;
    }
    return gait_.referencesAt(step, table_);
}

} // namespace gs::robotd
