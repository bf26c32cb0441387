#include "sim/bench_model.h"

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/json_util.h"
#include "common/resources.h"
#include "sim/json_bounded.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

namespace gs::sim {

namespace {

constexpr const char* kFormat = "gaitstudio-bench-robot";

void rejectUnknownKeys(const JsonReader& r, const std::set<std::string>& known) {
    if (!r.node().is_object())
        r.fail("", "expected an object", jsonValueText(r.node()));
    for (const auto& [key, value] : r.node().items())
        if (!known.count(key))
            r.fail(key, "unknown key");
}

} // namespace

PendulumLoad pendulumLoad(const BenchModel& model, double mass_kg, double length_m) {
    const BenchRobot& r = model.robot;
    const BenchArm* arm = nullptr;
    for (const auto& a : r.arms)
        if (std::abs(a.length_m - length_m) <= 0.001)
            arm = &a;
    if (!arm) {
        std::string have;
        for (const auto& a : r.arms)
            have += (have.empty() ? "" : ", ") + jsonValueText(a.length_m);
        throwInputError(model.sourceFile, "pendulum.arms",
                        "no arm of this length (the bench has " + (have.empty() ? "none" : have) +
                            " m)",
                        jsonValueText(length_m));
    }
    if (!(mass_kg > 0))
        throwInputError(model.sourceFile, "", "the point mass must be positive",
                        jsonValueText(mass_kg));
    PendulumLoad p;
    const double l = arm->length_m;
    p.mass_kg = mass_kg + arm->mass_kg;
    const double moment = mass_kg * l + arm->mass_kg * l / 2; // kg m
    p.com_m = moment / p.mass_kg;
    p.inertia_kgm2 = mass_kg * (l * l + 0.5 * r.massRadius_m * r.massRadius_m) +
                     arm->mass_kg * l * l / 3 + r.outputInertia_kgm2;
    p.gravityMoment_nm = r.gravity_m_s2 * moment;
    return p;
}

namespace {

void readPendulum(const JsonReader& root, BenchModel& m) {
    const JsonReader pend = root.at("pendulum");
    rejectUnknownKeys(pend, {"arms", "mass_radius_m", "output_inertia_kgm2", "gravity_m_s2"});
    const JsonReader arms = pend.at("arms");
    for (size_t i = 0; i < arms.size(); ++i) {
        const JsonReader a = arms.at(i);
        rejectUnknownKeys(a, {"length_m", "mass_kg"});
        m.robot.arms.push_back({a.positiveNumber("length_m"), a.number("mass_kg")});
        if (m.robot.arms.back().mass_kg < 0)
            a.fail("mass_kg", "must be zero or positive", jsonValueText(a.node().at("mass_kg")));
    }
    if (m.robot.arms.empty())
        arms.fail("", "the bench needs at least one arm");
    m.robot.massRadius_m = boundedNumber(pend, "mass_radius_m", 0.0, 0.0, 1.0, "m");
    m.robot.outputInertia_kgm2 =
        boundedNumber(pend, "output_inertia_kgm2", 0.0, 0.0, 1.0, "kg m^2");
    m.robot.gravity_m_s2 = boundedNumber(pend, "gravity_m_s2", 9.80665, 0.0, 20.0, "m/s^2");
}

void readServo(const JsonReader& root, BenchModel& m) {
    const JsonReader servo = root.at("servo");
    std::set<std::string> servoKeys = {
        "model",        "supply",     "q_offset_rad",    "command_delay_s", "goal_rate_limit_rad_s",
        "deadband_rad", "gain_per_s", "omega_max_rad_s", "torque_limit_nm"};
    for (const auto& s : servo::dcMotorParameterSpecs())
        servoKeys.insert(s.name);
    rejectUnknownKeys(servo, servoKeys);
    const std::string kind = servo.string("model");
    if (kind == "dc_motor")
        m.servoLaw = BenchServo::DcMotor;
    else if (kind == "velocity")
        m.servoLaw = BenchServo::Velocity;
    else
        servo.fail("model", "must be \"dc_motor\" or \"velocity\" (the paper's eq. 1)",
                   "\"" + kind + "\"");
    m.velocityServo.gain_per_s = boundedNumber(servo, "gain_per_s", 8.0, 0.1, 200.0, "1/s");
    m.velocityServo.omegaMax_rad_s =
        boundedNumber(servo, "omega_max_rad_s", 4.0, 0.1, 50.0, "rad/s");
    m.velocityServo.torqueLimit_nm =
        boundedNumber(servo, "torque_limit_nm", 0.9, 0.01, 20.0, "N m");
    for (const auto& s : servo::dcMotorParameterSpecs())
        servo::dcMotorParameter(m.motor, s.name) =
            boundedNumber(servo, s.name, s.defaultValue, s.min, s.max, s.unit);
    const std::string supply = servo.string("supply", "nominal");
    if (supply == "nominal")
        m.supply = BenchSupply::Nominal;
    else if (supply == "measured")
        m.supply = BenchSupply::Measured;
    else
        servo.fail("supply", "must be \"nominal\" or \"measured\"", "\"" + supply + "\"");
    m.qOffset_rad = boundedNumber(servo, "q_offset_rad", 0.0, -0.5, 0.5, "rad");
    m.commandDelay_s = boundedNumber(servo, "command_delay_s", 0.0, 0.0, 0.1, "s");
    m.goalRateLimit_rad_s = boundedNumber(servo, "goal_rate_limit_rad_s", 0.0, 0.0, 100.0, "rad/s");
    m.deadband_rad = boundedNumber(servo, "deadband_rad", 0.0, 0.0, 0.2, "rad");
}

} // namespace

BenchModel parseBenchModel(const std::string& text, const std::string& source) {
    const Json doc = parseJsonText(text, source);
    const JsonReader root(doc, source);
    if (!doc.is_object())
        root.fail("", "expected an object", jsonValueText(doc));
    const std::string format = root.string("format");
    if (format != kFormat)
        root.fail("format", std::string("not a bench robot file (expected \"") + kFormat + "\")",
                  "\"" + format + "\"");
    if (root.integer("version") != 1)
        root.fail("version", "unsupported version (this build reads version 1)",
                  jsonValueText(doc.at("version")));
    rejectUnknownKeys(root, {"format", "version", "id", "name", "pendulum", "servo", "friction",
                             "effects", "sim", "description"});
    BenchModel m;
    m.sourceFile = source;
    m.robot.id = root.string("id");
    m.robot.name = root.string("name", m.robot.id);
    m.name = m.robot.name;

    readPendulum(root, m);
    readServo(root, m);
    readBenchEffects(root, m);
    if (root.has("sim")) {
        const JsonReader sim = root.at("sim");
        rejectUnknownKeys(sim, {"substeps"});
        m.robot.substeps = sim.integer("substeps", 1);
        if (m.robot.substeps < 1 || m.robot.substeps > 100)
            sim.fail("substeps", "must be in 1..100", jsonValueText(sim.node().at("substeps")));
    }
    return m;
}

BenchModel loadBenchModel(const std::string& path) {
    return parseBenchModel(readWholeFile(path), path);
}

std::string benchModelToJson(const BenchModel& m) {
    nlohmann::ordered_json doc;
    doc["format"] = kFormat;
    doc["version"] = 1;
    doc["id"] = m.robot.id;
    doc["name"] = m.robot.name;
    nlohmann::ordered_json arms = nlohmann::ordered_json::array();
    for (const auto& a : m.robot.arms)
        arms.push_back({{"length_m", a.length_m}, {"mass_kg", a.mass_kg}});
    doc["pendulum"] = {{"arms", arms},
                       {"mass_radius_m", m.robot.massRadius_m},
                       {"output_inertia_kgm2", m.robot.outputInertia_kgm2},
                       {"gravity_m_s2", m.robot.gravity_m_s2}};
    nlohmann::ordered_json servo;
    servo["model"] = m.servoLaw == BenchServo::DcMotor ? "dc_motor" : "velocity";
    if (m.servoLaw == BenchServo::Velocity) {
        servo["gain_per_s"] = m.velocityServo.gain_per_s;
        servo["omega_max_rad_s"] = m.velocityServo.omegaMax_rad_s;
        servo["torque_limit_nm"] = m.velocityServo.torqueLimit_nm;
    }
    BenchModel copy = m;
    for (const auto& s : servo::dcMotorParameterSpecs())
        servo[s.name] = servo::dcMotorParameter(copy.motor, s.name);
    servo["supply"] = m.supply == BenchSupply::Nominal ? "nominal" : "measured";
    servo["q_offset_rad"] = m.qOffset_rad;
    servo["command_delay_s"] = m.commandDelay_s;
    servo["goal_rate_limit_rad_s"] = m.goalRateLimit_rad_s;
    if (m.deadband_rad > 0)
        servo["deadband_rad"] = m.deadband_rad;
    doc["servo"] = servo;
    nlohmann::ordered_json effects = nlohmann::ordered_json::object();
    for (const Effect* e : enabledBenchEffects(m))
        effects[e->name()] =
            nlohmann::ordered_json::parse(e->toJson(benchEffectSettings(copy, e->name())).dump());
    doc["effects"] = effects;
    doc["sim"] = {{"substeps", m.robot.substeps}};
    return doc.dump(2) + "\n";
}

BenchModel loadDefaultBenchModel() {
    return loadBenchModel(resourcePath("robots/sts3215-bench.json"));
}

} // namespace gs::sim
