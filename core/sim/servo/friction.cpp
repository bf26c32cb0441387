#include "sim/servo/friction.h"

#include <algorithm>
#include <cmath>

namespace gs::sim::servo {

double frictionLimit_nm(const FrictionBudget& b, double w) {
    return b.coulomb_nm + b.viscous_nms_per_rad * std::abs(w);
}

double frictionTorque(const FrictionBudget& b, double w, double stop) {
    const double limit = frictionLimit_nm(b, w);
    const double sign = (stop > 0) - (stop < 0);
    return -sign * std::min(std::abs(stop), limit);
}

} // namespace gs::sim::servo
