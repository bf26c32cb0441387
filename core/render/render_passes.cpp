// SceneRenderer::render and its passes, in drawing order: floor (writes depth, stencil = 1),
// grid lines, planar shadows (only where stencil = 1, each pixel darkened once), opaque boxes,
// depth-tested lines and markers, translucent boxes back to front, on-top lines and markers.
#include "render/geometry.h"
#include "render/renderer_impl.h"

#include <algorithm>

namespace gs::render {

namespace {

void setMatrix(const GlFunctions& gl, GLint location, const Eigen::Matrix4d& m) {
    const Eigen::Matrix4f f = m.cast<float>();
    gl.UniformMatrix4fv(location, 1, GL_FALSE, f.data());
}

void setColour(const GlFunctions& gl, GLint location, const Rgba& c, float alphaScale = 1.0f) {
    gl.Uniform4f(location, c.r, c.g, c.b, c.a * alphaScale);
}

bool isTranslucent(const Box& box) {
    return box.ghost || box.colour.a < 1.0f;
}

Eigen::Vector3d toLightUnit(const Light& light) {
    const double n = light.toLight.norm();
    return n > 1e-12 ? Eigen::Vector3d(light.toLight / n) : Eigen::Vector3d::UnitZ();
}

} // namespace

void SceneRenderer::Impl::upload(const GlMesh& mesh, const std::vector<float>& data) {
    gl.BindBuffer(GL_ARRAY_BUFFER, mesh.vbo);
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)),
                  data.data(), GL_STREAM_DRAW);
}

void SceneRenderer::Impl::drawFloor(const Scene& scene, const Frame& f) {
    if (!scene.floor.visible)
        return;
    const FloorGeometry g = floorGeometry(scene.floor);
    gl.UseProgram(flat.id());
    setMatrix(gl, flat.uniform(gl, "u_mvp"), f.viewProj);
    const GLint colour = flat.uniform(gl, "u_colour");
    gl.BindVertexArray(floor.vao);
    upload(floor, g.xyz);

    gl.Enable(GL_STENCIL_TEST);
    gl.StencilFunc(GL_ALWAYS, 1, 0xFF);
    gl.StencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    setColour(gl, colour, scene.floor.floorColour);
    gl.DrawArrays(GL_TRIANGLES, g.quadFirst, g.quadCount);
    gl.Disable(GL_STENCIL_TEST);

    // Grid lines lie in the floor: nothing but the floor is drawn yet, so no depth test.
    gl.Disable(GL_DEPTH_TEST);
    gl.DepthMask(GL_FALSE);
    setColour(gl, colour, scene.floor.lineColour);
    gl.DrawArrays(GL_LINES, g.minorFirst, g.minorCount);
    setColour(gl, colour, scene.floor.majorLineColour);
    gl.DrawArrays(GL_LINES, g.majorFirst, g.majorCount);
    gl.DepthMask(GL_TRUE);
    gl.Enable(GL_DEPTH_TEST);
}

void SceneRenderer::Impl::drawShadows(const Scene& scene, const Frame& f) {
    const Eigen::Vector3d toLight = toLightUnit(scene.light);
    if (!scene.light.shadows || !scene.floor.visible || !(toLight.z() > 0.02))
        return;
    const Eigen::Matrix4d shadowViewProj = f.viewProj * planarShadowMatrix(toLight);
    gl.UseProgram(flat.id());
    const GLint mvp = flat.uniform(gl, "u_mvp");
    setColour(gl, flat.uniform(gl, "u_colour"), scene.light.shadowColour);
    gl.BindVertexArray(cube.vao);
    gl.Disable(GL_DEPTH_TEST);
    gl.DepthMask(GL_FALSE);
    gl.Enable(GL_BLEND);
    gl.Enable(GL_STENCIL_TEST);
    gl.StencilFunc(GL_EQUAL, 1, 0xFF);
    gl.StencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    for (const Box& box : scene.boxes) {
        if (!box.castsShadow || isTranslucent(box))
            continue;
        setMatrix(gl, mvp, shadowViewProj * boxModel(box));
        gl.DrawElements(GL_TRIANGLES, cubeIndexCount, GL_UNSIGNED_SHORT, nullptr);
    }
    gl.Disable(GL_STENCIL_TEST);
    gl.Disable(GL_BLEND);
    gl.DepthMask(GL_TRUE);
    gl.Enable(GL_DEPTH_TEST);
}

void SceneRenderer::Impl::drawBoxes(const Scene& scene, const Frame& f, bool translucent) {
    std::vector<const Box*> boxes;
    for (const Box& box : scene.boxes) {
        if (isTranslucent(box) == translucent)
            boxes.push_back(&box);
    }
    if (boxes.empty())
        return;
    if (translucent) {
        const auto distance = [&](const Box* b) { return (b->pose.translation() - f.eye).norm(); };
        std::stable_sort(boxes.begin(), boxes.end(),
                         [&](const Box* a, const Box* b) { return distance(a) > distance(b); });
        gl.Enable(GL_BLEND);
        gl.DepthMask(GL_FALSE);
    }
    gl.UseProgram(lit.id());
    setMatrix(gl, lit.uniform(gl, "u_viewProj"), f.viewProj);
    const Eigen::Vector3f toLight = toLightUnit(scene.light).cast<float>();
    gl.Uniform3f(lit.uniform(gl, "u_toLight"), toLight.x(), toLight.y(), toLight.z());
    gl.Uniform3f(lit.uniform(gl, "u_eye"), static_cast<float>(f.eye.x()),
                 static_cast<float>(f.eye.y()), static_cast<float>(f.eye.z()));
    gl.Uniform1f(lit.uniform(gl, "u_ambient"), scene.light.ambient);
    gl.Uniform1f(lit.uniform(gl, "u_diffuse"), scene.light.diffuse);
    const GLint model = lit.uniform(gl, "u_model");
    const GLint normalMatrix = lit.uniform(gl, "u_normalMatrix");
    const GLint colour = lit.uniform(gl, "u_colour");
    gl.BindVertexArray(cube.vao);
    gl.Enable(GL_CULL_FACE);
    for (const Box* box : boxes) {
        setMatrix(gl, model, boxModel(*box));
        // Face normals are axis-aligned, so R * S^-1 * n points along R * n: R suffices.
        const Eigen::Matrix3f r = box->pose.linear().cast<float>();
        gl.UniformMatrix3fv(normalMatrix, 1, GL_FALSE, r.data());
        setColour(gl, colour, box->colour, box->ghost ? kGhostAlpha : 1.0f);
        gl.DrawElements(GL_TRIANGLES, cubeIndexCount, GL_UNSIGNED_SHORT, nullptr);
    }
    gl.Disable(GL_CULL_FACE);
    gl.Disable(GL_BLEND);
    gl.DepthMask(GL_TRUE);
}

void SceneRenderer::Impl::drawOverlays(const Scene& scene, const Frame& f, bool onTop) {
    std::vector<float> lineData, markerData;
    for (const LineStrip& strip : scene.lines) {
        if (strip.onTop == onTop)
            appendLineStrip(strip, &lineData, &markerData);
    }
    for (const Marker& m : scene.markers) {
        if (m.onTop == onTop)
            appendMarker(m.position_m, m.colour, m.diameter_px,
                         std::clamp(0.15f * m.diameter_px, 1.0f, 3.0f), &markerData);
    }
    if (lineData.empty() && markerData.empty())
        return;
    if (onTop)
        gl.Disable(GL_DEPTH_TEST);
    gl.Enable(GL_BLEND);
    const auto w = static_cast<float>(width), h = static_cast<float>(height);
    for (const GlProgram* p : {&line, &marker}) {
        const std::vector<float>& data = p == &line ? lineData : markerData;
        if (data.empty())
            continue;
        const GlMesh& mesh = p == &line ? lines : markers;
        gl.UseProgram(p->id());
        setMatrix(gl, p->uniform(gl, "u_view"), f.view);
        setMatrix(gl, p->uniform(gl, "u_proj"), f.proj);
        gl.Uniform2f(p->uniform(gl, "u_viewport"), w, h);
        gl.BindVertexArray(mesh.vao);
        upload(mesh, data);
        gl.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(data.size() / kLineVertexFloats));
    }
    gl.Disable(GL_BLEND);
    gl.Enable(GL_DEPTH_TEST);
}

bool SceneRenderer::render(const Scene& scene) {
    Impl& d = *d_;
    if (!d.initialized) {
        d.error = "render: renderer not initialised";
        return false;
    }
    d.error.clear();
    const GlFunctions& gl = d.gl;
    for (int i = 0; i < 16 && gl.GetError() != GL_NO_ERROR; ++i) {
    }
    static_assert(kLineVertexFloats == kMarkerVertexFloats);

    Impl::Frame f;
    const double aspect = static_cast<double>(d.width) / d.height;
    const Camera& cam = scene.camera;
    f.view = lookAt(cam.eye_m, cam.target_m, cam.up);
    f.proj = projectionMatrix(cam, aspect);
    f.viewProj = f.proj * f.view;
    f.eye = cam.eye_m;

    gl.Viewport(0, 0, d.width, d.height);
    gl.Disable(GL_SCISSOR_TEST);
    gl.Disable(GL_CULL_FACE);
    gl.Disable(GL_BLEND);
    gl.Disable(GL_STENCIL_TEST);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl.DepthMask(GL_TRUE);
    gl.StencilMask(0xFF);
    gl.FrontFace(GL_CCW);
    gl.CullFace(GL_BACK);
    // "Over" for colour and alpha, so an opaque background stays opaque under shadows.
    gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    const Rgba& bg = scene.background;
    gl.ClearColor(bg.r, bg.g, bg.b, bg.a);
    gl.ClearDepth(1.0);
    gl.ClearStencil(0);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LEQUAL);

    d.drawFloor(scene, f);
    d.drawShadows(scene, f);
    d.drawBoxes(scene, f, false);
    d.drawOverlays(scene, f, false);
    d.drawBoxes(scene, f, true);
    d.drawOverlays(scene, f, true);

    gl.Disable(GL_DEPTH_TEST);
    gl.BindVertexArray(0);
    gl.BindBuffer(GL_ARRAY_BUFFER, 0);
    gl.UseProgram(0);
    return d.checkGlError("render");
}

} // namespace gs::render
