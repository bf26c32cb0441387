#pragma once
// Off-screen GL contexts for the scene renderer: OSMesa (renders into a client buffer) and
// EGL on Mesa's surfaceless platform (no window system, renders into an FBO this class makes).
// Upstream Mesa dropped OSMesa in 25.1: EGL is the one that stays.
#include "render/proc_address.h"
#include "render/scene.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace gs::render {

enum class Backend { OSMesa, EGL };
/// GL 3.3 core (the default) or a compatibility-profile context (what a QOpenGLWidget with
/// Qt's default surface format gets), so tests can check the renderer in both.
enum class Profile { Core, Compatibility };

const char* backendName(Backend backend); ///< "osmesa", "egl"

class HeadlessContext {
public:
    /// A w × h RGBA8 colour buffer with 24-bit depth and 8-bit stencil, made current on
    /// success. nullptr with *error set when the backend is not available.
    static std::unique_ptr<HeadlessContext> create(Backend backend, int width_px, int height_px,
                                                   std::string* error,
                                                   Profile profile = Profile::Core);
    virtual ~HeadlessContext();
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;

    /// Makes the context current on this thread with its colour buffer bound for drawing.
    virtual bool makeCurrent() = 0;
    virtual void doneCurrent() = 0;
    /// Resolves GL functions of this context (for SceneRenderer::initialize).
    virtual GetProcAddress getProcAddress() const = 0;

    Backend backend() const { return backend_; }
    int width() const { return width_; }
    int height() const { return height_; }

protected:
    HeadlessContext(Backend backend, int width_px, int height_px)
        : backend_(backend), width_(width_px), height_(height_px) {}

private:
    Backend backend_;
    int width_, height_;
};

/// One frame of the scene as top-down RGBA8 rows (w * h * 4 bytes); empty with *error set on
/// failure.
std::vector<std::uint8_t> renderToImage(const Scene& scene, int width_px, int height_px,
                                        Backend backend, std::string* error);

/// Renders `frames` frames (after two warm-up frames), each followed by glFinish, and returns
/// frames per second; 0 with *error set on failure.
double benchmarkFramesPerSecond(const Scene& scene, int width_px, int height_px, Backend backend,
                                int frames, std::string* error = nullptr);

} // namespace gs::render
