// Robot description files (docs/robot-format.md).
#include "common/atomic_file.h"
#include "common/error.h"
#include "common/json_util.h"
#include "common/resources.h"
#include "robot/robot.h"

#include <cmath>

namespace gs::robot {

namespace {

constexpr const char* kFormat = "gaitstudio-robot";
constexpr int kVersion = 1;

Eigen::Vector3d readVector3(const JsonReader& parent, const std::string& key) {
    JsonReader v = parent.at(key);
    if (v.size() != 3)
        v.fail("", "expected 3 numbers [x, y, z]", jsonValueText(v.node()));
    return {v.at(0).asNumber(), v.at(1).asNumber(), v.at(2).asNumber()};
}

LinkSpec readLink(const JsonReader& links, const std::string& name) {
    JsonReader l = links.at(name);
    return {l.number("length_m"), l.number("mass_kg")};
}

JointRange readRange(const JsonReader& limits, const std::string& name) {
    JsonReader r = limits.at(name);
    if (r.size() != 2)
        r.fail("", "expected [min, max] in degrees", jsonValueText(r.node()));
    return {r.at(0).asNumber(), r.at(1).asNumber()};
}

} // namespace

RobotDescription parseRobot(const std::string& jsonText, const std::string& sourceName) {
    const Json doc = parseJsonText(jsonText, sourceName);
    JsonReader root(doc, sourceName);
    if (!doc.is_object())
        root.fail("", "a robot description must be a JSON object");
    if (root.string("format") != kFormat)
        root.fail("format", std::string("expected \"") + kFormat + "\"",
                  jsonValueText(doc.at("format")));
    if (root.integer("version") != kVersion)
        root.fail("version", "unsupported version (this build reads version 1)",
                  jsonValueText(doc.at("version")));

    RobotDescription r;
    r.sourceFile = sourceName;
    r.id = root.string("id");
    r.name = root.string("name", r.id);

    JsonReader trunk = root.at("trunk");
    r.trunkSize_m = readVector3(trunk, "size_m");
    r.trunkMass_kg = trunk.number("mass_kg");

    JsonReader legs = root.at("legs");
    if (legs.size() != kLegs)
        legs.fail("", "a hexapod needs exactly 6 legs", std::to_string(legs.size()));
    for (int i = 0; i < kLegs; ++i) {
        JsonReader leg = legs.at(static_cast<size_t>(i));
        r.legs[i].name = leg.string("name", "leg" + std::to_string(i + 1));
        r.legs[i].hip_m = readVector3(leg, "hip_m");
        const std::string side = leg.string("side");
        if (side == "right")
            r.legs[i].side = 1;
        else if (side == "left")
            r.legs[i].side = -1;
        else
            leg.fail("side", "must be \"right\" or \"left\"", "\"" + side + "\"");
    }

    JsonReader links = root.at("links");
    r.linkSection_m = links.number("section_m");
    r.coxa = readLink(links, "coxa");
    r.femur = readLink(links, "femur");
    r.tibia = readLink(links, "tibia");

    JsonReader neutral = root.at("neutral_deg");
    if (neutral.size() != 3)
        neutral.fail("", "expected [coxa, femur, tibia]", jsonValueText(neutral.node()));
    for (int j = 0; j < 3; ++j)
        r.neutral_deg[j] = neutral.at(static_cast<size_t>(j)).asNumber();

    JsonReader limits = root.at("joint_limits_deg");
    r.range_deg = {readRange(limits, "coxa"), readRange(limits, "femur"),
                   readRange(limits, "tibia")};

    JsonReader servo = root.at("servo");
    r.servo.gain_per_s = servo.number("gain_per_s");
    r.servo.omega_max_rad_s = servo.number("omega_max_rad_s");
    r.servo.torque_limit_nm = servo.number("torque_limit_nm");

    r.controlPeriod_s = root.number("control_period_s");
    r.simStep_s = root.number("sim_step_s");
    r.floorMu = root.at("floor").number("mu");
    r.standHeight_m = root.number("stand_height_m");
    JsonReader states = root.at("leg_states");
    r.stepLength_m = states.number("step_length_m");
    r.liftHeight_m = states.number("lift_m");

    validateRobot(r);
    return r;
}

RobotDescription loadRobot(const std::string& path) {
    return parseRobot(readWholeFile(path), path);
}

RobotDescription loadDefaultRobot() {
    return loadRobot(resourcePath("robots/ragno-v1.json"));
}

std::string robotToJson(const RobotDescription& r) {
    Json legs = Json::array();
    for (const auto& leg : r.legs)
        legs.push_back({{"name", leg.name},
                        {"side", leg.side > 0 ? "right" : "left"},
                        {"hip_m", {leg.hip_m.x(), leg.hip_m.y(), leg.hip_m.z()}}});
    auto range = [](const JointRange& jr) { return Json::array({jr.min_deg, jr.max_deg}); };
    Json doc = {
        {"format", kFormat},
        {"version", kVersion},
        {"id", r.id},
        {"name", r.name},
        {"trunk",
         {{"size_m", {r.trunkSize_m.x(), r.trunkSize_m.y(), r.trunkSize_m.z()}},
          {"mass_kg", r.trunkMass_kg}}},
        {"legs", legs},
        {"links",
         {{"section_m", r.linkSection_m},
          {"coxa", {{"length_m", r.coxa.length_m}, {"mass_kg", r.coxa.mass_kg}}},
          {"femur", {{"length_m", r.femur.length_m}, {"mass_kg", r.femur.mass_kg}}},
          {"tibia", {{"length_m", r.tibia.length_m}, {"mass_kg", r.tibia.mass_kg}}}}},
        {"neutral_deg", {r.neutral_deg[0], r.neutral_deg[1], r.neutral_deg[2]}},
        {"joint_limits_deg",
         {{"coxa", range(r.range_deg[0])},
          {"femur", range(r.range_deg[1])},
          {"tibia", range(r.range_deg[2])}}},
        {"servo",
         {{"gain_per_s", r.servo.gain_per_s},
          {"omega_max_rad_s", r.servo.omega_max_rad_s},
          {"torque_limit_nm", r.servo.torque_limit_nm}}},
        {"control_period_s", r.controlPeriod_s},
        {"sim_step_s", r.simStep_s},
        {"floor", {{"mu", r.floorMu}}},
        {"stand_height_m", r.standHeight_m},
        {"leg_states", {{"step_length_m", r.stepLength_m}, {"lift_m", r.liftHeight_m}}},
    };
    return doc.dump(2) + "\n";
}

} // namespace gs::robot
