#include "sim/model.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "common/json_util.h"
#include "common/resources.h"
#include "sim/effects/registry.h"
#include "sim/model_servo.h"
#include "sim/parameters.h"

#include <cstdio>
#include <filesystem>

namespace gs::sim {

namespace {
constexpr const char* kFormat = "gaitstudio-model";
const char* kJointNames[3] = {"coxa", "femur", "tibia"};

uint64_t fnv1a(const std::string& s) {
    uint64_t h = 1469598103934665603ULL;
    for (unsigned char c : s) {
        h ^= c;
        h *= 1099511628211ULL;
    }
    return h;
}
} // namespace

std::string jointName(int index) {
    return "leg" + std::to_string(index / 3 + 1) + "_" + kJointNames[index % 3];
}

std::optional<int> parseJointName(const std::string& name) {
    for (int i = 0; i < robot::kJoints; ++i)
        if (jointName(i) == name)
            return i;
    return std::nullopt;
}

std::string engineName(Engine engine) {
    return engine == Engine::Mujoco ? "mujoco" : "ode";
}

Engine parseEngine(const std::string& name, const std::string& where) {
    if (name == "ode")
        return Engine::Ode;
    if (name == "mujoco")
        return Engine::Mujoco;
    throwInputError("", where, "must be \"ode\" or \"mujoco\"", "\"" + name + "\"");
}

SimModel modelForRobot(const robot::RobotDescription& robot) {
    SimModel m;
    m.robot = robot;
    m.base.trunkMass_kg = robot.trunkMass_kg;
    m.base.coxaMass_kg = robot.coxa.mass_kg;
    m.base.femurMass_kg = robot.femur.mass_kg;
    m.base.tibiaMass_kg = robot.tibia.mass_kg;
    m.base.servoGain_per_s = robot.servo.gain_per_s;
    m.base.omegaMax_rad_s = robot.servo.omega_max_rad_s;
    return m;
}

SimModel defaultModel() {
    return modelForRobot(robot::loadDefaultRobot());
}

namespace {

robot::RobotDescription readRobot(const Json& doc, const JsonReader& root,
                                  const std::string& sourceName) {
    if (!root.has("robot"))
        return robot::loadDefaultRobot();
    if (doc.at("robot").is_object())
        return robot::parseRobot(doc.at("robot").dump(), sourceName + " (robot)");
    const std::string ref = root.string("robot");
    if (ref == "ragno-v1")
        return robot::loadDefaultRobot();
    std::filesystem::path p(ref);
    if (p.is_relative())
        p = std::filesystem::path(sourceName).parent_path() / p;
    return robot::loadRobot(p.string());
}

void readBase(const Json& doc, const JsonReader& root, SimModel& m) {
    if (!root.has("base"))
        return;
    JsonReader base = root.at("base");
    for (const auto& name : baseParameterNames())
        if (base.has(name)) {
            const double v = base.number(name);
            const ParameterInfo& info = parameterInfo(name);
            if (!(v > 0))
                base.fail(name, "must be positive (" + info.unit + ")", std::to_string(v));
            setParameter(m, name, v);
        }
    for (auto it = doc.at("base").begin(); it != doc.at("base").end(); ++it) {
        bool known = false;
        for (const auto& name : baseParameterNames())
            known = known || name == it.key();
        if (!known)
            base.fail(it.key(), "unknown base parameter (expected trunk_mass, coxa_mass, "
                                "femur_mass, tibia_mass, k, omega_max)");
    }
}

// A servo friction effect (bench-identified) acts on the robot's DC servos only.
void requireServoFriction(const JsonReader& effects, const std::string& name, const SimModel& m) {
    if (!m.servos.dcMotor)
        effects.fail(name, "a friction effect of a DC-motor servo: give the model a "
                           "\"servo\": {\"model\": \"dc_motor\"} (or use joint_friction)");
    if (!robotServoFrictionEffect(name))
        effects.fail(name, "depends on the joint's load torque, which the robot's simulator does "
                           "not know before a step; the robot's DC servos carry the speed-only "
                           "terms (docs/model-format.md)");
}

void readEffects(const Json& doc, const JsonReader& root, SimModel& m) {
    if (!root.has("effects"))
        return;
    JsonReader effects = root.at("effects");
    if (!doc.at("effects").is_object())
        effects.fail("", "expected an object of effects");
    for (auto it = doc.at("effects").begin(); it != doc.at("effects").end(); ++it) {
        const int index = effectIndex(it.key());
        if (index < 0)
            effects.fail(it.key(), "unknown effect (known: " + effectNameList() + ")");
        const Effect& effect = *effectRegistry()[static_cast<size_t>(index)];
        effect.readJson(effects.at(it.key()), m.effects[static_cast<size_t>(index)]);
        if (effect.description().diagnosis.setups == Setups::Bench &&
            m.effects[static_cast<size_t>(index)].enabled)
            requireServoFriction(effects, it.key(), m);
    }
}

void readSolver(const JsonReader& root, SolverSettings& solver) {
    if (!root.has("solver"))
        return;
    JsonReader s = root.at("solver");
    const std::string stepper = s.string("stepper", "exact");
    if (stepper == "exact")
        solver.stepper = Stepper::Exact;
    else if (stepper == "quick")
        solver.stepper = Stepper::Quick;
    else
        s.fail("stepper", "must be \"exact\" (dWorldStep) or \"quick\" (dWorldQuickStep)",
               "\"" + stepper + "\"");
    solver.quickIterations = s.integer("quick_iterations", solver.quickIterations);
    if (solver.quickIterations < 1)
        s.fail("quick_iterations", "must be at least 1");
    solver.step_s = s.number("step_s", 0.0);
    if (solver.step_s < 0 || solver.step_s > 0.01)
        s.fail("step_s", "must be between 0 (robot default) and 0.01 s",
               std::to_string(solver.step_s));
    solver.erp = s.number("erp", solver.erp);
    solver.cfm = s.number("cfm", solver.cfm);
    if (!(solver.erp > 0 && solver.erp <= 1))
        s.fail("erp", "must be in (0, 1]", std::to_string(solver.erp));
    if (!(solver.cfm >= 0))
        s.fail("cfm", "must not be negative", std::to_string(solver.cfm));
}

} // namespace

SimModel parseModel(const std::string& jsonText, const std::string& sourceName) {
    const Json doc = parseJsonText(jsonText, sourceName);
    JsonReader root(doc, sourceName);
    if (!doc.is_object())
        root.fail("", "a model file must be a JSON object");
    if (root.string("format") != kFormat)
        root.fail("format", std::string("expected \"") + kFormat + "\"",
                  jsonValueText(doc.at("format")));
    if (root.integer("version") != 1)
        root.fail("version", "unsupported version (this build reads version 1)",
                  jsonValueText(doc.at("version")));
    SimModel m = modelForRobot(readRobot(doc, root, sourceName));
    m.sourceFile = sourceName;
    m.name = root.string("name", "model");
    readBase(doc, root, m);
    readJointServos(root, m);
    readEffects(doc, root, m);
    readSolver(root, m.solver);
    if (root.has("engine")) {
        const std::string engine = root.string("engine");
        if (engine != "ode" && engine != "mujoco")
            root.fail("engine", "must be \"ode\" or \"mujoco\"", "\"" + engine + "\"");
        m.engine = parseEngine(engine, "engine");
    }
    return m;
}

SimModel loadModel(const std::string& path) {
    return parseModel(readWholeFile(path), path);
}

std::string modelToJson(const SimModel& m) {
    Json base = Json::object();
    for (const auto& name : baseParameterNames())
        base[name] = getParameter(m, name);
    Json effects = Json::object();
    const auto& registry = effectRegistry();
    for (size_t i = 0; i < registry.size(); ++i)
        if (m.effects[i].enabled || registry[i]->description().writtenWhenOff)
            effects[registry[i]->name()] = registry[i]->toJson(m.effects[i]);
    Json doc = {
        {"format", kFormat},
        {"version", 1},
        {"name", m.name},
        {"robot", Json::parse(robot::robotToJson(m.robot))},
        {"base", base},
        {"effects", effects},
        {"solver",
         {{"stepper", m.solver.stepper == Stepper::Exact ? "exact" : "quick"},
          {"quick_iterations", m.solver.quickIterations},
          {"step_s", m.solver.step_s},
          {"erp", m.solver.erp},
          {"cfm", m.solver.cfm}}},
    };
    if (Json servo = jointServosToJson(m); !servo.is_null())
        doc["servo"] = servo;
    if (m.engine != Engine::Ode) // models of the ODE engine keep their text and modelKey()
        doc["engine"] = engineName(m.engine);
    return doc.dump(2) + "\n";
}

void saveModel(const SimModel& model, const std::string& path) {
    writeFileAtomically(path, modelToJson(model));
}

std::string modelKey(const SimModel& m) {
    SimModel copy = m;
    copy.name.clear();
    copy.sourceFile.clear();
    copy.robot.sourceFile.clear();
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx",
                  static_cast<unsigned long long>(fnv1a(modelToJson(copy))));
    return buf;
}

} // namespace gs::sim
