#pragma once
// SceneRenderer's private state, shared by renderer.cpp (set-up, read-back) and
// render_passes.cpp (the per-frame passes). Internal header.
#include "render/gl_functions.h"
#include "render/gl_program.h"
#include "render/renderer.h"

#include <Eigen/Core>

namespace gs::render {

/// A vertex array with one vertex buffer (and an optional index buffer).
struct GlMesh {
    GLuint vao = 0, vbo = 0, ibo = 0;
};

struct SceneRenderer::Impl {
    GlFunctions gl;
    bool initialized = false;
    int width = 1, height = 1;
    std::string error;
    std::string version;

    GlProgram lit, flat, line, marker;
    GlMesh cube, floor, lines, markers;
    int cubeIndexCount = 0;

    bool createMeshes();
    void deleteMesh(GlMesh* mesh);
    /// Records the first pending GL error as lastError (prefixed by where); true if none.
    bool checkGlError(const char* where);

    // render_passes.cpp
    struct Frame {
        Eigen::Matrix4d view, proj, viewProj;
        Eigen::Vector3d eye;
    };
    void drawFloor(const Scene& scene, const Frame& f);
    void drawShadows(const Scene& scene, const Frame& f);
    void drawBoxes(const Scene& scene, const Frame& f, bool translucent);
    void drawOverlays(const Scene& scene, const Frame& f, bool onTop);
    void upload(const GlMesh& mesh, const std::vector<float>& data);
};

} // namespace gs::render
