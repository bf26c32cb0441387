#pragma once
// The same 3D view rendered headlessly: an OSMesa context (EGL surfaceless as a fallback)
// renders the scene into a QImage that a plain QWidget paints. Works under
// QT_QPA_PLATFORM=offscreen, in tests and for `gaitstudio --screenshot`.
#include "widgets/view3d/scene_view.h"

#include <QImage>
#include <QWidget>

#include <memory>

namespace gs::render {
class HeadlessContext;
class SceneRenderer;
} // namespace gs::render

namespace gs::widgets {

class HeadlessSceneRenderer {
public:
    HeadlessSceneRenderer();
    ~HeadlessSceneRenderer();
    /// Renders `scene` at w × h pixels; a null image with error() set on failure.
    QImage render(const render::Scene& scene, int width_px, int height_px);
    QString error() const { return error_; }

private:
    std::unique_ptr<render::HeadlessContext> context_;
    std::unique_ptr<render::SceneRenderer> renderer_;
    QString error_;
};

class RobotImageView : public QWidget, public SceneView {
    Q_OBJECT
public:
    explicit RobotImageView(QWidget* parent = nullptr);
    ~RobotImageView() override;

    QWidget* widget() override { return this; }
    QString renderError() const override { return renderer_.error(); }
    /// The scene rendered now at the widget's size (what paintEvent shows).
    QImage renderImage();

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void requestRepaint() override { update(); }

private:
    HeadlessSceneRenderer renderer_;
};

} // namespace gs::widgets
