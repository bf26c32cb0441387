#pragma once
// The coordinates a compass search (optimizers.h) walks in over an objective's normalised
// [0, 1]^p. A parameter whose bounds span a decade or more of positive values (a floor's
// stiffness, 200 … 50000 N/m) is searched on a log scale, so that a step is a ratio: on the
// linear scale the search's smallest step (0.005) is 250 N/m, an eighth of a soft floor's
// whole stiffness, and its first step from 1500 N/m lands at 200 or 4000.
#include "ident/objective.h"

#include <optional>
#include <vector>

namespace gs::ident {

class SearchScale {
public:
    explicit SearchScale(const std::vector<Bounds>& bounds);

    /// Whether parameter i is searched on a log scale.
    bool logarithmic(size_t i) const { return log_[i].has_value(); }
    /// Search coordinates to the objective's normalised ones, and back.
    std::vector<double> toObjective(std::vector<double> w) const;
    std::vector<double> fromObjective(std::vector<double> u) const;

private:
    std::vector<std::optional<Bounds>> log_;
};

} // namespace gs::ident
