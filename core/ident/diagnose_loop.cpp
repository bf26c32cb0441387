#include "ident/diagnose_loop.h"
#include "sim/parameters.h"

#include <algorithm>
#include <chrono>

namespace gs::ident {

namespace {

std::vector<std::string> notYetIn(const sim::SimModel& model, std::vector<std::string> names) {
    names.erase(std::remove_if(names.begin(), names.end(),
                               [&](const std::string& n) { return sim::effectEnabled(model, n); }),
                names.end());
    return names;
}

} // namespace

DiagnoseLoopResult diagnoseLoop(const sim::SimModel& start, const Dataset& data,
                                const DiagnoseLoopOptions& options) {
    const auto t0 = std::chrono::steady_clock::now();
    DiagnoseLoopResult out;
    out.model = start;
    const int maxSteps = std::max(1, options.maxSteps);
    for (int step = 0; step < maxSteps; ++step) {
        DiagnoseOptions o = options.diagnose;
        if (!o.candidates.empty()) {
            o.candidates = notYetIn(out.model, o.candidates);
            if (o.candidates.empty()) {
                out.endedAtNone = true; // nothing left to try: nothing left to name
                break;
            }
        }
        o.progress = [&](const Progress& p) {
            Progress q = p;
            q.stage = "step " + std::to_string(step + 1) + ": " + p.stage;
            q.fraction = std::min(1.0, (step + p.fraction) / (step + 2.0));
            return reportProgress(options.progress, q);
        };
        DiagnoseLoopStep s;
        s.diagnosis = diagnose(out.model, data, o);
        if (s.diagnosis.cancelled) {
            out.cancelled = true; // the step cut short is left out
            break;
        }
        s.added = s.diagnosis.verdict;
        const auto winner =
            std::find_if(s.diagnosis.ranking.begin(), s.diagnosis.ranking.end(),
                         [&](const CandidateResult& c) { return c.effect == s.added; });
        if (s.added == "none" || winner == s.diagnosis.ranking.end()) {
            s.added = "none";
            s.heldoutBefore = s.heldoutAfter = s.diagnosis.baseHeldout;
            out.model = s.diagnosis.baseModel; // every named effect, re-identified together
            out.profile = s.diagnosis.baseProfile;
            out.steps.push_back(std::move(s));
            out.endedAtNone = true;
            break;
        }
        s.joint = winner->joint;
        s.values = winner->values;
        s.heldoutBefore = winner->heldoutBefore;
        s.heldoutAfter = winner->heldoutAfter;
        s.measure = winner->measure;
        out.model = winner->model;
        out.named.push_back(s.added);
        out.steps.push_back(std::move(s));
    }
    out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
}

Json diagnoseLoopToJson(const DiagnoseLoopResult& r) {
    Json steps = Json::array();
    for (size_t i = 0; i < r.steps.size(); ++i) {
        const DiagnoseLoopStep& s = r.steps[i];
        steps.push_back({{"step", i + 1},
                         {"added", s.added},
                         {"joint", s.joint},
                         {"parameters", Json(s.values)},
                         {"heldout_before", s.heldoutBefore},
                         {"heldout_after", s.heldoutAfter},
                         {"measure", errorMeasureName(s.measure)},
                         {"explanation", s.diagnosis.explanation},
                         {"diagnosis", diagnoseToJson(s.diagnosis)}});
    }
    return {{"steps", steps},
            {"named", r.named},
            {"final_parameters", sim::freeParameterValues(r.model)},
            {"final_profile", profilesToJson(r.profile)},
            {"ended_at_none", r.endedAtNone},
            {"cancelled", r.cancelled},
            {"wall_s", r.wall_s}};
}

} // namespace gs::ident
