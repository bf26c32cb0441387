#include "mpi/ident_backend.h"

#include "evo/evo_json.h"
#include "sim/model.h"

#include <stdexcept>

namespace gs::mpi {

namespace {

double number(const Json& doc, const char* key) {
    return evo::numberFromJson(JsonReader(doc, "MPI message").at(key));
}

sim::SimModel modelFromText(const std::string& text) {
    return sim::parseModel(text, "MPI message");
}

} // namespace

Json candidateTaskToJson(const ident::CandidateTask& t) {
    Json residuals = Json::array();
    for (double v : t.baseResidualsOn)
        residuals.push_back(evo::numberToJson(v));
    return {{"effect", t.effect},
            {"base", sim::modelToJson(t.base)},
            {"joint", t.joint},
            {"servo", t.servo},
            {"base_heldout", evo::numberToJson(t.baseHeldout)},
            {"base_cv", evo::numberToJson(t.baseCv)},
            {"refine_iterations", t.refineIterations},
            {"base_error_on", evo::numberToJson(t.baseErrorOn)},
            {"base_residuals_on", residuals},
            {"measure", ident::errorMeasureName(t.measure)},
            {"noise",
             {evo::numberToJson(t.noise.q_deg), evo::numberToJson(t.noise.position_m),
              evo::numberToJson(t.noise.trunkAngle_deg), evo::numberToJson(t.noise.acc_m_s2),
              evo::numberToJson(t.noise.gyro_deg_s)}}};
}

ident::CandidateTask candidateTaskFromJson(const Json& doc) {
    ident::CandidateTask t;
    t.effect = doc.at("effect").get<std::string>();
    t.base = modelFromText(doc.at("base").get<std::string>());
    t.joint = doc.at("joint").get<int>();
    t.servo = doc.at("servo").get<std::vector<std::string>>();
    t.baseHeldout = number(doc, "base_heldout");
    t.baseCv = number(doc, "base_cv");
    t.refineIterations = doc.at("refine_iterations").get<int>();
    t.baseErrorOn = number(doc, "base_error_on");
    for (const Json& v : doc.at("base_residuals_on"))
        t.baseResidualsOn.push_back(evo::numberFromJson(JsonReader(v, "MPI message")));
    t.measure = ident::errorMeasureFromName(doc.at("measure").get<std::string>());
    std::vector<double> noise;
    for (const Json& v : doc.at("noise"))
        noise.push_back(evo::numberFromJson(JsonReader(v, "MPI message")));
    if (noise.size() != 5)
        throw std::runtime_error("MPI message: a candidate task's noise needs 5 levels");
    t.noise = {noise[0], noise[1], noise[2], noise[3], noise[4]};
    return t;
}

Json candidateResultToJson(const ident::CandidateResult& r) {
    Json values = Json::object();
    for (const auto& [k, v] : r.values)
        values[k] = evo::numberToJson(v);
    return {{"effect", r.effect},
            {"parameters", r.parameters},
            {"values", values},
            {"joint", r.joint},
            {"fit_experiments", r.fitExperiments},
            {"error_before", evo::numberToJson(r.errorBefore)},
            {"error_after", evo::numberToJson(r.errorAfter)},
            {"heldout_before", evo::numberToJson(r.heldoutBefore)},
            {"heldout_after", evo::numberToJson(r.heldoutAfter)},
            {"measure", ident::errorMeasureName(r.measure)},
            {"delta_bic", evo::numberToJson(r.deltaBic)},
            {"score", evo::numberToJson(r.score)},
            {"significant", r.significant},
            {"note", r.note},
            {"wall_s", evo::numberToJson(r.wall_s)},
            {"model", sim::modelToJson(r.model)}};
}

ident::CandidateResult candidateResultFromJson(const Json& doc) {
    ident::CandidateResult r;
    r.effect = doc.at("effect").get<std::string>();
    r.parameters = doc.at("parameters").get<std::vector<std::string>>();
    const JsonReader values(doc.at("values"), "MPI message");
    for (auto it = doc.at("values").begin(); it != doc.at("values").end(); ++it)
        r.values[it.key()] = evo::numberFromJson(values.at(it.key()));
    r.joint = doc.at("joint").get<std::string>();
    r.fitExperiments = doc.at("fit_experiments").get<std::vector<std::string>>();
    r.errorBefore = number(doc, "error_before");
    r.errorAfter = number(doc, "error_after");
    r.heldoutBefore = number(doc, "heldout_before");
    r.heldoutAfter = number(doc, "heldout_after");
    r.measure = ident::errorMeasureFromName(doc.at("measure").get<std::string>());
    r.deltaBic = number(doc, "delta_bic");
    r.score = number(doc, "score");
    r.significant = doc.at("significant").get<bool>();
    r.note = doc.at("note").get<std::string>();
    r.wall_s = number(doc, "wall_s");
    r.model = modelFromText(doc.at("model").get<std::string>());
    return r;
}

std::function<std::vector<ident::CandidateResult>(const std::vector<ident::CandidateTask>&)>
candidateBackend(TaskFarm& farm) {
    return [&farm](const std::vector<ident::CandidateTask>& tasks) {
        std::vector<std::string> texts;
        for (const auto& t : tasks)
            texts.push_back(candidateTaskToJson(t).dump());
        const std::vector<Reply> replies = farm.run(texts);
        std::vector<ident::CandidateResult> out;
        for (size_t i = 0; i < replies.size(); ++i) {
            if (!replies[i].ok)
                throw std::runtime_error("candidate " + tasks[i].effect + ": " + replies[i].text);
            out.push_back(candidateResultFromJson(parseJsonText(replies[i].text, "MPI reply")));
        }
        return out;
    };
}

TaskHandler candidateHandler(const ident::Dataset& data, int threads) {
    return [&data, threads](const std::string& task) {
        const ident::CandidateTask t = candidateTaskFromJson(parseJsonText(task, "MPI task"));
        return candidateResultToJson(ident::fitCandidate(t, data, threads)).dump();
    };
}

} // namespace gs::mpi
