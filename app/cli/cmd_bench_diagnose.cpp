#include "cmd_bench_diagnose.h"

#include "cli_output.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "ident/bench_diagnose.h"

#include <sstream>

namespace gs::cli {

namespace {

Json parametersJson(const std::vector<ident::BenchFitParameter>& ps) {
    Json out = Json::array();
    for (const auto& p : ps)
        out.push_back({{"name", p.name},
                       {"unit", p.unit},
                       {"value", p.value},
                       {"start", p.start},
                       {"min", p.min},
                       {"max", p.max}});
    return out;
}

Json stepJson(const ident::BenchDiagnoseStep& s, int index) {
    Json ranking = Json::array();
    for (const auto& c : s.ranking)
        ranking.push_back({{"candidate", c.name},
                           {"physics", c.physics},
                           {"heldout_angle_mae_rad", c.heldOut_rad},
                           {"fit_angle_mae_rad", c.fit_rad},
                           {"significant", c.significant},
                           {"parameters", parametersJson(c.parameters)}});
    Json step = {{"step", index},
                 {"added", s.added},
                 {"heldout_angle_mae_rad_before", s.heldOutBefore_rad},
                 {"heldout_angle_mae_rad_after", s.heldOutAfter_rad},
                 {"fit_angle_mae_rad_before", s.fitBefore_rad},
                 {"fit_angle_mae_rad_after", s.fitAfter_rad},
                 {"parameters", parametersJson(s.parameters)},
                 {"explanation", s.explanation},
                 {"ranking", ranking},
                 {"wall_s", s.wall_s}};
    if (s.added != "none")
        step["window"] = {{"experiment", s.window.experiment},
                          {"t0_s", s.window.t0_s},
                          {"t1_s", s.window.t1_s},
                          {"angle_mae_rad_before", s.window.before_rad},
                          {"angle_mae_rad_after", s.window.after_rad}};
    return step;
}

std::vector<std::string> splitCommas(const std::string& s) {
    std::vector<std::string> out;
    std::stringstream ss(s);
    for (std::string item; std::getline(ss, item, ',');)
        if (!item.empty())
            out.push_back(item);
    return out;
}

} // namespace

int runDiagnoseBench(const BenchDiagnoseArgs& a, const ident::Dataset& data) {
    const sim::BenchModel start =
        a.modelPath.empty() ? sim::loadDefaultBenchModel() : sim::loadBenchModel(a.modelPath);
    ident::BenchDiagnoseOptions o;
    o.threads = a.threads;
    o.candidates = splitCommas(a.candidates);
    o.candidateEvaluations = a.candidateEvaluations;
    o.refitEvaluations = a.refitEvaluations;
    o.refineEvaluations = a.refineEvaluations;
    o.maxSteps = a.loop ? 8 : 1;
    if (!a.holdOut.empty())
        o.holdOut = ident::parseBenchHoldOut(a.holdOut);
    o.progress = [](const Progress& p) {
        progressLine("diagnose (bench): " + p.stage);
        return true;
    };
    const ident::BenchDiagnoseResult r = ident::diagnoseBench(start, data, o);
    endProgress();
    if (!a.out.empty()) {
        sim::BenchModel m = r.model;
        m.name = m.robot.name = start.robot.name + ", diagnosed from " + data.folder;
        writeFileAtomically(a.out, sim::benchModelToJson(m));
    }
    Json steps = Json::array();
    std::ostringstream h;
    h.precision(4);
    h << "start (" << start.name << ", identified): held-out angle error "
      << r.startFit.heldOutAfter_rad << " rad\n";
    for (size_t i = 0; i < r.steps.size(); ++i) {
        const auto& s = r.steps[i];
        steps.push_back(stepJson(s, static_cast<int>(i) + 1));
        h << "step " << i + 1 << ": " << s.added << "  held-out " << s.heldOutBefore_rad << " -> "
          << s.heldOutAfter_rad << " rad\n";
        for (const auto& c : s.ranking)
            h << "    " << c.name << (c.significant ? " *" : "  ") << " held-out " << c.heldOut_rad
              << " rad\n";
        if (!s.explanation.empty())
            h << "  " << s.explanation << "\n";
    }
    const std::string verdict = r.steps.empty() ? "none" : r.steps.front().added;
    Json out = {{"setup", "bench"},
                {"measure", "heldout_angle_mae_rad"},
                {"model", start.name},
                {"verdict", verdict},
                {"fit_experiments", r.fitIds},
                {"heldout_experiments", r.heldOutIds},
                {"start",
                 {{"parameters", parametersJson(r.startFit.parameters)},
                  {"heldout_angle_mae_rad", r.startFit.heldOutAfter_rad},
                  {"fit_angle_mae_rad", r.startFit.fitAfter_rad},
                  {"wall_s", r.startFit.wall_s}}},
                {"steps", steps},
                {"final_effects", sim::benchEffectList(r.model)},
                {"heldout_angle_mae_rad_final",
                 r.steps.empty() ? r.startFit.heldOutAfter_rad : r.steps.back().heldOutAfter_rad},
                {"out", a.out},
                {"wall_s", r.wall_s}};
    if (!a.holdOut.empty())
        out["hold_out"] = ident::benchHoldOutText(o.holdOut);
    emit(a.json, out, h.str());
    return kExitOk;
}

} // namespace gs::cli
