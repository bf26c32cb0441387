#pragma once
// The measurement noise of the robot's sensors (standard deviations): what `synthesize` adds
// to simulated data, and the unit in which a diagnosis over every measured channel weighs
// each channel's residual (a residual of one sigma counts as much in an angle as in an
// acceleration).
#include <string>

namespace gs::ident {

struct NoiseLevels {
    double q_deg = 0.2;
    double position_m = 0.0005;
    double trunkAngle_deg = 0.1;
    double acc_m_s2 = 0.05;
    double gyro_deg_s = 0.3;
    static NoiseLevels none() { return {0, 0, 0, 0, 0}; }
};

/// The noise of a measured column (q<L>_<J>, foot<L>_x|y|z, trunk_*, acc_*, gyro_*);
/// 0 for a column that carries no sensor noise.
double noiseSigma(const std::string& column, const NoiseLevels& levels);

} // namespace gs::ident
