#include "ident/search_scale.h"

#include <algorithm>
#include <cmath>

namespace gs::ident {

SearchScale::SearchScale(const std::vector<Bounds>& bounds) {
    for (const Bounds& b : bounds)
        log_.push_back(b.lo > 0 && b.hi >= 10 * b.lo ? std::optional(b) : std::nullopt);
}

std::vector<double> SearchScale::toObjective(std::vector<double> w) const {
    for (size_t i = 0; i < w.size(); ++i)
        if (const auto& b = log_[i])
            w[i] = std::clamp((b->lo * std::exp(w[i] * std::log(b->hi / b->lo)) - b->lo) /
                                  (b->hi - b->lo),
                              0.0, 1.0);
    return w;
}

std::vector<double> SearchScale::fromObjective(std::vector<double> u) const {
    for (size_t i = 0; i < u.size(); ++i)
        if (const auto& b = log_[i])
            u[i] = std::log((b->lo + u[i] * (b->hi - b->lo)) / b->lo) / std::log(b->hi / b->lo);
    return u;
}

} // namespace gs::ident
