#include "render/headless.h"

#include "render/gl_functions.h"
#include "render/headless_backends.h"
#include "render/renderer.h"

#include <chrono>

namespace gs::render {

namespace {

void setError(std::string* error, const std::string& message) {
    if (error)
        *error = message;
}

} // namespace

const char* backendName(Backend backend) {
    return backend == Backend::OSMesa ? "osmesa" : "egl";
}

HeadlessContext::~HeadlessContext() = default;

std::unique_ptr<HeadlessContext> HeadlessContext::create(Backend backend, int width_px,
                                                         int height_px, std::string* error,
                                                         Profile profile) {
    if (width_px <= 0 || height_px <= 0 || width_px > 16384 || height_px > 16384) {
        setError(error, "headless context: bad size " + std::to_string(width_px) + "x" +
                            std::to_string(height_px));
        return nullptr;
    }
    std::string message;
    auto context = backend == Backend::OSMesa
                       ? detail::createOsMesaContext(width_px, height_px, profile, &message)
                       : detail::createEglContext(width_px, height_px, profile, &message);
    if (!context)
        setError(error, std::string(backendName(backend)) + ": " + message);
    return context;
}

std::vector<std::uint8_t> renderToImage(const Scene& scene, int width_px, int height_px,
                                        Backend backend, std::string* error) {
    auto context = HeadlessContext::create(backend, width_px, height_px, error);
    if (!context)
        return {};
    SceneRenderer renderer;
    std::vector<std::uint8_t> pixels;
    if (renderer.initialize(context->getProcAddress())) {
        renderer.resize(width_px, height_px);
        if (renderer.render(scene))
            pixels = renderer.readPixelsRGBA(width_px, height_px);
        renderer.release();
    }
    if (pixels.empty())
        setError(error, renderer.lastError());
    return pixels;
}

double benchmarkFramesPerSecond(const Scene& scene, int width_px, int height_px, Backend backend,
                                int frames, std::string* error) {
    if (frames <= 0) {
        setError(error, "benchmark: frames must be positive");
        return 0.0;
    }
    auto context = HeadlessContext::create(backend, width_px, height_px, error);
    if (!context)
        return 0.0;
    GlFunctions gl;
    SceneRenderer renderer;
    if (!gl.load(context->getProcAddress(), error))
        return 0.0;
    if (!renderer.initialize(context->getProcAddress())) {
        setError(error, renderer.lastError());
        return 0.0;
    }
    renderer.resize(width_px, height_px);
    const auto frame = [&] {
        const bool ok = renderer.render(scene);
        gl.Finish();
        return ok;
    };
    bool ok = frame() && frame();
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; ok && i < frames; ++i)
        ok = frame();
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
    if (!ok)
        setError(error, renderer.lastError());
    renderer.release();
    if (!ok || elapsed.count() <= 0.0)
        return 0.0;
    return frames / elapsed.count();
}

} // namespace gs::render
