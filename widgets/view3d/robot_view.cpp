#include "widgets/view3d/robot_view.h"

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QPainter>
#include <QSurfaceFormat>

namespace gs::widgets {

RobotView::RobotView(QWidget* parent) : QOpenGLWidget(parent) {
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    format.setStencilBufferSize(8);
    format.setSamples(4);
    setFormat(format);
    setMinimumSize(200, 150);
    setToolTip(tr("Drag to orbit, Shift+drag or right-drag to pan, wheel to zoom"));
}

RobotView::~RobotView() {
    releaseGl();
}

void RobotView::releaseGl() {
    if (!renderer_.isInitialized() || !context())
        return;
    makeCurrent();
    renderer_.release();
    doneCurrent();
}

void RobotView::initializeGL() {
    QOpenGLContext* ctx = context();
    const bool ok = renderer_.initialize([ctx](const char* name) -> void* {
        return reinterpret_cast<void*>(ctx->getProcAddress(name));
    });
    if (!ok) {
        error_ = QString::fromStdString(renderer_.lastError());
        emit glFailed(error_);
        return;
    }
    version_ = QString::fromStdString(renderer_.glVersion());
    connect(ctx, &QOpenGLContext::aboutToBeDestroyed, this, [this] { releaseGl(); });
}

void RobotView::paintGL() {
    if (!renderer_.isInitialized()) {
        QPainter p(this);
        p.fillRect(rect(), QColor(60, 60, 66));
        p.setPen(Qt::white);
        p.drawText(rect().adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap,
                   tr("3D view unavailable: %1").arg(error_));
        return;
    }
    const qreal dpr = devicePixelRatioF();
    renderer_.resize(int(width() * dpr), int(height() * dpr));
    if (!renderer_.render(scene_))
        error_ = QString::fromStdString(renderer_.lastError());
}

void RobotView::mousePressEvent(QMouseEvent* event) {
    camera_.mousePress(event);
}

void RobotView::mouseMoveEvent(QMouseEvent* event) {
    if (camera_.mouseMove(event, height()))
        cameraChanged();
}

void RobotView::wheelEvent(QWheelEvent* event) {
    if (camera_.wheel(event))
        cameraChanged();
}

} // namespace gs::widgets
