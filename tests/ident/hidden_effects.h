#pragma once
// The hidden truths of the confusion tables (one effect, or a pair) and how their estimates are
// scored: shared by test_diagnose_confusion and test_diagnose_pairs.
#include "common/rng.h"
#include "ident/diagnose.h"
#include "sim/model.h"
#include "sim/parameters.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace gs::test {

/// Draws the hidden effect's parameters in a range where the effect is physically plain
/// (a 0.1 deg backlash is no diagnosis problem but a noise problem).
/// `effect` ("none": nothing) added to `m`, its parameters drawn from `rng`.
inline void addHiddenEffect(sim::SimModel& m, const std::string& effect, Rng& rng) {
    auto uniform = [&](double lo, double hi) { return rng.uniform(lo, hi); };
    if (effect == "none")
        return;
    sim::setEffectEnabled(m, effect, true);
    const int leg = static_cast<int>(rng.below(robot::kLegs));
    if (effect == "backlash") {
        sim::setParameter(m, "backlash.width_deg", uniform(2.5, 6));
    } else if (effect == "latency") {
        sim::setParameter(m, "latency.delay_ms", uniform(25, 80));
    } else if (effect == "joint_friction") {
        sim::setParameter(m, "joint_friction.coulomb_nm", uniform(0.1, 0.25));
        sim::setParameter(m, "joint_friction.viscous_nms", uniform(0.0, 0.03));
    } else if (effect == "deadband") {
        sim::setParameter(m, "deadband.width_deg", uniform(1.5, 4));
    } else if (effect == "soft_floor") {
        sim::setParameter(m, "soft_floor.stiffness_n_per_m", uniform(800, 3000));
        sim::setParameter(m, "soft_floor.damping_ns_per_m", uniform(20, 80));
    } else if (effect == "foot_friction") {
        sim::setParameter(m, "foot_friction.mu", uniform(0.25, 0.5));
    } else if (effect == "payload") {
        sim::setParameter(m, "payload.mass_kg", uniform(0.25, 0.6));
        sim::setParameter(m, "payload.x_m", uniform(-0.03, 0.03));
        sim::setParameter(m, "payload.y_m", uniform(-0.06, 0.06));
    } else if (effect == "weak_servo") {
        // a femur or tibia servo: a weak coxa servo carries no load and shows nowhere
        sim::setEffectJoint(m, effect, robot::jointIndex(leg, 1 + static_cast<int>(rng.below(2))));
        sim::setParameter(m, "weak_servo.torque_nm", uniform(0.2, 0.45));
    } else if (effect == "sensor_offset") {
        sim::setEffectJoint(
            m, effect, robot::jointIndex(leg, static_cast<int>(rng.below(robot::kJointsPerLeg))));
        const double magnitude = uniform(2, 5);
        sim::setParameter(m, "sensor_offset.offset_deg",
                          rng.uniform() < 0.5 ? -magnitude : magnitude);
    } else {
        // Any other effect of the library: each parameter from the range its effect declares
        // plain to see, a one-joint effect on a femur or tibia.
        const sim::Effect& e = *sim::effectNamed(effect);
        for (const sim::ParameterSpec& p : e.description().parameters)
            sim::setParameter(m, effect + "." + p.key,
                              p.plainMax > p.plainMin ? uniform(p.plainMin, p.plainMax)
                                                      : p.defaultValue);
        if (e.description().joints == sim::JointSelector::One)
            sim::setEffectJoint(m, effect,
                                robot::jointIndex(leg, 1 + static_cast<int>(rng.below(2))));
    }
}

/// A seed for `rng` from the case's name and seed (FNV-1a: the same draws on every platform).
inline uint64_t caseSeed(const std::string& name, uint64_t seed) {
    uint64_t h = 1469598103934665603ull;
    for (unsigned char ch : name)
        h = (h ^ ch) * 1099511628211ull;
    return seed * 7919 + h;
}

/// The default model with a randomised servo and trunk mass.
inline sim::SimModel randomisedBase(Rng& rng) {
    sim::SimModel m = sim::defaultModel();
    m.base.servoGain_per_s = rng.uniform(7, 12);
    m.base.omegaMax_rad_s = rng.uniform(3.5, 5.5);
    m.base.trunkMass_kg = rng.uniform(0.95, 1.15);
    return m;
}

/// The truth of one confusion-table case: a randomised base with `effect` at a plain size.
inline sim::SimModel truthWith(const std::string& effect, uint64_t seed) {
    Rng rng(caseSeed(effect, seed));
    sim::SimModel m = randomisedBase(rng);
    addHiddenEffect(m, effect, rng);
    return m;
}

/// The truth of one pairs-table case: a randomised base with `first`, then `second`.
inline sim::SimModel truthWithPair(const std::string& first, const std::string& second,
                                   uint64_t seed) {
    Rng rng(caseSeed(first + "+" + second, seed));
    sim::SimModel m = randomisedBase(rng);
    addHiddenEffect(m, first, rng);
    addHiddenEffect(m, second, rng);
    return m;
}

inline double median(std::vector<double> v) {
    if (v.empty())
        return 0;
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// Whether `value` of parameter `p` sits on a point a fit starts from (to 1e-6 relative): one
/// of the effect's start-grid values or the parameter's default, where the candidate model
/// starts. The fit never moved it.
inline bool onStartPoint(const sim::Effect& e, const sim::ParameterSpec& p, double value) {
    const auto at = [&](double start) {
        return std::abs(value - start) <= 1e-6 * std::max(1.0, std::abs(start));
    };
    if (at(p.defaultValue))
        return true;
    for (bool all : {false, true})
        for (const auto& point : e.startGrid(all))
            for (double start : point)
                if (at(start))
                    return true;
    return false;
}

/// The profile of parameter `name` in `profile` (ident/profile_check.h), or nullptr.
inline const ident::ParameterProfile* profileOf(const std::vector<ident::ParameterProfile>& profile,
                                                const std::string& name) {
    for (const auto& p : profile)
        if (p.name == name)
            return &p;
    return nullptr;
}

/// A fitted value left on a start point (a start-grid value or the default), for the log.
struct OnGridEstimate {
    std::string text;          // "name = value (seed of effect)", and what else fits as well
    bool undetermined = false; // its profile says the data do not pin it down
};

/// A named hidden effect's fitted `values` against the truth: each parameter's relative error
/// appended to `errors`, those left on a start point to `onGrid`. A parameter whose
/// profile (the final model's, when the diagnosis searched it) says the data leave it
/// undetermined is marked so, with the values that fit as well. Returns the log's line.
inline std::string parameterErrors(const sim::SimModel& truth,
                                   const std::map<std::string, double>& values,
                                   const std::string& effect, std::vector<double>& errors,
                                   std::vector<OnGridEstimate>& onGrid,
                                   const std::vector<ident::ParameterProfile>& profile = {}) {
    const sim::Effect& e = *sim::effectNamed(effect);
    std::ostringstream out;
    out.precision(4);
    for (const sim::ParameterSpec& p : e.description().parameters) {
        const std::string name = effect + "." + p.key;
        const auto it = values.find(name);
        if (it == values.end())
            continue;
        double t = sim::getParameter(truth, name), v = it->second;
        out << " " << name << "=" << v;
        const ident::ParameterProfile* pr = profileOf(profile, name);
        const bool undetermined = pr && !pr->determined;
        std::ostringstream allowed;
        if (undetermined) {
            allowed.precision(4);
            allowed << "UNDETERMINED by the data: " << pr->lo << " … " << pr->hi << " fit as well";
        }
        if (onStartPoint(e, p, v)) {
            onGrid.push_back({name + " = " + std::to_string(v) + " (seed of " + effect + ")" +
                                  (undetermined ? "; " + allowed.str() : ""),
                              undetermined});
            out << " ON A START POINT";
        }
        if (undetermined)
            out << " " << allowed.str();
        out << " (truth " << t;
        // The data fix a payload's mass together with the trunk's (the fit trades one for the
        // other): what is scored is their sum.
        if (name == "payload.mass_kg" && values.count("trunk_mass")) {
            t += truth.base.trunkMass_kg;
            v += values.at("trunk_mass");
            out << "; with the trunk " << v << " for " << t;
        }
        // An offset under 10 mm moves the centre of mass of a 1.3 kg robot by under 3 mm,
        // below what the noise of the attitude and the end positions resolves.
        if (effect == "payload" && (p.key == "x_m" || p.key == "y_m") && std::abs(t) < 0.01) {
            out << ", under 10 mm: not scored)";
            continue;
        }
        const double err = std::abs(t) > 1e-12 ? std::abs(v / t - 1) : std::abs(v);
        errors.push_back(err);
        out << ", " << 100 * err << " %)";
    }
    return out.str();
}

/// The closing lines of a table: how many estimates, their median and largest relative error,
/// and each one left on a start point.
inline std::string parameterSummary(const std::vector<double>& errors,
                                    const std::vector<OnGridEstimate>& onGrid) {
    std::ostringstream s;
    const auto undetermined = std::count_if(onGrid.begin(), onGrid.end(),
                                            [](const OnGridEstimate& g) { return g.undetermined; });
    s << errors.size() << " estimates, median " << 100 * median(errors) << " %, largest "
      << 100 * (errors.empty() ? 0 : *std::max_element(errors.begin(), errors.end()))
      << " %; on a start point: " << onGrid.size() << " (the data leave " << undetermined
      << " of them undetermined)";
    for (const auto& g : onGrid)
        s << "\n  " << g.text;
    return s.str();
}

/// A diagnosis's ranking for the log: " effect@joint=score" per candidate, "*" where it is
/// significant, and its fit time where `withTimes`.
inline std::string rankingText(const std::vector<ident::CandidateResult>& ranking, bool withTimes) {
    std::ostringstream s;
    for (const auto& c : ranking) {
        s << " " << c.effect << (c.joint.empty() ? "" : "@" + c.joint) << "=" << c.score
          << (c.significant ? "*" : "");
        if (withTimes)
            s << " (" << std::lround(c.wall_s) << " s)";
    }
    return s.str();
}

/// The truth's free parameters and the joints of its one-joint effects, for the log.
inline std::string hiddenText(const sim::SimModel& truth) {
    std::ostringstream hidden;
    for (const auto& name : sim::freeParameterNames(truth))
        hidden << " " << name << "=" << sim::getParameter(truth, name);
    for (const sim::Effect* e : sim::effectRegistry())
        if (e->description().joints == sim::JointSelector::One &&
            sim::effectEnabled(truth, e->name()))
            hidden << " on " << sim::jointName(sim::effectJoint(truth, e->name()));
    return hidden.str();
}

} // namespace gs::test
