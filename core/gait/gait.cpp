#include "gait/gait.h"

#include <cmath>
#include <stdexcept>

namespace gs::gait {

const char* encodingName(Encoding encoding) {
    return encoding == Encoding::Discrete ? "discrete" : "continuous";
}

int stepsFor(double cycleTime_s, double controlPeriod_s) {
    if (!(cycleTime_s > 0) || !(controlPeriod_s > 0))
        throw std::invalid_argument("stepsFor: Ts and Tp must be positive");
    return static_cast<int>(std::ceil(cycleTime_s / controlPeriod_s - 1e-9));
}

namespace {

// A gait of `steps` columns, all of them played; its cells are not set.
Gait sizedGait(Encoding encoding, int steps, double controlPeriod_s) {
    Gait g;
    g.encoding = encoding;
    g.steps = steps;
    g.cycleLength = steps;
    g.controlPeriod_s = controlPeriod_s;
    return g;
}

} // namespace

Gait Gait::makeDiscrete(int steps, double controlPeriod_s) {
    Gait g = sizedGait(Encoding::Discrete, steps, controlPeriod_s);
    for (auto& row : g.states)
        row.assign(static_cast<size_t>(steps), 0);
    return g;
}

Gait Gait::makeContinuous(int steps, double controlPeriod_s) {
    Gait g = sizedGait(Encoding::Continuous, steps, controlPeriod_s);
    g.refs_deg.assign(static_cast<size_t>(steps), robot::JointArray{});
    return g;
}

int Gait::columnAt(int64_t step) const {
    if (step < 0)
        throw std::invalid_argument("Gait::columnAt: negative control step");
    const int p = period();
    if (p <= 0)
        throw std::logic_error("Gait::columnAt: empty gait");
    return static_cast<int>(step % p);
}

ContinuousSource continuousSource(int period, bool shifted, int column) {
    if (!shifted)
        return {column, column};
    auto wrap = [period](int c) { return (c % period + period) % period; };
    const int delay = period / 2;
    // Odd period: half a stride falls between two columns; play the mean of both.
    return {wrap(column - delay), wrap(column - delay - period % 2)};
}

double ContinuousSource::value(const std::vector<robot::JointArray>& refs, int joint) const {
    const double a = refs[static_cast<size_t>(first)][static_cast<size_t>(joint)];
    if (first == second)
        return a;
    return 0.5 * (a + refs[static_cast<size_t>(second)][static_cast<size_t>(joint)]);
}

int Gait::stateAt(int leg, int64_t step) const {
    const LegDerivation d = legDerivation(rules, leg);
    const int s = states[static_cast<size_t>(d.root)][static_cast<size_t>(columnAt(step))];
    return d.shifted ? robot::phaseShift(s) : s;
}

double Gait::refAt_deg(int joint, int64_t step) const {
    const int leg = joint / robot::kJointsPerLeg;
    const LegDerivation d = legDerivation(rules, leg);
    const ContinuousSource source = continuousSource(period(), d.shifted, columnAt(step));
    return source.value(refs_deg, robot::jointIndex(d.root, joint % robot::kJointsPerLeg));
}

StepGrid Gait::expand(int count) const {
    StepGrid grid;
    grid.encoding = encoding;
    grid.steps = count > 0 ? count : steps;
    if (encoding == Encoding::Discrete) {
        for (int leg = 0; leg < robot::kLegs; ++leg) {
            auto& row = grid.states[static_cast<size_t>(leg)];
            row.resize(static_cast<size_t>(grid.steps));
            for (int t = 0; t < grid.steps; ++t)
                row[static_cast<size_t>(t)] = stateAt(leg, t);
        }
    } else {
        grid.refs_deg.resize(static_cast<size_t>(grid.steps));
        for (int t = 0; t < grid.steps; ++t)
            for (int j = 0; j < robot::kJoints; ++j)
                grid.refs_deg[static_cast<size_t>(t)][static_cast<size_t>(j)] = refAt_deg(j, t);
    }
    return grid;
}

CellRole Gait::cellRole(int leg, int64_t step) const {
    if (step >= period())
        return CellRole::Repeated;
    return isFreeLeg(rules, leg) ? CellRole::Free : CellRole::DerivedByRule;
}

int Gait::supportCount(int64_t step) const {
    if (encoding != Encoding::Discrete)
        return -1;
    int count = 0;
    for (int leg = 0; leg < robot::kLegs; ++leg)
        count += robot::isSupport(stateAt(leg, step)) ? 1 : 0;
    return count;
}

int Gait::minSupportLegs() const {
    if (encoding != Encoding::Discrete)
        return -1;
    int least = robot::kLegs;
    for (int t = 0; t < period(); ++t)
        least = std::min(least, supportCount(t));
    return least;
}

robot::JointArray Gait::referencesAt(int64_t step, const robot::LegStateTable& table) const {
    if (encoding == Encoding::Discrete) {
        std::array<int, robot::kLegs> legStates{};
        for (int leg = 0; leg < robot::kLegs; ++leg)
            legStates[static_cast<size_t>(leg)] = stateAt(leg, step);
        return robot::referencesForStates(table, legStates);
    }
    robot::JointArray refs{};
    for (int j = 0; j < robot::kJoints; ++j)
        refs[static_cast<size_t>(j)] = refAt_deg(j, step);
    return refs;
}

void Gait::applyRules() {
    for (int leg = 0; leg < robot::kLegs; ++leg) {
        const LegDerivation d = legDerivation(rules, leg);
        if (d.source < 0)
            continue;
        if (encoding == Encoding::Discrete) {
            const auto& root = states[static_cast<size_t>(d.root)];
            auto& row = states[static_cast<size_t>(leg)];
            row.resize(root.size());
            for (size_t c = 0; c < root.size(); ++c)
                row[c] = d.shifted ? robot::phaseShift(root[c]) : root[c];
        } else {
            const int p = period();
            for (int c = 0; c < static_cast<int>(refs_deg.size()); ++c) {
                const ContinuousSource source = continuousSource(p, d.shifted, c % p);
                for (int j = 0; j < robot::kJointsPerLeg; ++j)
                    refs_deg[static_cast<size_t>(c)]
                            [static_cast<size_t>(robot::jointIndex(leg, j))] =
                                source.value(refs_deg, robot::jointIndex(d.root, j));
            }
        }
    }
}

} // namespace gs::gait
