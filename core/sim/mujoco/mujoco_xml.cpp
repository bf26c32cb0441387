#include "sim/mujoco/mujoco_xml.h"
#include "robot/kinematics.h"
#include "sim/segment_frame.h"

#include <Eigen/Geometry>
#include <limits>
#include <sstream>
#include <vector>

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

std::string solref(const Surface& s) {
    return s.stiffness_n_per_m ? num(-*s.stiffness_n_per_m) + " " + num(-*s.damping_ns_per_m)
                               : std::string(kSolref);
}

// Contacts are listed pairs (collision="predefined"): MuJoCo then skips its broad phase, which
// with 32 geoms was a fifth of a step. The floor meets the trunk, the feet and every link box;
// the middle legs (1 and 4) meet their neighbours' femur and tibia boxes (the ODE engine's
// self-collision check).
struct Pair {
    std::string geom1, geom2;
    const Surface* surface;
};
const Surface kLegAgainstLeg; // the default contact: μ 1, kSolref

struct Writer {
    const SimModel& model;
    Setup setup;
    const ModelTerms& terms;
    std::ostringstream out;
    std::vector<Pair> pairs;

    void box(const std::string& name, const Eigen::Vector3d& size, const Eigen::Vector3d& pos) {
        out << "<geom name=\"" << name << "\" type=\"box\" size=\"" << vec(0.5 * size)
            << "\" pos=\"" << vec(pos) << "\"/>\n";
    }
    void floorBox(const std::string& name, const Eigen::Vector3d& size,
                  const Eigen::Vector3d& pos) {
        box(name, size, pos);
        pairs.push_back({"floor", name, &terms.link});
    }
    void leg(int leg, const Eigen::Vector3d& origin);
    void selfPairs(const LegMask& legs);
    void contacts();
};

void Writer::selfPairs(const LegMask& legs) {
    const int neighbours[4][2] = {{1, 0}, {1, 2}, {4, 3}, {4, 5}};
    for (const auto& n : neighbours) {
        if (!legs[n[0]] || !legs[n[1]])
            continue;
        for (int a = 1; a < 3; ++a)
            for (int b = 1; b < 3; ++b)
                pairs.push_back({selfGeomName(n[0], a), selfGeomName(n[1], b), &kLegAgainstLeg});
    }
}

void Writer::contacts() {
    if (pairs.empty())
        return;
    out << "<contact>\n";
    for (const Pair& p : pairs) {
        const double mu = p.surface->mu;
        out << "<pair geom1=\"" << p.geom1 << "\" geom2=\"" << p.geom2
            << "\" condim=\"3\" friction=\"" << num(mu) << " " << num(mu)
            << " 0.005 0.0001 0.0001\" solref=\"" << solref(*p.surface) << "\" solimp=\"" << kSolimp
            << "\"/>\n";
    }
    out << "</contact>\n";
}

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
            floorBox(floorGeomName(leg, part), size, zero);
        if (part == 1) {
            box(selfGeomName(leg, part), size, zero);
            if (floor)
                pairs.push_back({"floor", selfGeomName(leg, part), &terms.link});
        }
        if (part == 2) {
            box(selfGeomName(leg, part), size, zero);
            if (floor) {
                // The tibia's box stops short of the tip, as in the ODE engine: only the foot
                // touches the floor at the tip.
                constexpr double kClearance_m = 0.02;
                floorBox(floorGeomName(leg, part),
                         Eigen::Vector3d(lengths[part] - kClearance_m, s, s),
                         Eigen::Vector3d(-0.5 * kClearance_m, 0, 0));
                out << "<geom name=\"" << footGeomName(leg) << "\" type=\"sphere\" size=\""
                    << num(kFootRadius_m) << "\" pos=\"" << num(0.5 * lengths[part])
                    << " 0 0\"/>\n";
                pairs.push_back({"floor", footGeomName(leg), &terms.foot});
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
    Writer w{model, setup, terms, {}, {}};
    std::ostringstream& o = w.out;
    o << "<mujoco model=\"gaitstudio\">\n"
      << "<compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
      << "<option timestep=\"" << num(model.step_s())
      << "\" gravity=\"0 0 -9.81\" integrator=\"Euler\" "
      << "cone=\"pyramidal\" impratio=\"1\" collision=\"predefined\"/>\n"
      << "<default><geom contype=\"0\" conaffinity=\"0\"/></default>\n"
      << "<worldbody>\n";
    if (floor)
        o << "<geom name=\"floor\" type=\"plane\" size=\"0 0 1\"/>\n";
    o << "<body name=\"trunk\" pos=\"" << vec(origin) << "\">\n";
    if (floor)
        o << "<freejoint name=\"root\"/>\n";
    o << inertial(model.base.trunkMass_kg, r.trunkSize_m) << "\n";
    if (floor)
        w.floorBox(floorGeomName(-1, 0), r.trunkSize_m, Eigen::Vector3d::Zero());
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
    o << "</actuator>\n";
    w.selfPairs(legs);
    w.contacts();
    o << "</mujoco>\n";
    return o.str();
}

} // namespace gs::sim::mujoco
