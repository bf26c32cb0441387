#include "sim/model.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "common/json_util.h"
#include "common/resources.h"
#include "sim/parameters.h"

#include <cstdio>
#include <filesystem>

namespace gs::sim {

namespace {
constexpr const char* kFormat = "gaitstudio-model";
const char* kJointNames[3] = {"coxa", "femur", "tibia"};

std::string suffix(const std::string& parameter) {
    return parameter.substr(parameter.find('.') + 1);
}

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

    robot::RobotDescription robot;
    if (!root.has("robot")) {
        robot = robot::loadDefaultRobot();
    } else if (doc.at("robot").is_object()) {
        robot = robot::parseRobot(doc.at("robot").dump(), sourceName + " (robot)");
    } else {
        const std::string ref = root.string("robot");
        if (ref == "ragno-v1") {
            robot = robot::loadDefaultRobot();
        } else {
            std::filesystem::path p(ref);
            if (p.is_relative())
                p = std::filesystem::path(sourceName).parent_path() / p;
            robot = robot::loadRobot(p.string());
        }
    }
    SimModel m = modelForRobot(robot);
    m.sourceFile = sourceName;
    m.name = root.string("name", "model");

    if (root.has("base")) {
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

    if (root.has("effects")) {
        JsonReader effects = root.at("effects");
        if (!doc.at("effects").is_object())
            effects.fail("", "expected an object of effects");
        for (auto it = doc.at("effects").begin(); it != doc.at("effects").end(); ++it) {
            const EffectInfo* info = findEffect(it.key());
            if (!info)
                effects.fail(it.key(), "unknown effect (known: backlash, latency, joint_friction, "
                                       "deadband, soft_floor, foot_friction, payload, weak_servo, "
                                       "sensor_offset)");
            JsonReader e = effects.at(it.key());
            setEffectEnabled(m, info->name, e.boolean("enabled", true));
            for (const auto& param : info->parameters) {
                const std::string key = suffix(param);
                if (!e.has(key))
                    continue;
                const double v = e.number(key);
                const ParameterInfo& pi = parameterInfo(param);
                if (v < pi.min || v > pi.max)
                    e.fail(key,
                           "outside the physical range " + std::to_string(pi.min) + " .. " +
                               std::to_string(pi.max) + " " + pi.unit,
                           std::to_string(v));
                setParameter(m, param, v);
            }
            auto readJoint = [&](const std::string& key) {
                const std::string name = e.string(key);
                auto idx = parseJointName(name);
                if (!idx)
                    e.fail(key, "unknown joint (expected e.g. leg2_femur)", "\"" + name + "\"");
                return *idx;
            };
            if (info->name == "weak_servo" && e.has("joint"))
                m.effects.weakServo.joint = readJoint("joint");
            if (info->name == "sensor_offset" && e.has("joint"))
                m.effects.sensorOffset.joint = readJoint("joint");
            if (info->name == "backlash" && e.has("joints")) {
                JsonReader joints = e.at("joints");
                for (size_t i = 0; i < joints.size(); ++i) {
                    const std::string name = joints.at(i).asString();
                    auto idx = parseJointName(name);
                    if (!idx)
                        joints.at(i).fail("", "unknown joint (expected e.g. leg2_femur)",
                                          "\"" + name + "\"");
                    m.effects.backlash.joints.push_back(*idx);
                }
            }
        }
    }

    if (root.has("solver")) {
        JsonReader s = root.at("solver");
        const std::string stepper = s.string("stepper", "exact");
        if (stepper == "exact")
            m.solver.stepper = Stepper::Exact;
        else if (stepper == "quick")
            m.solver.stepper = Stepper::Quick;
        else
            s.fail("stepper", "must be \"exact\" (dWorldStep) or \"quick\" (dWorldQuickStep)",
                   "\"" + stepper + "\"");
        m.solver.quickIterations = s.integer("quick_iterations", m.solver.quickIterations);
        if (m.solver.quickIterations < 1)
            s.fail("quick_iterations", "must be at least 1");
        m.solver.step_s = s.number("step_s", 0.0);
        if (m.solver.step_s < 0 || m.solver.step_s > 0.01)
            s.fail("step_s", "must be between 0 (robot default) and 0.01 s",
                   std::to_string(m.solver.step_s));
        m.solver.erp = s.number("erp", m.solver.erp);
        m.solver.cfm = s.number("cfm", m.solver.cfm);
        if (!(m.solver.erp > 0 && m.solver.erp <= 1))
            s.fail("erp", "must be in (0, 1]", std::to_string(m.solver.erp));
        if (!(m.solver.cfm >= 0))
            s.fail("cfm", "must not be negative", std::to_string(m.solver.cfm));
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
    for (const auto& info : allEffects()) {
        Json e = {{"enabled", effectEnabled(m, info.name)}};
        for (const auto& param : info.parameters)
            e[suffix(param)] = getParameter(m, param);
        if (info.name == "weak_servo")
            e["joint"] = jointName(m.effects.weakServo.joint);
        if (info.name == "sensor_offset")
            e["joint"] = jointName(m.effects.sensorOffset.joint);
        if (info.name == "backlash" && !m.effects.backlash.joints.empty()) {
            Json joints = Json::array();
            for (int j : m.effects.backlash.joints)
                joints.push_back(jointName(j));
            e["joints"] = joints;
        }
        effects[info.name] = e;
    }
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
