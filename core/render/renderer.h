#pragma once
// Draws a Scene with OpenGL 3.3 (core or compatibility profile) into whatever framebuffer is
// bound when render() is called: a QOpenGLWidget's, a HeadlessContext's. Every GL function is
// resolved through the GetProcAddress callback given to initialize(); there is no global
// state, so several renderers in several contexts coexist. All calls need the renderer's
// context current. Best results with a depth buffer and 8 stencil bits (the stencil keeps
// planar shadows on the floor and stops overlapping shadows from darkening twice).
#include "render/proc_address.h"
#include "render/scene.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace gs::render {

class SceneRenderer {
public:
    SceneRenderer();
    ~SceneRenderer(); ///< makes no GL call: destroying the context frees the GL objects
    SceneRenderer(const SceneRenderer&) = delete;
    SceneRenderer& operator=(const SceneRenderer&) = delete;
    SceneRenderer(SceneRenderer&&) noexcept;
    SceneRenderer& operator=(SceneRenderer&&) noexcept;

    /// Resolves the GL functions, checks for GL >= 3.3, builds programs and buffers.
    /// Returns false with lastError() set if anything is missing.
    bool initialize(const GetProcAddress& getProcAddress);
    bool isInitialized() const;
    /// The viewport render() draws into, in framebuffer pixels.
    void resize(int width_px, int height_px);
    /// Draws the scene. Returns false (lastError() says why) if not initialised or GL failed.
    bool render(const Scene& scene);
    /// RGBA8 of the bound framebuffer's lower-left width × height pixels, top row first.
    std::vector<std::uint8_t> readPixelsRGBA(int width_px, int height_px);
    /// Deletes the GL objects (context must be current). initialize() may be called again.
    void release();

    std::string lastError() const;
    /// GL_VERSION and GL_RENDERER of the context, after initialize().
    std::string glVersion() const;

private:
    struct Impl;
    std::unique_ptr<Impl> d_;
};

} // namespace gs::render
