#include "bench_reference_mujoco.h"
#include "common/units.h"
#include "sim/mujoco/mujoco_effects.h"
#include "sim/mujoco/mujoco_xml.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <mujoco/mujoco.h>
#include <stdexcept>
#include <string>

namespace gs::cli {

namespace {

mjModel* load(const std::string& xml) {
    auto vfs = std::make_unique<mjVFS>();
    mj_defaultVFS(vfs.get());
    mj_makeEmptyFileVFS(vfs.get(), "bench.xml", static_cast<int>(xml.size()));
    std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "bench.xml")], xml.data(), xml.size());
    char error[1000] = "";
    mjModel* m = mj_loadXML("bench.xml", vfs.get(), error, sizeof error);
    mj_deleteVFS(vfs.get());
    if (!m)
        throw std::runtime_error(std::string("MuJoCo: ") + error);
    return m;
}

} // namespace

double runMujocoReferenceLoop(const sim::SimModel& model, const ReferenceRobot& robot,
                              int evaluations) {
    sim::SimModel plain = model;
    plain.effects = sim::defaultModel().effects; // no effects
    const std::string xml = sim::mujoco::mujocoXml(plain, sim::Setup::Floor, sim::kAllLegs,
                                                   sim::mujoco::modelTerms(plain, 0.001));
    mjModel* m = load(xml);
    mjData* d = mj_makeData(m);
    int qpos[18], dof[18], actuator[18];
    for (int j = 0; j < 18; ++j) {
        const int joint = mj_name2id(m, mjOBJ_JOINT, ("j" + std::to_string(j)).c_str());
        qpos[j] = m->jnt_qposadr[joint];
        dof[j] = m->jnt_dofadr[joint];
        actuator[j] = mj_name2id(m, mjOBJ_ACTUATOR, ("a" + std::to_string(j)).c_str());
    }
    const int trunk = mj_name2id(m, mjOBJ_BODY, "trunk");
    const double k = model.base.servoGain_per_s, wmax = model.base.omegaMax_rad_s;
    const int steps = static_cast<int>(std::lround(robot.duration_s / m->opt.timestep));
    double distance = 0;
    for (int e = 0; e < evaluations; ++e) {
        mj_resetData(m, d);
        for (int s = 0; s < steps; ++s) {
            const auto& refs = robot.refs_deg[static_cast<size_t>(s / 100) % robot.refs_deg.size()];
            for (int j = 0; j < 18; ++j) {
                const double omega =
                    std::clamp(k * (refs[j] * kRadPerDeg - d->qpos[qpos[j]]), -wmax, wmax);
                d->ctrl[actuator[j]] = sim::mujoco::servoCommand(omega, d->qvel[dof[j]], 0.9);
            }
            mj_step(m, d);
        }
        distance = d->xpos[3 * trunk + 1];
    }
    mj_deleteData(d);
    mj_deleteModel(m);
    return distance;
}

} // namespace gs::cli
