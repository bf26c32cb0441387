#include "ident/noise_levels.h"

namespace gs::ident {

double noiseSigma(const std::string& column, const NoiseLevels& n) {
    if (column.empty())
        return 0;
    if (column[0] == 'q')
        return n.q_deg;
    if (column.rfind("foot", 0) == 0 || column == "trunk_x" || column == "trunk_y" ||
        column == "trunk_z")
        return n.position_m;
    if (column.rfind("trunk_", 0) == 0)
        return n.trunkAngle_deg;
    if (column.rfind("acc", 0) == 0)
        return n.acc_m_s2;
    if (column.rfind("gyro", 0) == 0)
        return n.gyro_deg_s;
    return 0;
}

} // namespace gs::ident
