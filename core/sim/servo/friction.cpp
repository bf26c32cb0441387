#include "sim/servo/friction.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gs::sim::servo {

namespace {

bool hasStribeck(FrictionModel m) {
    return m != FrictionModel::M1 && m != FrictionModel::M3;
}
bool isDirectional(FrictionModel m) {
    return m == FrictionModel::M5 || m == FrictionModel::M6;
}

double sign(double x) {
    return (x > 0) - (x < 0);
}

} // namespace

std::string frictionModelName(FrictionModel m) {
    return "m" + std::to_string(static_cast<int>(m) + 1);
}

std::optional<FrictionModel> parseFrictionModel(const std::string& name) {
    for (int i = 0; i < 6; ++i)
        if (name == "m" + std::to_string(i + 1) || name == "M" + std::to_string(i + 1))
            return static_cast<FrictionModel>(i);
    return std::nullopt;
}

std::string frictionModelTitle(FrictionModel m) {
    switch (m) {
    case FrictionModel::M1:
        return "Coulomb + viscous";
    case FrictionModel::M2:
        return "Stribeck";
    case FrictionModel::M3:
        return "load-dependent";
    case FrictionModel::M4:
        return "load-dependent Stribeck";
    case FrictionModel::M5:
        return "drive/back-drive asymmetry";
    case FrictionModel::M6:
        return "quadratic load term";
    }
    return "";
}

FrictionBudget frictionBudget(FrictionModel m, const FrictionParams& p, double tm, double te,
                              double w) {
    FrictionBudget b;
    b.viscous_nms_per_rad = p.viscous_nms_per_rad;
    double f = p.base_nm;
    const double s = hasStribeck(m)
                         ? std::exp(-std::pow(std::abs(w / p.stribeckSpeed_rad_s), p.stribeckAlpha))
                         : 0.0;
    if (hasStribeck(m))
        f += s * p.stribeck_nm;
    if (m == FrictionModel::M3 || m == FrictionModel::M4) {
        const double gearbox = std::abs(te - tm);
        f += p.loadBase * gearbox;
        if (m == FrictionModel::M4)
            f += s * p.loadStribeck * gearbox;
    }
    if (isDirectional(m)) {
        f += std::abs(p.loadExternal * te - p.loadMotor * tm);
        f += s * std::abs(p.loadExternalStribeck * te - p.loadMotorStribeck * tm);
    }
    if (m == FrictionModel::M6 && sign(te) != sign(tm)) {
        if (std::abs(te) < std::abs(tm))
            f += s * p.loadExternalQuad_per_nm * te * te; // the motor drives the load
        else if (std::abs(te) > std::abs(tm))
            f += s * p.loadMotorQuad_per_nm * tm * tm; // the load back-drives the motor
    }
    b.coulomb_nm = f;
    return b;
}

double frictionTorque(const FrictionBudget& b, double w, double stop) {
    const double limit = b.coulomb_nm + b.viscous_nms_per_rad * std::abs(w);
    return -sign(stop) * std::min(std::abs(stop), limit);
}

const std::vector<FrictionParameterSpec>& frictionParameterSpecs() {
    static const std::vector<FrictionParameterSpec> specs = {
        {"friction_base", "N m", 0.05, 0.0, 0.5, "Coulomb friction, always present"},
        {"friction_stribeck", "N m", 0.05, 0.0, 0.5, "extra friction at rest (Stribeck)"},
        {"load_friction_base", "1", 0.05, 0.0, 1.0, "friction per N m of gearbox torque"},
        {"load_friction_stribeck", "1", 0.05, 0.0, 1.0,
         "friction per N m of gearbox torque, at rest"},
        {"load_friction_motor", "1", 0.05, 0.0, 1.0, "friction per N m of motor torque"},
        {"load_friction_external", "1", 0.05, 0.0, 1.0, "friction per N m of external torque"},
        {"load_friction_motor_stribeck", "1", 0.05, 0.0, 1.0,
         "friction per N m of motor torque, at rest"},
        {"load_friction_external_stribeck", "1", 0.05, 0.0, 1.0,
         "friction per N m of external torque, at rest"},
        {"load_friction_motor_quad", "1/(N m)", 0.0, 0.0, 0.05,
         "quadratic term in the motor torque while the load back-drives"},
        {"load_friction_external_quad", "1/(N m)", 0.0, 0.0, 0.05,
         "quadratic term in the external torque while the motor drives"},
        {"dtheta_stribeck", "rad/s", 0.2, 0.01, 3.0, "Stribeck speed"},
        {"alpha", "1", 1.35, 0.5, 10.0, "Stribeck curve exponent"},
        {"friction_viscous", "N m s/rad", 0.1, 0.0, 1.0, "viscous friction"},
    };
    return specs;
}

std::vector<std::string> frictionParameterNames(FrictionModel m) {
    std::vector<std::string> out = {"friction_base"};
    if (hasStribeck(m))
        out.push_back("friction_stribeck");
    if (m == FrictionModel::M3 || m == FrictionModel::M4)
        out.push_back("load_friction_base");
    if (m == FrictionModel::M4)
        out.push_back("load_friction_stribeck");
    if (isDirectional(m))
        for (const char* n : {"load_friction_motor", "load_friction_external",
                              "load_friction_motor_stribeck", "load_friction_external_stribeck"})
            out.emplace_back(n);
    if (m == FrictionModel::M6)
        for (const char* n : {"load_friction_motor_quad", "load_friction_external_quad"})
            out.emplace_back(n);
    if (hasStribeck(m))
        for (const char* n : {"dtheta_stribeck", "alpha"})
            out.emplace_back(n);
    out.emplace_back("friction_viscous");
    return out;
}

double& frictionParameter(FrictionParams& p, const std::string& name) {
    if (name == "friction_base")
        return p.base_nm;
    if (name == "friction_stribeck")
        return p.stribeck_nm;
    if (name == "load_friction_base")
        return p.loadBase;
    if (name == "load_friction_stribeck")
        return p.loadStribeck;
    if (name == "load_friction_motor")
        return p.loadMotor;
    if (name == "load_friction_external")
        return p.loadExternal;
    if (name == "load_friction_motor_stribeck")
        return p.loadMotorStribeck;
    if (name == "load_friction_external_stribeck")
        return p.loadExternalStribeck;
    if (name == "load_friction_motor_quad")
        return p.loadMotorQuad_per_nm;
    if (name == "load_friction_external_quad")
        return p.loadExternalQuad_per_nm;
    if (name == "dtheta_stribeck")
        return p.stribeckSpeed_rad_s;
    if (name == "alpha")
        return p.stribeckAlpha;
    if (name == "friction_viscous")
        return p.viscous_nms_per_rad;
    throw std::out_of_range("no friction parameter named " + name);
}

} // namespace gs::sim::servo
