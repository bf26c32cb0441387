#pragma once
// Model identification (paper, section 6.2): fit the base parameters and the enabled
// effects' parameters to a data set with the paper's EA or CMA-ES, the staged search-space
// reduction, a Levenberg-Marquardt refinement (Ceres), and confidence intervals from the
// curvature of the error; reported as the paper's Table 1.
#include "common/json_util.h"
#include "ident/optimizers.h"

namespace gs::ident {

/// EA: the paper's EA (Mp = 40) and CMAES, each staged (half the budget in the whole box, half
/// in the box narrowed where the best solutions agree); Paper: the paper's own procedure
/// (paper_search.h: three EA runs with Mp = 100, then the narrowed search space).
enum class Optimizer { EA, CMAES, Paper };

struct IdentifyOptions {
    Optimizer optimizer = Optimizer::CMAES;
    std::vector<std::string> parameters;  // empty: base + the enabled effects' parameters
    std::vector<std::string> experiments; // fit set; empty: every experiment with weight > 0
    int maxEvaluations = 60;              // global search budget (0: local refinement only)
    int refineIterations = 10;
    bool staged = true; // narrow the bounds of fast-converging parameters
    uint64_t seed = 1;
    int threads = 0;
    /// done: simulations so far; total and fraction over the global search's budget plus
    /// about four simulations per refinement iteration; best: the best error.
    ProgressCallback progress;
};

struct ParameterEstimate {
    std::string name, unit;
    double initial = 0, value = 0, ciLow = 0, ciHigh = 0; // the interval clipped to the bounds
    bool identifiable = false; // the interval can be trusted (interval_check.h) and is narrow
    std::string problem;       // why not, if not
};

struct TableRow {
    std::string id;
    std::string quantity; // what "measured" and "simulated" are
    double measured = 0, simulatedBefore = 0, simulatedAfter = 0;
    double errorBefore = 0, errorAfter = 0; // F_j
    double errorPercentBefore = 0, errorPercentAfter = 0;
    /// Table 1's figures (table1.h), for a gait experiment (floor, end position): forward
    /// speeds in m/s, NaN for the other experiments.
    bool gait = false, heldOut = false;
    double speedMeasured_mps = 0, speedBefore_mps = 0, speedAfter_mps = 0;
};

struct IdentifyResult {
    sim::SimModel model;
    double errorBefore = 0, errorAfter = 0;     // eq. 8 on the fit set
    double heldOutBefore = 0, heldOutAfter = 0; // weight-0 experiments
    std::vector<ParameterEstimate> parameters;
    std::vector<TableRow> table;
    std::vector<double> history; // best eq. 8 error as the fit proceeds
    int evaluations = 0;
    double wall_s = 0;
    bool cancelled = false;
    std::vector<std::string> warnings;
};

IdentifyResult identify(const sim::SimModel& start, const Dataset& data,
                        const IdentifyOptions& options = {});

Json identifyToJson(const IdentifyResult& result);

/// Table 1 rows from replays before and after.
std::vector<TableRow> makeTable(const Dataset& data, const sim::SimModel& before,
                                const sim::SimModel& after, int threads);

} // namespace gs::ident
