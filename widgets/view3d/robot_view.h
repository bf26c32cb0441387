#pragma once
// The interactive 3D view: a QOpenGLWidget drawing the scene through core/render's
// SceneRenderer, with every GL function resolved by QOpenGLContext::getProcAddress.
// Does not work under QT_QPA_PLATFORM=offscreen: use RobotImageView there.
#include "render/renderer.h"
#include "widgets/view3d/scene_view.h"

#include <QOpenGLWidget>

namespace gs::widgets {

class RobotView : public QOpenGLWidget, public SceneView {
    Q_OBJECT
public:
    explicit RobotView(QWidget* parent = nullptr);
    ~RobotView() override;

    QWidget* widget() override { return this; }
    QString renderError() const override { return error_; }
    /// GL_VERSION / GL_RENDERER after the first paint.
    QString glVersion() const { return version_; }

signals:
    void glFailed(const QString& message);

protected:
    void initializeGL() override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void requestRepaint() override { update(); }

private:
    void releaseGl();

    render::SceneRenderer renderer_;
    QString error_;
    QString version_;
};

} // namespace gs::widgets
