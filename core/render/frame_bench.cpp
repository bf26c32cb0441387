#include "render/frame_bench.h"

#include "render/gl_functions.h"
#include "render/renderer.h"

#include <chrono>

namespace gs::render {

bool benchmarkAnimation(const std::vector<Scene>& scenes, int width_px, int height_px,
                        Backend backend, int frames, FrameBenchResult* result, std::string* error) {
    if (scenes.empty() || frames <= 0) {
        *error = "benchmark: no scenes or no frames to draw";
        return false;
    }
    auto context = HeadlessContext::create(backend, width_px, height_px, error);
    if (!context)
        return false;
    GlFunctions gl;
    if (!gl.load(context->getProcAddress(), error))
        return false;
    SceneRenderer renderer;
    if (!renderer.initialize(context->getProcAddress())) {
        *error = renderer.lastError();
        return false;
    }
    renderer.resize(width_px, height_px);
    const auto frame = [&](int i) {
        const bool ok = renderer.render(scenes[static_cast<size_t>(i) % scenes.size()]);
        gl.Finish();
        return ok;
    };
    bool ok = frame(0) && frame(1);
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; ok && i < frames; ++i)
        ok = frame(i);
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
    if (!ok)
        *error = renderer.lastError();
    result->frames = frames;
    result->width = width_px;
    result->height = height_px;
    result->seconds = elapsed.count();
    result->fps = elapsed.count() > 0 ? frames / elapsed.count() : 0.0;
    result->backend = backendName(backend);
    result->glRenderer = renderer.glVersion();
    renderer.release();
    return ok;
}

} // namespace gs::render
