#include "link/recording/recording_plan.h"
#include "ident/dataset.h"

#include <cmath>
#include <stdexcept>

namespace gs::link {

std::vector<std::string> floorColumns() {
    std::vector<std::string> out;
    for (int j = 0; j < robot::kJoints; ++j)
        out.push_back(ident::angleColumnName(j));
    for (const char* c : {"trunk_x", "trunk_y", "trunk_z", "trunk_roll", "trunk_pitch", "trunk_yaw",
                          "acc_x", "acc_y", "gyro_x", "gyro_y", "gyro_z"})
        out.push_back(c);
    return out;
}

PlannedExperiment planFromExperiment(const ident::Experiment& experiment,
                                     const std::vector<std::string>& measuredColumns,
                                     double controlPeriod_s) {
    const ident::ExperimentTable& table = experiment.table;
    if (table.rows() == 0)
        throw std::invalid_argument("experiment " + experiment.id + " has no rows to play");
    PlannedExperiment p;
    p.entry = experiment;
    p.entry.table = {};
    p.measuredColumns = measuredColumns;
    p.duration_s = table.t_s.back();
    const int steps = static_cast<int>(std::floor(p.duration_s / controlPeriod_s + 1e-9)) + 1;
    size_t row = 0;
    for (int k = 0; k < steps; ++k) {
        const double t = k * controlPeriod_s - 1e-9;
        while (row + 1 < table.rows() && table.t_s[row] < t)
            ++row;
        p.steps_deg.push_back(table.refs_deg[row]);
    }
    return p;
}

PlannedExperiment planForGait(const gait::Gait& gait, const robot::LegStateTable& table,
                              const std::string& id, double duration_s) {
    PlannedExperiment p;
    p.entry.id = id;
    p.entry.title = "gait \"" + gait.name + "\" on the floor, " + std::to_string(duration_s) + " s";
    p.entry.file = id + ".csv";
    p.entry.setup = ident::Setup::Floor;
    p.entry.score = ident::Score::EndPosition;
    p.entry.channels = {"trunk_x", "trunk_y"};
    p.entry.weight = 0.0;
    p.measuredColumns = floorColumns();
    const int steps = static_cast<int>(std::ceil(duration_s / gait.controlPeriod_s - 1e-9));
    for (int k = 0; k < steps; ++k)
        p.steps_deg.push_back(gait.referencesAt(k, table));
    p.duration_s = duration_s;
    return p;
}

} // namespace gs::link
