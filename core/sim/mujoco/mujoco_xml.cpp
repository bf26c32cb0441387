#include "sim/mujoco/mujoco_xml.h"
#include "robot/kinematics.h"
#include "sim/segment_frame.h"

#include <Eigen/Geometry>
#include <limits>
#include <sstream>

namespace gs::sim::mujoco {

namespace {

std::string vec(const Eigen::Vector3d& v) {
    std::ostringstream s;
    s.precision(std::numeric_limits<double>::max_digits10);
    s << v.x() << " " << v.y() << " " << v.z();
    return s.str();
}

std::string num(double v) {
    std::ostringstream s;
    s.precision(std::numeric_limits<double>::max_digits10);
    s << v;
    return s.str();
}

std::string quat(const Eigen::Matrix3d& r) {
    const Eigen::Quaterniond q(r);
    std::ostringstream s;
    s.precision(std::numeric_limits<double>::max_digits10);
    s << q.w() << " " << q.x() << " " << q.y() << " " << q.z();
    return s.str();
}

/// A uniform box's inertia, as ODE's dMassSetBoxTotal.
std::string inertial(double mass, const Eigen::Vector3d& size) {
    const double k = mass / 12.0;
    const Eigen::Vector3d s2 = size.cwiseProduct(size);
    const Eigen::Vector3d d(k * (s2.y() + s2.z()), k * (s2.x() + s2.z()), k * (s2.x() + s2.y()));
    return "<inertial pos=\"0 0 0\" mass=\"" + num(mass) + "\" diaginertia=\"" + vec(d) + "\"/>";
}

std::string surface(const Surface& s) {
    std::string out = " friction=\"" + num(s.mu) + " 0.005 0.0001\"";
    if (s.stiffness_n_per_m)
        out += " solref=\"" + num(-*s.stiffness_n_per_m) + " " + num(-*s.damping_ns_per_m) + "\"";
    return out;
}

// Collision classes. Floor: contype 1. Robot boxes and feet against the floor: conaffinity 1.
// Self collision between neighbouring legs' femurs and tibias (legs 1 and 4, the middle legs,
// against their neighbours): contype 2 on the middle legs, conaffinity 2 on the others.
int selfType(int leg) {
    return leg == 1 || leg == 4 ? 2 : 0;
}
int selfAffinity(int leg) {
    return leg == 1 || leg == 4 ? 0 : 2;
}

struct Writer {
    const SimModel& model;
    Setup setup;
    const ModelTerms& terms;
    std::ostringstream out;

    void box(const std::string& name, const Eigen::Vector3d& size, const Eigen::Vector3d& pos,
             int contype, int conaffinity, const Surface* s) {
        out << "<geom name=\"" << name << "\" type=\"box\" size=\"" << vec(0.5 * size)
            << "\" pos=\"" << vec(pos) << "\" contype=\"" << contype << "\" conaffinity=\""
            << conaffinity << "\"" << (s ? surface(*s) : std::string()) << "/>\n";
    }
    void leg(int leg, const Eigen::Vector3d& origin);
};

void Writer::leg(int leg, const Eigen::Vector3d& origin) {
    const robot::RobotDescription& r = model.robot;
    const BaseParameters& p = model.base;
    const bool floor = setup == Setup::Floor;
    const double s = r.linkSection_m;
    const double masses[3] = {p.coxaMass_kg, p.femurMass_kg, p.tibiaMass_kg};
    const double lengths[3] = {r.coxa.length_m, r.femur.length_m, r.tibia.length_m};
    const auto pts = robot::legPoints(r, leg, robot::LegAngles::Zero());
    const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d pitchAxis = robot::radialDirection(r, leg, 0.0).cross(up);
    const Eigen::Vector3d axes[3] = {r.legs[leg].side * up, pitchAxis, pitchAxis};
    Eigen::Matrix3d parentRot = Eigen::Matrix3d::Identity();
    Eigen::Vector3d parentPos = origin;
    for (int part = 0; part < 3; ++part) {
        const Eigen::Vector3d a = origin + pts[part];
        const Eigen::Vector3d b = origin + pts[part + 1];
        const Eigen::Matrix3d rot = segmentFrame(b - a, pitchAxis);
        const Eigen::Vector3d centre = 0.5 * (a + b);
        const Eigen::Vector3d size(lengths[part], s, s);
        out << "<body name=\"" << bodyName(leg, part) << "\" pos=\""
            << vec(parentRot.transpose() * (centre - parentPos)) << "\" quat=\""
            << quat(parentRot.transpose() * rot) << "\">\n"
            << inertial(masses[part], size) << "\n"
            << "<joint name=\"" << jointXmlName(robot::jointIndex(leg, part))
            << "\" type=\"hinge\" pos=\"" << vec(rot.transpose() * (a - centre)) << "\" axis=\""
            << vec(rot.transpose() * axes[part]) << "\" frictionloss=\""
            << num(terms.jointFrictionloss_nm) << "\" damping=\""
            << num(kServoKv_nms + terms.jointDamping_nms) << "\"/>\n";
        const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
        if (part == 0 && floor)
            box(floorGeomName(leg, part), size, zero, 0, 1, &terms.link);
        if (part == 1)
            box(selfGeomName(leg, part), size, zero, selfType(leg),
                selfAffinity(leg) | (floor ? 1 : 0), &terms.link);
        if (part == 2) {
            box(selfGeomName(leg, part), size, zero, selfType(leg), selfAffinity(leg), nullptr);
            if (floor) {
                // The tibia's box stops short of the tip, as in the ODE engine: only the foot
                // touches the floor at the tip.
                constexpr double kClearance_m = 0.02;
                box(floorGeomName(leg, part), Eigen::Vector3d(lengths[part] - kClearance_m, s, s),
                    Eigen::Vector3d(-0.5 * kClearance_m, 0, 0), 0, 1, &terms.link);
                out << "<geom name=\"" << footGeomName(leg) << "\" type=\"sphere\" size=\""
                    << num(kFootRadius_m) << "\" pos=\"" << num(0.5 * lengths[part])
                    << " 0 0\" contype=\"0\" conaffinity=\"1\"" << surface(terms.foot) << "/>\n";
            }
        }
        parentRot = rot;
        parentPos = centre;
    }
    for (int part = 0; part < 3; ++part)
        out << "</body>\n";
}

} // namespace

std::string bodyName(int leg, int part) {
    return leg < 0 ? "trunk" : "l" + std::to_string(leg) + "p" + std::to_string(part);
}
std::string jointXmlName(int joint) {
    return "j" + std::to_string(joint);
}
std::string footGeomName(int leg) {
    return "foot" + std::to_string(leg);
}
std::string selfGeomName(int leg, int part) {
    return "s" + std::to_string(leg) + "p" + std::to_string(part);
}
std::string floorGeomName(int leg, int part) {
    return leg < 0 ? "trunkbox" : "c" + std::to_string(leg) + "p" + std::to_string(part);
}
std::string addedBodyName(int index) {
    return "x" + std::to_string(index);
}

std::string mujocoXml(const SimModel& model, Setup setup, const LegMask& legs,
                      const ModelTerms& terms) {
    const robot::RobotDescription& r = model.robot;
    const bool floor = setup == Setup::Floor;
    const Eigen::Vector3d neutralFoot = robot::footPosition(r, 0, robot::LegAngles::Zero());
    const double height = floor ? -neutralFoot.z() + kFootRadius_m : r.standHeight_m;
    const Eigen::Vector3d origin(0, 0, height);
    Writer w{model, setup, terms, {}};
    std::ostringstream& o = w.out;
    o << "<mujoco model=\"gaitstudio\">\n"
      << "<compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
      << "<option timestep=\"" << num(model.step_s())
      << "\" gravity=\"0 0 -9.81\" integrator=\"Euler\" "
      << "cone=\"pyramidal\" impratio=\"1\"/>\n"
      << "<default><geom solref=\"" << kSolref << "\" solimp=\"" << kSolimp
      << "\" priority=\"1\" condim=\"3\"/></default>\n"
      << "<worldbody>\n";
    if (floor)
        o << "<geom name=\"floor\" type=\"plane\" size=\"0 0 1\" priority=\"0\" contype=\"1\" "
             "conaffinity=\"0\"/>\n";
    o << "<body name=\"trunk\" pos=\"" << vec(origin) << "\">\n";
    if (floor)
        o << "<freejoint name=\"root\"/>\n";
    o << inertial(model.base.trunkMass_kg, r.trunkSize_m) << "\n";
    if (floor)
        w.box(floorGeomName(-1, 0), r.trunkSize_m, Eigen::Vector3d::Zero(), 0, 1, &terms.link);
    for (size_t i = 0; i < terms.bodies.size(); ++i) {
        const AddedBody& b = terms.bodies[i];
        o << "<body name=\"" << addedBodyName(static_cast<int>(i)) << "\" pos=\"" << vec(b.offset_m)
          << "\">" << inertial(b.mass_kg, b.size_m) << "</body>\n";
    }
    for (int leg = 0; leg < robot::kLegs; ++leg)
        if (legs[leg])
            w.leg(leg, origin);
    o << "</body>\n</worldbody>\n<actuator>\n";
    for (int j = 0; j < robot::kJoints; ++j) {
        if (!legs[j / robot::kJointsPerLeg])
            continue;
        o << "<motor name=\"a" << j << "\" joint=\"" << jointXmlName(j) << "\"/>\n";
    }
    o << "</actuator>\n</mujoco>\n";
    return o.str();
}

} // namespace gs::sim::mujoco
