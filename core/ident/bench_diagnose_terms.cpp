#include "ident/bench_diagnose_terms.h"

#include "sim/effects/registry.h"
#include "sim/effects/servo_friction.h"

#include <algorithm>
#include <memory>

namespace gs::ident::bench {

namespace {

constexpr const char* kMotor = "dc_motor";
constexpr const char* kLatency = "command_delay";
constexpr const char* kGoalRate = "goal_rate_limit";
constexpr const char* kDeadband = "servo_deadband";
constexpr const char* kOffset = "angle_offset";

bool needsStribeck(const sim::Effect* e) {
    return e == &sim::loadStribeckEffect() || e == &sim::quadraticLoadEffect();
}

/// A gear effect (backlash) acts between the DC motor's side and the load: not beside the
/// velocity servo.
bool needsMotor(const sim::Effect* e) {
    if (!e)
        return false;
    const std::unique_ptr<sim::EffectRuntime> r = e->instantiateBench(e->defaults());
    return r && (r->hooks() & sim::EffectRuntime::OnGear);
}

} // namespace

const std::vector<Term>& allTerms() {
    static const std::vector<Term> terms = [] {
        std::vector<Term> t = {{kMotor,
                                "the servo is a DC motor behind a P-controller (duty, supply, "
                                "back-EMF, armature), not the paper's velocity servo",
                                nullptr}};
        for (const sim::Effect* e : sim::benchEffects())
            t.push_back({e->name(), e->description().physics, e});
        t.push_back(
            {kLatency,
             "latency: the servo acts on each goal a fixed time after it was recorded (the bus "
             "samples at 100 Hz)",
             nullptr});
        t.push_back({kGoalRate,
                     "the firmware moves its internal goal towards the commanded one at a "
                     "limited speed",
                     nullptr});
        t.push_back(
            {kDeadband, "dead band: the servo does not drive small position errors", nullptr});
        t.push_back(
            {kOffset, "sensor offset: the encoder's zero is not the hanging-down angle", nullptr});
        return t;
    }();
    return terms;
}

const Term* findTerm(const std::string& name) {
    for (const Term& t : allTerms())
        if (t.name == name)
            return &t;
    return nullptr;
}

std::set<std::string> presentTerms(const sim::BenchModel& m) {
    std::set<std::string> out;
    if (m.servoLaw == sim::BenchServo::DcMotor)
        out.insert(kMotor);
    for (const sim::Effect* e : sim::enabledBenchEffects(m))
        out.insert(e->name());
    if (m.commandDelay_s > 0)
        out.insert(kLatency);
    if (m.goalRateLimit_rad_s > 0)
        out.insert(kGoalRate);
    if (m.deadband_rad > 0)
        out.insert(kDeadband);
    if (m.qOffset_rad != 0)
        out.insert(kOffset);
    return out;
}

bool addable(const Term& t, const std::set<std::string>& present) {
    if (present.count(t.name) || (needsMotor(t.effect) && !present.count(kMotor)))
        return false;
    return !needsStribeck(t.effect) || present.count(sim::stribeckEffect().name());
}

void addTerm(const Term& t, sim::BenchModel& m) {
    if (t.effect) {
        sim::EffectSettings& s = sim::benchEffectSettings(m, t.name);
        s = t.effect->defaults();
        s.enabled = true;
        const sim::StartGrid grid = t.effect->startGrid(false);
        for (size_t i = 0; !grid.empty() && i < grid.front().size(); ++i)
            s.values[i] = grid.front()[i];
    } else if (t.name == kMotor) {
        m.servoLaw = sim::BenchServo::DcMotor;
        m.motor = sim::servo::DcMotorParams{};
    } else if (t.name == kLatency) {
        m.commandDelay_s = 0.01;
    } else if (t.name == kGoalRate) {
        m.goalRateLimit_rad_s = 5.215; // the STS3215's documented 3400 steps/s
    } else if (t.name == kDeadband) {
        m.deadband_rad = 0.003;
    } else if (t.name == kOffset) {
        m.qOffset_rad = -0.005;
    }
}

std::vector<std::string> servoLawParameters(const sim::BenchModel& m) {
    if (m.servoLaw == sim::BenchServo::Velocity)
        return {"gain_per_s", "omega_max_rad_s", "torque_limit_nm"};
    return {"kt", "R", "armature"};
}

std::vector<std::string> termParameters(const Term& t) {
    if (t.effect) {
        std::vector<std::string> out;
        for (const auto& p : t.effect->description().parameters)
            out.push_back(t.name + "." + p.key);
        return out;
    }
    if (t.name == kLatency)
        return {"command_delay_s"};
    if (t.name == kGoalRate)
        return {"goal_rate_limit_rad_s"};
    if (t.name == kDeadband)
        return {"deadband_rad"};
    if (t.name == kOffset)
        return {"q_offset_rad"};
    return {};
}

} // namespace gs::ident::bench
