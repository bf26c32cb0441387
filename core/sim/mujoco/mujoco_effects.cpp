#include "sim/mujoco/mujoco_effects.h"
#include "common/error.h"
#include "sim/effects/enabled_runtimes.h"
#include "sim/effects/registry.h"
#include "sim/ode_thread.h"

namespace gs::sim::mujoco {

namespace {

std::string reasonFor(const EffectRuntime& r) {
    double coulomb = 0, viscous = 0;
    if (r.hooks() & EffectRuntime::OnDrive)
        return "it takes over the hinge's drive, a joint model of the ODE engine";
    if ((r.hooks() & EffectRuntime::OnTorque) && !r.jointFriction(coulomb, viscous))
        return "it adds joint torques through ODE's hinges";
    return {};
}

[[noreturn]] void refuse(const SimModel& model, const std::string& effect, const std::string& why) {
    throwInputError(model.sourceFile, "effects." + effect,
                    "the MuJoCo engine cannot express this effect (" + why +
                        "); disable it or use the ode engine",
                    "engine mujoco");
}

/// The surface an effect's contact hook makes of the default contact (as the ODE engine's
/// addContact starts it), read back from ODE's contact struct. ODE's soft ERP/CFM are per
/// step: erp = h k / (h k + c), cfm = 1 / (h k + c).
void probeContact(const EffectRuntime& e, bool foot, double h, Surface& s) {
    dContact c{};
    c.surface.mode = dContactApprox1;
    c.surface.mu = s.mu;
    e.contact(c, foot);
    s.mu = c.surface.mu;
    if ((c.surface.mode & dContactSoftERP) && (c.surface.mode & dContactSoftCFM) &&
        c.surface.soft_cfm > 0) {
        s.stiffness_n_per_m = c.surface.soft_erp / (c.surface.soft_cfm * h);
        s.damping_ns_per_m = (1.0 - c.surface.soft_erp) / c.surface.soft_cfm;
    }
}

/// The bodies an effect's build hook adds, made in a scratch ODE world and read back. The
/// BuildContext promises bodies fixed to the trunk; they are carried so in MuJoCo.
std::vector<AddedBody> probeBodies(EffectRuntime& e, double h) {
    ensureOdeReadyForThisThread();
    dWorldID world = dWorldCreate();
    dBodyID trunk = dBodyCreate(world);
    std::vector<AddedBody> out;
    const Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    BuildContext b{world, trunk, origin, h,
                   [&](const Eigen::Vector3d& size, double mass, const Eigen::Vector3d& pos) {
                       out.push_back({size, mass, pos - origin});
                       return dBodyCreate(world);
                   }};
    e.build(b);
    dWorldDestroy(world);
    return out;
}

} // namespace

ModelTerms modelTerms(const SimModel& model, double h) {
    ModelTerms t;
    t.foot.mu = t.link.mu = model.robot.floorMu;
    const auto& registry = effectRegistry();
    for (size_t i = 0; i < registry.size(); ++i) {
        if (!model.effects[i].enabled)
            continue;
        const std::string& name = registry[i]->name();
        std::unique_ptr<EffectRuntime> r = registry[i]->instantiate(model.effects[i], h);
        if (!r)
            continue;
        const unsigned hooks = r->hooks();
        if (const std::string why = reasonFor(*r); !why.empty())
            refuse(model, name, why);
        if (hooks & EffectRuntime::OnTorque) {
            // Coulomb friction as MuJoCo's frictionloss (a dry-friction constraint, not the
            // ODE engine's tanh-smoothed torque), viscous friction as joint damping.
            r->jointFriction(t.jointFrictionloss_nm, t.jointDamping_nms);
        }
        if (hooks & EffectRuntime::OnContact) {
            probeContact(*r, true, h, t.foot);
            probeContact(*r, false, h, t.link);
        }
        if (hooks & EffectRuntime::OnBuild)
            for (const AddedBody& b : probeBodies(*r, h))
                t.bodies.push_back(b);
    }
    return t;
}

std::string cannotExpress(const Effect& effect, const EffectSettings& settings, double h) {
    EffectSettings on = settings;
    on.enabled = true;
    const std::unique_ptr<EffectRuntime> r = effect.instantiate(on, h);
    return r ? reasonFor(*r) : std::string();
}

Runtimes makeRuntimes(const SimModel& model, double h) {
    Runtimes out;
    for (std::unique_ptr<EffectRuntime>& r : enabledRuntimes(model, h)) {
        const unsigned hooks = r->hooks();
        if (hooks & EffectRuntime::OnCommand)
            out.onCommand.push_back(r.get());
        if (hooks & EffectRuntime::OnServo)
            out.onServo.push_back(r.get());
        if (hooks & EffectRuntime::OnSensors)
            out.onSensors.push_back(r.get());
        out.all.push_back(std::move(r));
    }
    return out;
}

} // namespace gs::sim::mujoco
