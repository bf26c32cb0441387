// gaitstudio-cli check-gait GAIT.json [--model MODEL.json] [--time S] [--json]
//   exit 0: safe to send to the robot; 1: the check found errors; 2: bad input.
#include "cli_output.h"
#include "common/error.h"
#include "gait/gait_file.h"
#include "safety/gait_safety.h"
#include "safety_gate.h"

#include <iostream>
#include <sstream>

namespace gs::cli {

namespace {

struct CheckArgs {
    std::string gaitPath;
    std::string modelPath;
    bool json = false;
};

sim::SimModel modelFrom(const std::string& path) {
    return path.empty() ? sim::defaultModel() : sim::loadModel(path);
}

int runCheckGait(const CheckArgs& a) {
    const safety::SafetyReport report = checkGaitFile(a.gaitPath, a.modelPath);
    Json out = safety::reportToJson(report);
    out["file"] = a.gaitPath;
    emit(a.json, out, safety::reportText(report));
    return report.passes() ? kExitOk : kExitFailure;
}

} // namespace

safety::SafetyReport checkGaitFile(const std::string& gaitPath, const std::string& modelPath) {
    const sim::SimModel model = modelFrom(modelPath);
    // The safety check reports out-of-range references itself, so the file is read with
    // unbounded ranges; everything else in it is still validated.
    gait::JointRanges anyRange;
    anyRange.fill(robot::JointRange{-360.0, 360.0});
    const gait::Gait gait = gait::loadGait(gaitPath, anyRange);
    return safety::checkGait(gait, model);
}

void requireSafeGait(const std::string& gaitPath, const std::string& modelPath, bool override) {
    const safety::SafetyReport report = checkGaitFile(gaitPath, modelPath);
    if (report.passes())
        return;
    std::ostringstream reasons;
    for (const safety::Finding& f : report.errors())
        reasons << (reasons.tellp() > 0 ? "; " : "") << safety::findingLine(f);
    if (!override)
        throwInputError(gaitPath, "",
                        "the gait failed the safety check, not sent to the robot (run "
                        "gaitstudio-cli check-gait for details, --override-safety to send it "
                        "anyway): " +
                            reasons.str());
    std::cerr << "warning: sending a gait that failed the safety check (--override-safety): "
              << reasons.str() << std::endl;
}

void addCheckGaitCommand(CLI::App& app, std::function<int()>& selected) {
    auto args = std::make_shared<CheckArgs>();
    CLI::App* sub = app.add_subcommand(
        "check-gait", "Check a gait in the simulator before it goes to the robot: joint ranges "
                      "and speeds, stability, torque, falls, collisions");
    sub->add_option("gait", args->gaitPath, "Gait file (JSON)")->required();
    sub->add_option("--model", args->modelPath, "Model file (default: bundled Ragno, no effects)");
    sub->add_flag("--json", args->json, "One JSON object on stdout");
    sub->callback([args, &selected] { selected = [args] { return runCheckGait(*args); }; });
}

} // namespace gs::cli
