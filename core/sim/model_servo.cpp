#include "sim/model_servo.h"
#include "sim/effects/registry.h"
#include "sim/effects/servo_friction.h"
#include "sim/json_bounded.h"

#include <algorithm>
#include <set>

namespace gs::sim {

bool JointServos::isDc(int joint) const {
    return dcMotor &&
           (joints.empty() || std::find(joints.begin(), joints.end(), joint) != joints.end());
}

bool robotServoFrictionEffect(const std::string& effect) {
    const Effect* e = effectNamed(effect);
    return e && e->description().diagnosis.setups == Setups::Bench && !servoFrictionUsesLoad(*e);
}

namespace {

constexpr const char* kServoKeys[] = {"supply_v", "kp", "scale_to_torque_nm"};

std::vector<int> readJoints(const JsonReader& servo) {
    std::vector<int> joints;
    if (!servo.has("joints"))
        return joints;
    const JsonReader list = servo.at("joints");
    for (size_t i = 0; i < list.size(); ++i) {
        const std::string name = list.at(i).asString();
        const auto joint = parseJointName(name);
        if (!joint)
            list.at(i).fail("", "not a joint (leg1_coxa .. leg6_tibia)", "\"" + name + "\"");
        if (std::find(joints.begin(), joints.end(), *joint) == joints.end())
            joints.push_back(*joint);
    }
    if (joints.empty())
        list.fail("", "name at least one joint, or leave `joints` out for all 18");
    std::sort(joints.begin(), joints.end());
    return joints;
}

void rejectUnknownKeys(const JsonReader& servo, bool dc) {
    std::set<std::string> dcKeys(std::begin(kServoKeys), std::end(kServoKeys));
    dcKeys.insert("joints");
    for (const auto& s : servo::dcMotorParameterSpecs())
        dcKeys.insert(s.name);
    for (const auto& [key, value] : servo.node().items()) {
        if (key == "model")
            continue;
        if (!dcKeys.count(key))
            servo.fail(key, "unknown servo key");
        if (!dc)
            servo.fail(key, "a key of the DC-motor servo: give \"model\": \"dc_motor\"");
    }
}

} // namespace

void readJointServos(const JsonReader& root, SimModel& m) {
    if (!root.has("servo"))
        return;
    const JsonReader servo = root.at("servo");
    if (!servo.node().is_object())
        servo.fail("", "expected an object", jsonValueText(servo.node()));
    const std::string kind = servo.string("model");
    if (kind != "dc_motor" && kind != "velocity")
        servo.fail("model", "must be \"velocity\" (the paper's eq. 1) or \"dc_motor\"",
                   "\"" + kind + "\"");
    const bool dc = kind == "dc_motor";
    rejectUnknownKeys(servo, dc);
    m.servos = JointServos{};
    if (!dc)
        return;
    m.servos.dcMotor = true;
    m.servos.joints = readJoints(servo);
    servo::DcJointServo& s = m.servos.dc;
    for (const auto& spec : servo::dcMotorParameterSpecs())
        servo::dcMotorParameter(s.motor, spec.name) =
            boundedNumber(servo, spec.name, spec.defaultValue, spec.min, spec.max, spec.unit);
    s.supply_v = boundedNumber(servo, "supply_v", s.supply_v, 0.5, 60.0, "V");
    s.kp = boundedNumber(servo, "kp", s.kp, 1.0, 254.0, "(register value)");
    s.scaleToTorque_nm = boundedNumber(servo, "scale_to_torque_nm", 0.0, 0.0, 20.0, "N m");
    if (servo.has("scale_to_torque_nm") && !(s.scaleToTorque_nm > 0))
        servo.fail("scale_to_torque_nm", "must be positive (leave it out for the servo as given)",
                   jsonValueText(servo.node().at("scale_to_torque_nm")));
}

Json jointServosToJson(const SimModel& m) {
    if (!m.servos.dcMotor)
        return nullptr;
    Json out = {{"model", "dc_motor"}};
    if (!m.servos.joints.empty()) {
        Json joints = Json::array();
        for (int j : m.servos.joints)
            joints.push_back(jointName(j));
        out["joints"] = joints;
    }
    servo::DcMotorParams motor = m.servos.dc.motor;
    for (const auto& spec : servo::dcMotorParameterSpecs())
        out[spec.name] = servo::dcMotorParameter(motor, spec.name);
    out["supply_v"] = m.servos.dc.supply_v;
    out["kp"] = m.servos.dc.kp;
    if (m.servos.dc.scaleToTorque_nm > 0)
        out["scale_to_torque_nm"] = m.servos.dc.scaleToTorque_nm;
    return out;
}

} // namespace gs::sim
