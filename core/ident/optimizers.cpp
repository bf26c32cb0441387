#include "ident/optimizers.h"
#include "common/rng.h"

#include <Eigen/SVD>
#include <algorithm>
#include <ceres/ceres.h>
#include <cmath>
#include <glog/logging.h>
#include <limits>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

namespace gs::ident {

namespace {
// Ceres reports a rank-deficient covariance through glog's LOG(ERROR), which no Ceres option
// silences; refineLM handles that case itself. glog's threshold is a process-wide flag, so it
// is set once while the program loads, before any thread runs a fit (setting it in every fit
// raced with the fits running in parallel).
[[maybe_unused]] const bool kCeresCovarianceQuiet = [] {
    FLAGS_minloglevel = google::GLOG_FATAL;
    return true;
}();
} // namespace

namespace {

struct Individual {
    std::vector<double> x;
    double f;
};

// `steps` of `budget` done (evaluations, iterations); done = the objective's evaluations.
Progress searchProgress(const char* stage, const Objective& f, int64_t steps, int64_t budget,
                        double best) {
    Progress p;
    p.stage = stage;
    p.fraction = fractionOf(steps, budget);
    p.done = f.evaluations();
    p.best = best;
    return p;
}

} // namespace

SearchResult searchEA(const Objective& f, const std::vector<double>& start, int maxEvaluations,
                      int maxPopulation, uint64_t seed, const ProgressCallback& progress) {
    Rng rng(seed);
    const size_t p = f.dimension();
    SearchResult out;
    std::vector<Individual> pop;
    int evals = 0;
    auto evaluate = [&](std::vector<double> x) {
        ++evals;
        return Individual{x, f.error(x)};
    };
    pop.push_back(evaluate(start));
    const int initial =
        std::max(2, static_cast<int>(rng.below(static_cast<uint64_t>(maxPopulation / 2))) + 2);
    double initialBest = pop.front().f;
    while (static_cast<int>(pop.size()) < initial && evals < maxEvaluations) {
        std::vector<double> x(p);
        for (double& v : x)
            v = rng.uniform();
        pop.push_back(evaluate(x));
        initialBest = std::min(initialBest, pop.back().f);
        // the initial population of a large Mp can be the whole budget: report it too
        if (!reportProgress(progress,
                            searchProgress("ea", f, evals, maxEvaluations, initialBest))) {
            out.cancelled = true;
            break;
        }
    }
    auto bestOf = [&] {
        return *std::min_element(
            pop.begin(), pop.end(),
            [](const Individual& a, const Individual& b) { return a.f < b.f; });
    };
    Individual best = bestOf();
    out.history.push_back(best.f);
    while (!out.cancelled && evals < maxEvaluations && pop.size() >= 2) {
        const size_t a = rng.below(pop.size());
        size_t b = rng.below(pop.size() - 1);
        if (b >= a)
            ++b;
        const double share = static_cast<double>(pop.size()) / maxPopulation;
        if (rng.chance(share)) {
            if (rng.chance(1.0 - share) && p >= 2) {
                // two-point crossover on the parameter vector: two offspring
                size_t c1 = rng.below(p), c2 = rng.below(p);
                if (c1 > c2)
                    std::swap(c1, c2);
                std::vector<double> x = pop[a].x, y = pop[b].x;
                for (size_t i = c1; i <= c2; ++i)
                    std::swap(x[i], y[i]);
                pop.push_back(evaluate(x));
                if (evals < maxEvaluations)
                    pop.push_back(evaluate(y));
            } else {
                pop.erase(pop.begin() + static_cast<long>(pop[a].f > pop[b].f ? a : b));
            }
        } else {
            std::vector<double> x = pop[a].x;
            const size_t g = rng.below(p);
            x[g] = std::clamp(x[g] + 0.15 * rng.normal(), 0.0, 1.0);
            pop.push_back(evaluate(x));
        }
        const Individual now = bestOf();
        if (now.f < best.f)
            best = now;
        out.history.push_back(best.f);
        if (!reportProgress(progress, searchProgress("ea", f, evals, maxEvaluations, best.f))) {
            out.cancelled = true;
            break;
        }
    }
    out.best = best.x;
    out.bestError = best.f;
    return out;
}

namespace {

struct PagmoProblem {
    const Objective* objective = nullptr;
    pagmo::vector_double fitness(const pagmo::vector_double& x) const {
        return {objective->error(x)};
    }
    std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
        return {pagmo::vector_double(objective->dimension(), 0.0),
                pagmo::vector_double(objective->dimension(), 1.0)};
    }
};

} // namespace

SearchResult searchCMAES(const Objective& f, const std::vector<double>& start, int maxEvaluations,
                         uint64_t seed, const ProgressCallback& progress) {
    SearchResult out;
    const size_t p = f.dimension();
    const unsigned lambda = 4 + static_cast<unsigned>(3 * std::log(static_cast<double>(p)));
    pagmo::problem prob{PagmoProblem{&f}};
    pagmo::population pop{prob, 0u, static_cast<unsigned>(seed)};
    pop.push_back(start);
    Rng rng(seed);
    while (pop.size() < lambda) {
        std::vector<double> x(p);
        for (size_t i = 0; i < p; ++i)
            x[i] = std::clamp(start[i] + 0.2 * rng.normal(), 0.0, 1.0);
        pop.push_back(x);
    }
    pagmo::algorithm algo{pagmo::cmaes(1u, -1, -1, -1, -1, 0.25, 1e-8, 1e-6, true, true,
                                       static_cast<unsigned>(seed))};
    int used = static_cast<int>(lambda);
    while (used + static_cast<int>(lambda) <= maxEvaluations) {
        pop = algo.evolve(pop);
        used += static_cast<int>(lambda);
        out.history.push_back(pop.champion_f()[0]);
        if (!reportProgress(
                progress, searchProgress("cmaes", f, used, maxEvaluations, pop.champion_f()[0]))) {
            out.cancelled = true;
            break;
        }
    }
    out.best = pop.champion_x();
    out.bestError = pop.champion_f()[0];
    return out;
}

namespace {

/// What the refinement reports while it runs. An iteration with a finite-difference Jacobian
/// runs p + 1 replays of the fit set (minutes on a full data set), so progress is reported
/// after every simulation, not only at the end of an iteration; the best error is the lowest
/// of the step points simulated so far (what identify() adopts).
struct RefineMonitor {
    RefineMonitor(const Objective& objective, const ProgressCallback& cb)
        : f(objective), callback(cb) {}
    const Objective& f;
    const ProgressCallback& callback;
    double bestError = std::numeric_limits<double>::infinity();
    std::vector<double> bestU;
    bool cancelled = false;

    void visited(const std::vector<double>& u) {
        const double e = f.error(u); // served from the objective's memory of the last replays
        if (e < bestError) {
            bestError = e;
            bestU = u;
        }
    }
    /// False once the caller cancelled.
    bool report() {
        Progress p;
        p.stage = "refine";
        p.done = f.evaluations();
        p.best = bestError;
        p.fraction = -1; // identify() knows the plan
        if (!cancelled && !reportProgress(callback, p))
            cancelled = true;
        return !cancelled;
    }
};

/// Residuals of the Objective as a Ceres cost with a forward-difference Jacobian (the
/// simulation has no derivatives; the step is large enough to see through integration noise),
/// or with Broyden's updates of the first one.
class SimulationCost : public ceres::CostFunction {
public:
    SimulationCost(const Objective& f, int residuals, JacobianUpdate update, RefineMonitor* monitor)
        : f_(f), update_(update), monitor_(monitor) {
        set_num_residuals(residuals);
        mutable_parameter_block_sizes()->push_back(static_cast<int>(f.dimension()));
    }
    bool Evaluate(double const* const* parameters, double* residuals,
                  double** jacobians) const override {
        const size_t p = f_.dimension();
        std::vector<double> u(parameters[0], parameters[0] + p);
        if (monitor_ && monitor_->cancelled)
            return false;
        const std::vector<double> r0 = f_.residuals(u);
        if (static_cast<int>(r0.size()) != num_residuals())
            return false;
        if (monitor_) {
            monitor_->visited(u);
            if (!monitor_->report())
                return false;
        }
        std::copy(r0.begin(), r0.end(), residuals);
        if (!jacobians || !jacobians[0])
            return true;
        const Eigen::Map<const Eigen::VectorXd> r(r0.data(), num_residuals());
        const Eigen::Map<const Eigen::VectorXd> x(u.data(), static_cast<long>(p));
        if (update_ == JacobianUpdate::Broyden && jacobian_.size() > 0) {
            const Eigen::VectorXd dx = x - lastX_;
            const double dx2 = dx.squaredNorm();
            if (dx2 > 0)
                jacobian_ += (r - lastR_ - jacobian_ * dx) * dx.transpose() / dx2;
        } else if (!differences(u, r0)) {
            return false;
        }
        lastX_ = x;
        lastR_ = r;
        Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
            jacobians[0], num_residuals(), static_cast<long>(p)) = jacobian_;
        return true;
    }

    /// The Jacobian of the last evaluation that asked for one.
    const Eigen::MatrixXd& lastJacobian() const { return jacobian_; }

private:
    // Forward differences, one simulation per parameter; false if cancelled meanwhile.
    bool differences(const std::vector<double>& u, const std::vector<double>& r0) const {
        const size_t p = f_.dimension();
        jacobian_.resize(num_residuals(), static_cast<long>(p));
        for (size_t i = 0; i < p; ++i) {
            std::vector<double> v = u;
            double h = 0.01;
            if (v[i] + h > 1.0)
                h = -h;
            v[i] += h;
            const std::vector<double> r1 = f_.residuals(v);
            if (static_cast<int>(r1.size()) != num_residuals())
                return false;
            for (int k = 0; k < num_residuals(); ++k)
                jacobian_(k, static_cast<long>(i)) = (r1[k] - r0[k]) / h;
            if (monitor_ && !monitor_->report())
                return false;
        }
        return true;
    }

    const Objective& f_;
    JacobianUpdate update_;
    RefineMonitor* monitor_;
    mutable Eigen::MatrixXd jacobian_;
    mutable Eigen::VectorXd lastX_, lastR_;
};

class CeresProgress : public ceres::IterationCallback {
public:
    CeresProgress(RefineMonitor& monitor, std::vector<double>* history)
        : monitor_(monitor), history_(history) {}
    ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override {
        history_->push_back(monitor_.bestError);
        return monitor_.report() ? ceres::SOLVER_CONTINUE : ceres::SOLVER_ABORT;
    }

private:
    RefineMonitor& monitor_;
    std::vector<double>* history_;
};

// Standard deviations of the fitted parameters from the curvature of the error at the fit:
// Ceres's covariance where the Jacobian has full rank; otherwise the parameters that take part
// in the directions the data cannot see stay undetermined (NaN) and the others get their
// variance from the pseudo-inverse of JᵀJ.
void estimateCovariance(ceres::Problem& problem, RefineResult& out) {
    const size_t p = out.best.size();
    const int m = out.residuals;
    const double dof = std::max(1, m - static_cast<int>(p));
    const double sigma2 = 2.0 * out.cost / dof;
    out.stddev.assign(p, std::numeric_limits<double>::quiet_NaN());
    ceres::Covariance::Options co;
    co.algorithm_type = ceres::DENSE_SVD;
    co.null_space_rank = 0; // fail on a rank-deficient problem rather than hide it
    co.min_reciprocal_condition_number = 1e-12;
    ceres::Covariance covariance(co);
    std::vector<std::pair<const double*, const double*>> blocks = {
        {out.best.data(), out.best.data()}};
    if (covariance.Compute(blocks, &problem)) {
        std::vector<double> cov(p * p);
        covariance.GetCovarianceBlock(out.best.data(), out.best.data(), cov.data());
        for (size_t i = 0; i < p; ++i) {
            const double v = cov[i * p + i] * sigma2;
            out.stddev[i] = v >= 0 ? std::sqrt(v) : std::numeric_limits<double>::quiet_NaN();
        }
        out.covarianceOk = true;
    } else {
        ceres::CRSMatrix jac;
        double c = 0;
        if (!problem.Evaluate(ceres::Problem::EvaluateOptions(), &c, nullptr, nullptr, &jac))
            return; // cancelled: every parameter stays undetermined
        Eigen::MatrixXd J = Eigen::MatrixXd::Zero(jac.num_rows, jac.num_cols);
        for (int r = 0; r < jac.num_rows; ++r)
            for (int k = jac.rows[r]; k < jac.rows[r + 1]; ++k)
                J(r, jac.cols[k]) = jac.values[k];
        Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinV);
        const Eigen::VectorXd sv = svd.singularValues();
        const double tol = 1e-4 * (sv.size() ? sv(0) : 1.0);
        Eigen::MatrixXd pinv = Eigen::MatrixXd::Zero(static_cast<long>(p), static_cast<long>(p));
        std::vector<bool> undetermined(p, false);
        for (long k = 0; k < sv.size(); ++k) {
            const Eigen::VectorXd v = svd.matrixV().col(k);
            if (sv(k) > tol) {
                pinv += v * v.transpose() / (sv(k) * sv(k));
            } else {
                for (size_t i = 0; i < p; ++i)
                    if (std::abs(v(static_cast<long>(i))) > 0.3)
                        undetermined[i] = true;
            }
        }
        for (size_t i = 0; i < p; ++i)
            if (!undetermined[i])
                out.stddev[i] = std::sqrt(
                    std::max(0.0, pinv(static_cast<long>(i), static_cast<long>(i)) * sigma2));
    }
}

} // namespace

SearchResult searchCompass(const ErrorFunction& error, const std::vector<double>& start,
                           double step, double minStep, int maxEvaluations) {
    SearchResult out;
    out.best = start;
    out.bestError = error(start);
    int used = 1;
    while (step >= minStep && used < maxEvaluations) {
        bool moved = false;
        for (size_t i = 0; i < start.size() && used < maxEvaluations; ++i) {
            for (double sign : {1.0, -1.0}) {
                std::vector<double> v = out.best;
                v[i] = std::clamp(v[i] + sign * step, 0.0, 1.0);
                if (v[i] == out.best[i] || used >= maxEvaluations)
                    continue;
                const double e = error(v);
                ++used;
                if (e < out.bestError) {
                    out.best = std::move(v);
                    out.bestError = e;
                    moved = true;
                    break;
                }
            }
        }
        out.history.push_back(out.bestError);
        if (!moved)
            step /= 2;
    }
    return out;
}

RefineResult refineLM(const Objective& f, const std::vector<double>& start, int maxIterations,
                      const ProgressCallback& progress, bool computeCovariance,
                      JacobianUpdate jacobian) {
    RefineResult out;
    const size_t p = f.dimension();
    out.best = start;
    const int m = static_cast<int>(f.residuals(start).size());
    out.residuals = m;
    RefineMonitor monitor(f, progress);
    monitor.visited(start);
    ceres::Problem problem;
    auto* cost = new SimulationCost(f, m, jacobian, &monitor);
    problem.AddResidualBlock(cost, nullptr, out.best.data());
    for (size_t i = 0; i < p; ++i) {
        problem.SetParameterLowerBound(out.best.data(), static_cast<int>(i), 0.0);
        problem.SetParameterUpperBound(out.best.data(), static_cast<int>(i), 1.0);
    }
    ceres::Solver::Options options;
    options.linear_solver_type = ceres::DENSE_QR;
    options.max_num_iterations = maxIterations;
    options.function_tolerance = 1e-5;
    options.parameter_tolerance = 1e-4;
    options.num_threads = 1;
    options.logging_type = ceres::SILENT;
    CeresProgress callback(monitor, &out.history);
    options.callbacks.push_back(&callback);
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    out.cost = summary.final_cost;
    out.report = summary.BriefReport();
    out.bestVisited = monitor.bestU;
    out.bestVisitedError = monitor.bestError;
    out.cancelled = monitor.cancelled;

    if (computeCovariance && !out.cancelled) {
        monitor.cancelled = false; // the covariance's Jacobian needs its simulations
        estimateCovariance(problem, out);
        const Eigen::MatrixXd& J = cost->lastJacobian();
        if (J.cols() == static_cast<long>(p))
            for (long i = 0; i < J.cols(); ++i)
                out.columnNorm2.push_back(J.col(i).squaredNorm());
    }
    return out;
}

} // namespace gs::ident
