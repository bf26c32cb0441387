// gaitstudio-cli render --gait G.json --time T --out shot.png [--size WxH] [--camera NAME]
//                       [--model MODEL.json] [--backend auto|osmesa|egl] [--json]
// gaitstudio-cli render --bench [--gait G.json] [--size WxH] [--frames N] [--json]
#include "cli_output.h"
#include "common/error.h"
#include "common/resources.h"
#include "evaluation/gait_evaluator.h"
#include "gait/gait_file.h"
#include "render/camera_presets.h"
#include "render/frame_bench.h"
#include "render/png.h"
#include "render/robot_scene.h"
#include "sim/model.h"

#include <cmath>
#include <regex>
#include <sstream>

namespace gs::cli {

namespace {

struct RenderArgs {
    std::string gaitPath;
    std::string modelPath;
    std::string outPath;
    std::string size;
    std::string camera; // "": default for a still, follow for the bench
    std::string backend = "auto";
    double time_s = 1.6;
    int frames = 120;
    bool bench = false;
    bool json = false;
};

constexpr double kBenchFrameRate_hz = 30.0;
constexpr int kMaxBenchTrajectoryFrames = 300; // longer benches cycle through these

struct Size {
    int width = 0, height = 0;
};

Size parseSize(const std::string& text, Size fallback) {
    if (text.empty())
        return fallback;
    std::smatch m;
    static const std::regex pattern(R"(([0-9]{1,5})x([0-9]{1,5}))");
    if (!std::regex_match(text, m, pattern))
        throwInputError("", "--size", "must be WIDTHxHEIGHT in pixels, e.g. 800x600", text);
    const Size s{std::stoi(m[1]), std::stoi(m[2])};
    if (s.width < 16 || s.height < 16 || s.width > 8192 || s.height > 8192)
        throwInputError("", "--size", "width and height must be 16..8192 pixels", text);
    return s;
}

std::vector<render::Backend> backendsToTry(const std::string& name) {
    if (name == "auto")
        return {render::Backend::OSMesa, render::Backend::EGL};
    if (name == "osmesa")
        return {render::Backend::OSMesa};
    if (name == "egl")
        return {render::Backend::EGL};
    throwInputError("", "--backend", "must be auto, osmesa or egl", name);
}

std::string joined(const std::vector<std::string>& names) {
    std::string s;
    for (const std::string& n : names)
        s += (s.empty() ? "" : ", ") + n;
    return s;
}

render::Camera presetOrThrow(const std::string& name, const Eigen::Vector3d& robot_m,
                             const Eigen::Vector3d& start_m) {
    const auto camera = render::cameraPreset(name, robot_m, start_m);
    if (!camera)
        throwInputError("", "--camera",
                        "unknown camera; one of " + joined(render::cameraPresetNames()), name);
    return *camera;
}

struct Walk {
    sim::SimModel model;
    gait::Gait gait;
    render::Recording recording;
};

Walk walk(const std::string& gaitPath, const std::string& modelPath, double duration_s,
          double framePeriod_s) {
    Walk w{modelPath.empty() ? sim::defaultModel() : sim::loadModel(modelPath), {}, {}};
    w.gait = gait::loadGait(gaitPath, w.model.robot.range_deg);
    evaluation::GaitEvaluator evaluator(w.model);
    w.recording = render::recordGait(evaluator, w.gait, duration_s, framePeriod_s);
    return w;
}

int runStill(const RenderArgs& a) {
    if (a.gaitPath.empty())
        throwInputError("", "--gait", "a gait file is required (or --bench)");
    if (a.outPath.empty())
        throwInputError("", "--out", "an output PNG path is required");
    if (!(a.time_s >= 0) || !std::isfinite(a.time_s))
        throwInputError("", "--time", "must be zero or a positive number of seconds",
                        std::to_string(a.time_s));
    if (a.time_s > 600)
        throwInputError("", "--time", "at most 600 s", std::to_string(a.time_s));
    const Size size = parseSize(a.size, {800, 600});
    const std::vector<render::Backend> backends = backendsToTry(a.backend);
    const std::string cameraName = a.camera.empty() ? "default" : a.camera;
    presetOrThrow(cameraName, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()); // before walking

    const Walk w = walk(a.gaitPath, a.modelPath, a.time_s, 0.02);
    const render::Recording& rec = w.recording;
    const render::PlaybackFrame& last = rec.frames.back();
    const render::Camera camera =
        presetOrThrow(cameraName, last.centreOfMass_m, rec.frames.front().centreOfMass_m);
    const render::Scene scene = render::buildScene(rec, static_cast<int>(rec.frames.size()) - 1,
                                                   render::SceneOptions{}, camera);
    render::Image image{size.width, size.height, {}};
    std::string error, backendUsed;
    for (render::Backend b : backends) {
        std::string message;
        image.rgba = render::renderToImage(scene, size.width, size.height, b, &message);
        if (!image.rgba.empty()) {
            backendUsed = render::backendName(b);
            break;
        }
        error += (error.empty() ? "" : "; ") + message;
    }
    if (image.rgba.empty())
        throw std::runtime_error("cannot render headlessly: " + error);
    if (!render::writePng(a.outPath, image, &error))
        throwInputError("", "--out", error);
    const Json out = {
        {"out", a.outPath},      {"width", size.width},    {"height", size.height},
        {"camera", cameraName},  {"time_s", last.t_s},     {"gait", w.gait.name},
        {"model", w.model.name}, {"backend", backendUsed}, {"distance_m", rec.run.distance_m}};
    std::ostringstream h;
    h.precision(4);
    h << "wrote " << a.outPath << " (" << size.width << "x" << size.height << ", camera "
      << cameraName << ", " << w.gait.name << " at t = " << last.t_s << " s, " << backendUsed
      << ")\n";
    emit(a.json, out, h.str());
    return kExitOk;
}

int runBench(const RenderArgs& a) {
    if (a.frames <= 0 || a.frames > 100000)
        throwInputError("", "--frames", "must be 1..100000", std::to_string(a.frames));
    const Size size = parseSize(a.size, {1280, 720});
    const std::vector<render::Backend> backends = backendsToTry(a.backend);
    const std::string cameraName = a.camera.empty() ? "follow" : a.camera;
    presetOrThrow(cameraName, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    const int trajectoryFrames = std::min(a.frames, kMaxBenchTrajectoryFrames);
    const Walk w =
        walk(a.gaitPath.empty() ? resourcePath("gaits/hand-tripod.json") : a.gaitPath, a.modelPath,
             trajectoryFrames / kBenchFrameRate_hz, 1.0 / kBenchFrameRate_hz);
    std::vector<render::Scene> scenes;
    const Eigen::Vector3d start = w.recording.frames.front().centreOfMass_m;
    for (int i = 0; i < static_cast<int>(w.recording.frames.size()); ++i) {
        const render::Camera camera =
            presetOrThrow(cameraName, w.recording.frames[i].centreOfMass_m, start);
        scenes.push_back(render::buildScene(w.recording, i, render::SceneOptions{}, camera));
    }
    render::FrameBenchResult r;
    std::string error;
    bool ok = false;
    for (render::Backend b : backends) {
        std::string message;
        ok = render::benchmarkAnimation(scenes, size.width, size.height, b, a.frames, &r, &message);
        if (ok)
            break;
        error += (error.empty() ? "" : "; ") + message;
    }
    if (!ok)
        throw std::runtime_error("render benchmark failed: " + error);
    const Json out = {{"fps", r.fps},
                      {"frames", r.frames},
                      {"seconds", r.seconds},
                      {"width", r.width},
                      {"height", r.height},
                      {"backend", r.backend},
                      {"gl_renderer", r.glRenderer}};
    std::ostringstream h;
    h.precision(4);
    h << "rendered " << r.frames << " frames of " << w.gait.name << " at " << r.width << "x"
      << r.height << " in " << r.seconds << " s: " << r.fps << " fps\n"
      << "  " << r.backend << ", " << r.glRenderer << "\n";
    emit(a.json, out, h.str());
    return kExitOk;
}

} // namespace

void addRenderCommand(CLI::App& app, std::function<int()>& selected) {
    auto args = std::make_shared<RenderArgs>();
    CLI::App* sub = app.add_subcommand(
        "render", "Render the walking robot headlessly to a PNG, or time the renderer (--bench)");
    sub->add_option("--gait", args->gaitPath, "Gait file (JSON)");
    sub->add_option("--time", args->time_s, "Simulated time of the picture in seconds (1.6)");
    sub->add_option("--out", args->outPath, "PNG file to write");
    sub->add_option("--size", args->size, "WIDTHxHEIGHT in pixels (800x600; bench 1280x720)");
    sub->add_option("--camera", args->camera,
                    "Camera: " + joined(render::cameraPresetNames()) + " (default; bench: follow)");
    sub->add_option("--model", args->modelPath, "Model file (default: bundled Ragno, no effects)");
    sub->add_option("--backend", args->backend, "Headless GL: auto, osmesa or egl (auto)");
    sub->add_flag("--bench", args->bench, "Time the renderer over a walking animation");
    sub->add_option("--frames", args->frames, "Frames to draw with --bench (120)");
    sub->add_flag("--json", args->json, "One JSON object on stdout");
    sub->callback([args, &selected] {
        selected = [args] { return args->bench ? runBench(*args) : runStill(*args); };
    });
}

} // namespace gs::cli
