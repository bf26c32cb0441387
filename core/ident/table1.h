#pragma once
// The paper's Table 1 (section 6.2): for each gait experiment (the floor experiments scored by
// their end position: exp5..exp8 and the verification gaits) the measured forward speed, the
// simulated speed before identification (the start model) and after, and the relative error
// of the simulated speed, averaged over repetitions of the identification with their
// standard deviation. A repetition is one identification run with its own seed
// (docs/paper-fidelity.md): the seed is what varies between runs on the same data set.
#include "common/json_util.h"
#include "ident/identify.h"

#include <string>
#include <vector>

namespace gs::ident {

/// Forward speed (m/s): the trunk's progress along +y (the walking direction, as the
/// evolution's eq. 5) from the first to the last sample with a finite trunk_y, over that
/// time. NaN without a trunk_y column.
double forwardSpeed(const std::vector<double>& t_s,
                    const std::map<std::string, std::vector<double>>& columns);

/// The experiments Table 1 reports: floor experiments scored by end position.
bool isGaitExperiment(const Experiment& e);

struct Table1Row {
    std::string id;
    bool heldOut = false; // weight 0: a verification gait, not fitted
    double measured_mps = 0, before_mps = 0;
    double afterMean_mps = 0, afterSd_mps = 0;
    double errorBefore_pct = 0; // |simulated - measured| / |measured| * 100
    double errorAfterMean_pct = 0, errorAfterSd_pct = 0;
};

struct Table1 {
    std::vector<Table1Row> rows;
    int repetitions = 0;
    std::vector<uint64_t> seeds;
    /// Over the rows: the mean relative error before, and after (mean and sd over the
    /// repetitions of each repetition's mean over the rows).
    double meanErrorBefore_pct = 0, meanErrorAfter_pct = 0, meanErrorAfterSd_pct = 0;
};

/// Table 1 from the runs' own before/after replays (IdentifyResult::table).
Table1 paperTable1(const std::vector<IdentifyResult>& runs, const std::vector<uint64_t>& seeds);

/// `repetitions` identification runs with seeds options.seed, options.seed + 1, ...
/// (each with the options' budget); stops at a cancelled run and leaves it out unless it is
/// the first, so a Table 1 averages only the repetitions that completed.
std::vector<IdentifyResult> identifyRepeated(const sim::SimModel& start, const Dataset& data,
                                             const IdentifyOptions& options, int repetitions,
                                             std::vector<uint64_t>* seeds);

Json table1ToJson(const Table1& table);
/// The table as text, one row per experiment: "exp5  0.1764  0.1402  0.171 ± 0.002 ...".
std::string table1Text(const Table1& table);

} // namespace gs::ident
