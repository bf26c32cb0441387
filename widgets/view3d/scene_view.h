#pragma once
// What the two 3D views share: the scene to draw, the orbit camera and a follow point.
// RobotView draws it with the GPU in a QOpenGLWidget; RobotImageView renders it headlessly
// (OSMesa) into a QImage, for the offscreen platform, tests and screenshots.
#include "render/scene.h"
#include "widgets/view3d/orbit_camera.h"

class QWidget;

namespace gs::widgets {

class SceneView {
public:
    virtual ~SceneView() = default;
    /// The scene to draw; its camera is replaced by the view's orbit camera, which follows
    /// `follow_m` when following is on.
    void setScene(render::Scene scene, const Eigen::Vector3d& follow_m) {
        scene_ = std::move(scene);
        camera_.setFollowTarget(follow_m);
        scene_.camera = camera_.camera();
        requestRepaint();
    }
    OrbitCamera& orbitCamera() { return camera_; }
    const render::Scene& scene() const { return scene_; }
    virtual QWidget* widget() = 0;
    /// The last rendering problem ("" when fine), e.g. no GL 3.3.
    virtual QString renderError() const = 0;

protected:
    void cameraChanged() {
        scene_.camera = camera_.camera();
        requestRepaint();
    }
    virtual void requestRepaint() = 0;

    render::Scene scene_;
    OrbitCamera camera_;
};

} // namespace gs::widgets
