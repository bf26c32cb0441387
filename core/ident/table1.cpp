#include "ident/table1.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace gs::ident {

double forwardSpeed(const std::vector<double>& t_s,
                    const std::map<std::string, std::vector<double>>& columns) {
    const auto y = columns.find("trunk_y");
    if (y == columns.end())
        return NAN;
    const std::vector<double>& v = y->second;
    const size_t n = std::min(v.size(), t_s.size());
    size_t first = n, last = n;
    for (size_t i = 0; i < n; ++i)
        if (std::isfinite(v[i])) {
            if (first == n)
                first = i;
            last = i;
        }
    if (first == n || last == first || t_s[last] <= t_s[first])
        return NAN;
    return (v[last] - v[first]) / (t_s[last] - t_s[first]);
}

bool isGaitExperiment(const Experiment& e) {
    return e.setup == Setup::Floor && e.score == Score::EndPosition;
}

namespace {

double relativeError(double simulated, double measured) {
    return 100 * std::abs(simulated - measured) / std::max(std::abs(measured), 1e-9);
}

struct MeanSd {
    double mean = NAN, sd = 0;
};

MeanSd meanSd(const std::vector<double>& v) {
    MeanSd out;
    if (v.empty())
        return out;
    double s = 0;
    for (double x : v)
        s += x;
    out.mean = s / static_cast<double>(v.size());
    if (v.size() > 1) {
        double q = 0;
        for (double x : v)
            q += (x - out.mean) * (x - out.mean);
        out.sd = std::sqrt(q / static_cast<double>(v.size() - 1)); // sample sd
    }
    return out;
}

} // namespace

Table1 paperTable1(const std::vector<IdentifyResult>& runs, const std::vector<uint64_t>& seeds) {
    Table1 t;
    t.repetitions = static_cast<int>(runs.size());
    t.seeds = seeds;
    if (runs.empty())
        return t;
    std::vector<double> runMeans(runs.size(), 0.0);
    int rows = 0;
    for (size_t i = 0; i < runs.front().table.size(); ++i) {
        const TableRow& first = runs.front().table[i];
        if (!first.gait)
            continue;
        Table1Row row;
        row.id = first.id;
        row.heldOut = first.heldOut;
        row.measured_mps = first.speedMeasured_mps;
        row.before_mps = first.speedBefore_mps;
        row.errorBefore_pct = relativeError(row.before_mps, row.measured_mps);
        std::vector<double> speeds, errors;
        for (size_t k = 0; k < runs.size(); ++k) {
            const TableRow& r = runs[k].table.at(i);
            speeds.push_back(r.speedAfter_mps);
            errors.push_back(relativeError(r.speedAfter_mps, row.measured_mps));
            runMeans[k] += errors.back();
        }
        const MeanSd s = meanSd(speeds), e = meanSd(errors);
        row.afterMean_mps = s.mean;
        row.afterSd_mps = s.sd;
        row.errorAfterMean_pct = e.mean;
        row.errorAfterSd_pct = e.sd;
        t.meanErrorBefore_pct += row.errorBefore_pct;
        t.rows.push_back(row);
        ++rows;
    }
    if (rows == 0)
        return t;
    t.meanErrorBefore_pct /= rows;
    for (double& m : runMeans)
        m /= rows;
    const MeanSd all = meanSd(runMeans);
    t.meanErrorAfter_pct = all.mean;
    t.meanErrorAfterSd_pct = all.sd;
    return t;
}

std::vector<IdentifyResult> identifyRepeated(const sim::SimModel& start, const Dataset& data,
                                             const IdentifyOptions& options, int repetitions,
                                             std::vector<uint64_t>* seeds) {
    std::vector<IdentifyResult> runs;
    for (int k = 0; k < repetitions; ++k) {
        IdentifyOptions o = options;
        o.seed = options.seed + static_cast<uint64_t>(k);
        runs.push_back(identify(start, data, o));
        if (seeds)
            seeds->push_back(o.seed);
        if (runs.back().cancelled) {
            // A run cut short would pull the table's means towards its unfinished fit; it is
            // kept only when it is the only one there is.
            if (runs.size() > 1) {
                runs.pop_back();
                if (seeds)
                    seeds->pop_back();
            }
            break;
        }
    }
    return runs;
}

Json table1ToJson(const Table1& t) {
    Json rows = Json::array();
    for (const Table1Row& r : t.rows)
        rows.push_back({{"id", r.id},
                        {"held_out", r.heldOut},
                        {"measured_mps", r.measured_mps},
                        {"before_mps", r.before_mps},
                        {"after_mean_mps", r.afterMean_mps},
                        {"after_sd_mps", r.afterSd_mps},
                        {"error_before_pct", r.errorBefore_pct},
                        {"error_after_mean_pct", r.errorAfterMean_pct},
                        {"error_after_sd_pct", r.errorAfterSd_pct}});
    return {{"repetitions", t.repetitions},
            {"repetition", "one identification run per seed"},
            {"seeds", t.seeds},
            {"rows", rows},
            {"mean_error_before_pct", t.meanErrorBefore_pct},
            {"mean_error_after_pct", t.meanErrorAfter_pct},
            {"mean_error_after_sd_pct", t.meanErrorAfterSd_pct}};
}

std::string table1Text(const Table1& t) {
    std::ostringstream o;
    char line[200];
    o << "Table 1 (" << t.repetitions << " repetition" << (t.repetitions == 1 ? "" : "s")
      << ": identification runs, seeds";
    for (uint64_t s : t.seeds)
        o << " " << s;
    o << "); forward speed in m/s, after: mean ± sd\n";
    std::snprintf(line, sizeof line, "%-6s %9s %9s %18s %10s %18s\n", "gait", "measured", "before",
                  "after", "error % before", "error % after");
    o << line;
    for (const Table1Row& r : t.rows) {
        std::snprintf(line, sizeof line, "%-6s %9.4f %9.4f %9.4f ± %-6.4f %14.1f %10.1f ± %-5.1f\n",
                      (r.id + (r.heldOut ? "*" : "")).c_str(), r.measured_mps, r.before_mps,
                      r.afterMean_mps, r.afterSd_mps, r.errorBefore_pct, r.errorAfterMean_pct,
                      r.errorAfterSd_pct);
        o << line;
    }
    std::snprintf(line, sizeof line,
                  "mean error %.1f %% -> %.1f ± %.1f %%  (* verification gait, not fitted)\n",
                  t.meanErrorBefore_pct, t.meanErrorAfter_pct, t.meanErrorAfterSd_pct);
    o << line;
    return o.str();
}

} // namespace gs::ident
