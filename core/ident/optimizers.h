#pragma once
// Optimisers over an Objective's normalised box [0, 1]^p: the paper's population-level EA,
// CMA-ES from pagmo2, and a local Levenberg-Marquardt refinement with the parameter
// covariance from Ceres Solver.
#include "common/progress.h"
#include "ident/objective.h"

#include <cstdint>
#include <functional>

namespace gs::ident {

// Progress: stage "ea", "cmaes" or "refine"; done = the objective's evaluations so far; best =
// the best error; fraction = this search's share of its budget (identify() replaces it by the
// whole call's share).

struct SearchResult {
    std::vector<double> best;
    double bestError = 0;
    std::vector<double> history; // best error after each generation / iteration
    bool cancelled = false;
};

/// The paper's population-level EA on real vectors: meet with Pm = Cp/Mp, reproduce
/// (two-point crossover) with Pr = 1 - Cp/Mp or fight; otherwise clone and mutate one gene.
SearchResult searchEA(const Objective& f, const std::vector<double>& start, int maxEvaluations,
                      int maxPopulation, uint64_t seed, const ProgressCallback& progress);

/// CMA-ES (pagmo2), one generation per call so that progress and cancel work.
SearchResult searchCMAES(const Objective& f, const std::vector<double>& start, int maxEvaluations,
                         uint64_t seed, const ProgressCallback& progress);

/// Compass (pattern) search of [0, 1]^p from `start`: each coordinate is tried at ±step; a move
/// that lowers the error is kept, and when none does the step halves. It needs no derivatives,
/// so it walks the rough error of floor experiments (contacts make it jagged on the scale of
/// the finite-difference probes), where Levenberg-Marquardt stalls. Stops after
/// `maxEvaluations` errors (the start's included) or when the step falls below `minStep`.
using ErrorFunction = std::function<double(const std::vector<double>&)>;
SearchResult searchCompass(const ErrorFunction& error, const std::vector<double>& start,
                           double step, double minStep, int maxEvaluations);

struct RefineResult {
    std::vector<double> best;
    double cost = 0; // Ceres: 1/2 sum of squared residuals
    int residuals = 0;
    std::vector<double> stddev; // per parameter, normalised units (NaN: not determined)
    bool covarianceOk = false;
    /// ‖J_i‖², the squared norm of each column of the Jacobian the covariance came from
    /// (normalised units): the Gauss-Newton curvature of the sum of squares along parameter i.
    std::vector<double> columnNorm2;
    std::vector<double> history; // best error (the objective's measure) after each iteration
    /// The point with the lowest error of every point the refinement simulated as a step
    /// (not the finite-difference probes), and that error: what the progress reported.
    std::vector<double> bestVisited;
    double bestVisitedError = 0;
    bool cancelled = false;
    std::string report;
};

enum class JacobianUpdate {
    FiniteDifferences, // every Jacobian by forward differences: p simulations each
    Broyden,           // forward differences once, then Broyden's rank-one updates: a quick
                       // screening fit (no covariance from it)
};

/// Levenberg-Marquardt (Ceres) from `start`, finite-difference Jacobian, then the covariance
/// of the estimate (pseudo-inverse of JᵀJ times the residual variance). `progress` is called
/// after every simulation (an iteration runs p + 1 of them), with the best error so far;
/// its false return cancels.
RefineResult refineLM(const Objective& f, const std::vector<double>& start, int maxIterations,
                      const ProgressCallback& progress, bool computeCovariance = true,
                      JacobianUpdate jacobian = JacobianUpdate::FiniteDifferences);

} // namespace gs::ident
