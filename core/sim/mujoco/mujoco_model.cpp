#include "sim/mujoco/mujoco_model.h"
#include "common/error.h"
#include "sim/mujoco/mujoco_xml.h"

#include <cstring>
#include <map>
#include <mutex>

namespace gs::sim::mujoco {

namespace {

void onError(const char* msg) {
    throw MujocoError(std::string("MuJoCo: ") + msg);
}
void onWarning(const char*) {} // counted in mjData::warning, read by the engine

mjModel* compileXml(const std::string& xml, const std::string& source) {
    auto vfs = std::make_unique<mjVFS>();
    mj_defaultVFS(vfs.get());
    const char* name = "gaitstudio-robot.xml";
    if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0)
        throw std::runtime_error("MuJoCo: cannot make the in-memory model file");
    const int index = mj_findFileVFS(vfs.get(), name);
    std::memcpy(vfs->filedata[index], xml.data(), xml.size());
    char error[1000] = "";
    mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof error);
    mj_deleteVFS(vfs.get());
    if (!m)
        throwInputError(source, "engine", std::string("MuJoCo refused the model: ") + error,
                        "mujoco");
    return m;
}

int id(const mjModel* m, int type, const std::string& name) {
    return mj_name2id(m, type, name.c_str());
}

void resolve(CompiledModel& c, const LegMask& legs) {
    const mjModel* m = c.m;
    c.trunkBody = id(m, mjOBJ_BODY, "trunk");
    const int root = id(m, mjOBJ_JOINT, "root");
    c.rootQpos = root >= 0 ? m->jnt_qposadr[root] : -1;
    c.rootDof = root >= 0 ? m->jnt_dofadr[root] : -1;
    c.qpos.fill(-1);
    c.dof.fill(-1);
    c.actuator.fill(-1);
    c.geomKind.assign(static_cast<size_t>(m->ngeom), GeomKind::Other);
    c.geomLeg.assign(static_cast<size_t>(m->ngeom), -1);
    auto mark = [&](const std::string& name, GeomKind kind, int leg) {
        const int g = id(m, mjOBJ_GEOM, name);
        if (g >= 0) {
            c.geomKind[static_cast<size_t>(g)] = kind;
            c.geomLeg[static_cast<size_t>(g)] = leg;
        }
    };
    mark("floor", GeomKind::Floor, -1);
    mark(floorGeomName(-1, 0), GeomKind::Trunk, -1);
    for (int leg = 0; leg < robot::kLegs; ++leg) {
        if (!legs[leg])
            continue;
        for (int part = 0; part < 3; ++part) {
            c.linkBody[leg][part] = id(m, mjOBJ_BODY, bodyName(leg, part));
            const int j = robot::jointIndex(leg, part);
            const int joint = id(m, mjOBJ_JOINT, jointXmlName(j));
            c.qpos[j] = m->jnt_qposadr[joint];
            c.dof[j] = m->jnt_dofadr[joint];
            c.actuator[j] = id(m, mjOBJ_ACTUATOR, "a" + std::to_string(j));
            mark(floorGeomName(leg, part), GeomKind::Link, leg);
        }
        mark(selfGeomName(leg, 1), GeomKind::Self, leg); // the femur's box is both
        mark(selfGeomName(leg, 2), GeomKind::Self, leg);
        mark(footGeomName(leg), GeomKind::Foot, leg);
    }
    for (size_t i = 0; i < c.terms.bodies.size(); ++i)
        c.addedBody.push_back(id(m, mjOBJ_BODY, addedBodyName(static_cast<int>(i))));
}

struct Cache {
    std::mutex mutex;
    std::map<std::string, std::shared_ptr<const CompiledModel>> models;
};
Cache& cache() {
    static Cache* c = new Cache; // never destroyed: simulators may outlive static teardown
    return *c;
}
constexpr size_t kCacheSize = 64; // identification compiles one model per parameter set

} // namespace

CompiledModel::~CompiledModel() {
    if (m)
        mj_deleteModel(m);
}

void installMujocoHandlers() {
    static std::once_flag once;
    std::call_once(once, [] {
        mju_user_error = onError;
        mju_user_warning = onWarning;
    });
}

std::shared_ptr<const CompiledModel> compiledModel(const SimModel& model, Setup setup,
                                                   const LegMask& legs) {
    installMujocoHandlers();
    std::string key = modelKey(model) + (setup == Setup::Floor ? "F" : "S");
    for (bool b : legs)
        key += b ? '1' : '0';
    Cache& c = cache();
    std::lock_guard<std::mutex> lock(c.mutex); // also serialises MuJoCo's XML compiler
    if (auto it = c.models.find(key); it != c.models.end())
        return it->second;
    auto compiled = std::make_shared<CompiledModel>();
    compiled->terms = modelTerms(model, model.step_s());
    compiled->xml = mujocoXml(model, setup, legs, compiled->terms);
    compiled->m = compileXml(compiled->xml, model.sourceFile);
    resolve(*compiled, legs);
    if (c.models.size() >= kCacheSize)
        c.models.clear(); // simulators keep theirs alive
    c.models.emplace(key, compiled);
    return compiled;
}

} // namespace gs::sim::mujoco
