#include "render/renderer.h"

#include "render/geometry.h"
#include "render/renderer_impl.h"
#include "render/shaders.h"

#include <cstring>

namespace gs::render {

namespace {

void floatAttrib(const GlFunctions& gl, GLuint index, int size, int stride, int offset) {
    gl.EnableVertexAttribArray(index);
    gl.VertexAttribPointer(index, size, GL_FLOAT, GL_FALSE,
                           static_cast<GLsizei>(stride * sizeof(float)),
                           reinterpret_cast<const void*>(offset * sizeof(float)));
}

} // namespace

SceneRenderer::SceneRenderer() : d_(std::make_unique<Impl>()) {}
SceneRenderer::~SceneRenderer() = default;
SceneRenderer::SceneRenderer(SceneRenderer&&) noexcept = default;
SceneRenderer& SceneRenderer::operator=(SceneRenderer&&) noexcept = default;

bool SceneRenderer::Impl::checkGlError(const char* where) {
    const GLenum code = gl.GetError();
    if (code == GL_NO_ERROR)
        return true;
    error = std::string(where) + ": " + glErrorName(code);
    for (int i = 0; i < 16 && gl.GetError() != GL_NO_ERROR; ++i) {
    }
    return false;
}

bool SceneRenderer::Impl::createMeshes() {
    using namespace shaders;
    for (GlMesh* m : {&cube, &floor, &lines, &markers}) {
        gl.GenVertexArrays(1, &m->vao);
        gl.GenBuffers(1, &m->vbo);
    }
    const std::vector<float> v = cubeVertices();
    const std::vector<std::uint16_t> idx = cubeIndices();
    cubeIndexCount = static_cast<int>(idx.size());
    gl.BindVertexArray(cube.vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, cube.vbo);
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(float)), v.data(),
                  GL_STATIC_DRAW);
    gl.GenBuffers(1, &cube.ibo);
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, cube.ibo);
    gl.BufferData(GL_ELEMENT_ARRAY_BUFFER,
                  static_cast<GLsizeiptr>(idx.size() * sizeof(std::uint16_t)), idx.data(),
                  GL_STATIC_DRAW);
    floatAttrib(gl, kAttribPosition, 3, 6, 0);
    floatAttrib(gl, kAttribNormal, 3, 6, 3);

    gl.BindVertexArray(floor.vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, floor.vbo);
    floatAttrib(gl, kAttribPosition, 3, 3, 0);

    gl.BindVertexArray(lines.vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, lines.vbo);
    floatAttrib(gl, kAttribPosition, 3, kLineVertexFloats, 0);
    floatAttrib(gl, kAttribOther, 3, kLineVertexFloats, 3);
    floatAttrib(gl, kAttribOffset, 1, kLineVertexFloats, 6);
    floatAttrib(gl, kAttribColour, 4, kLineVertexFloats, 7);

    gl.BindVertexArray(markers.vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, markers.vbo);
    floatAttrib(gl, kAttribPosition, 3, kMarkerVertexFloats, 0);
    floatAttrib(gl, kAttribCorner, 2, kMarkerVertexFloats, 3);
    floatAttrib(gl, kAttribSize, 2, kMarkerVertexFloats, 5);
    floatAttrib(gl, kAttribColour, 4, kMarkerVertexFloats, 7);

    gl.BindVertexArray(0);
    gl.BindBuffer(GL_ARRAY_BUFFER, 0);
    return checkGlError("creating vertex buffers");
}

void SceneRenderer::Impl::deleteMesh(GlMesh* mesh) {
    if (mesh->vao != 0)
        gl.DeleteVertexArrays(1, &mesh->vao);
    for (GLuint* b : {&mesh->vbo, &mesh->ibo}) {
        if (*b != 0)
            gl.DeleteBuffers(1, b);
    }
    *mesh = GlMesh{};
}

bool SceneRenderer::initialize(const GetProcAddress& getProcAddress) {
    using namespace shaders;
    if (d_->initialized)
        release();
    Impl& d = *d_;
    d.error.clear();
    if (!d.gl.load(getProcAddress, &d.error))
        return false;
    for (int i = 0; i < 16 && d.gl.GetError() != GL_NO_ERROR; ++i) {
    }
    const auto str = [&](GLenum name) {
        const auto* s = reinterpret_cast<const char*>(d.gl.GetString(name));
        return std::string(s ? s : "?");
    };
    d.version = str(GL_VERSION) + " (" + str(GL_RENDERER) + ")";
    GLint major = 0, minor = 0;
    d.gl.GetIntegerv(GL_MAJOR_VERSION, &major);
    d.gl.GetIntegerv(GL_MINOR_VERSION, &minor);
    d.gl.GetError(); // GL_MAJOR_VERSION is unknown before 3.0
    if (major < 3 || (major == 3 && minor < 3)) {
        d.error =
            "the scene renderer needs OpenGL 3.3 (core or compatibility); context has " + d.version;
        return false;
    }
    const bool ok =
        d.lit.build(d.gl, "lit", kLitVertex, kLitFragment,
                    {{kAttribPosition, "a_position"}, {kAttribNormal, "a_normal"}}, &d.error) &&
        d.flat.build(d.gl, "flat", kFlatVertex, kFlatFragment, {{kAttribPosition, "a_position"}},
                     &d.error) &&
        d.line.build(d.gl, "line", kLineVertex, kLineFragment,
                     {{kAttribPosition, "a_position"},
                      {kAttribOther, "a_other"},
                      {kAttribOffset, "a_offset"},
                      {kAttribColour, "a_colour"}},
                     &d.error) &&
        d.marker.build(d.gl, "marker", kMarkerVertex, kMarkerFragment,
                       {{kAttribPosition, "a_position"},
                        {kAttribCorner, "a_corner"},
                        {kAttribSize, "a_size"},
                        {kAttribColour, "a_colour"}},
                       &d.error) &&
        d.createMeshes();
    if (!ok) {
        d.initialized = true; // so release() deletes what was made
        release();
        return false;
    }
    d.initialized = true;
    return true;
}

bool SceneRenderer::isInitialized() const {
    return d_->initialized;
}

void SceneRenderer::resize(int width_px, int height_px) {
    d_->width = width_px > 0 ? width_px : 1;
    d_->height = height_px > 0 ? height_px : 1;
}

std::vector<std::uint8_t> SceneRenderer::readPixelsRGBA(int width_px, int height_px) {
    Impl& d = *d_;
    if (!d.initialized || width_px <= 0 || height_px <= 0) {
        d.error = "readPixelsRGBA: renderer not initialised or empty size";
        return {};
    }
    const std::size_t row = static_cast<std::size_t>(width_px) * 4;
    std::vector<std::uint8_t> bottomUp(row * static_cast<std::size_t>(height_px));
    d.gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
    d.gl.ReadPixels(0, 0, width_px, height_px, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
    if (!d.checkGlError("glReadPixels"))
        return {};
    std::vector<std::uint8_t> topDown(bottomUp.size());
    for (int y = 0; y < height_px; ++y) {
        std::memcpy(topDown.data() + static_cast<std::size_t>(y) * row,
                    bottomUp.data() + static_cast<std::size_t>(height_px - 1 - y) * row, row);
    }
    return topDown;
}

void SceneRenderer::release() {
    Impl& d = *d_;
    if (!d.initialized)
        return;
    for (GlProgram* p : {&d.lit, &d.flat, &d.line, &d.marker})
        p->release(d.gl);
    for (GlMesh* m : {&d.cube, &d.floor, &d.lines, &d.markers})
        d.deleteMesh(m);
    d.initialized = false;
}

std::string SceneRenderer::lastError() const {
    return d_->error;
}

std::string SceneRenderer::glVersion() const {
    return d_->version;
}

} // namespace gs::render
