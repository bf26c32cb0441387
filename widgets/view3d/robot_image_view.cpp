#include "widgets/view3d/robot_image_view.h"

#include "render/headless.h"
#include "render/renderer.h"

#include <QMouseEvent>
#include <QPainter>

namespace gs::widgets {

HeadlessSceneRenderer::HeadlessSceneRenderer() = default;
HeadlessSceneRenderer::~HeadlessSceneRenderer() {
    if (context_ && renderer_ && context_->makeCurrent())
        renderer_->release();
}

QImage HeadlessSceneRenderer::render(const render::Scene& scene, int w, int h) {
    if (w <= 0 || h <= 0)
        return {};
    if (!context_ || context_->width() != w || context_->height() != h) {
        if (context_ && renderer_ && context_->makeCurrent())
            renderer_->release();
        renderer_.reset();
        context_.reset();
        std::string why;
        context_ = render::HeadlessContext::create(render::Backend::OSMesa, w, h, &why);
        if (!context_) {
            std::string eglWhy;
            context_ = render::HeadlessContext::create(render::Backend::EGL, w, h, &eglWhy);
            if (!context_) {
                error_ = QString::fromStdString("no headless GL: " + why + "; " + eglWhy);
                return {};
            }
        }
        renderer_ = std::make_unique<render::SceneRenderer>();
        if (!renderer_->initialize(context_->getProcAddress())) {
            error_ = QString::fromStdString(renderer_->lastError());
            renderer_.reset();
            return {};
        }
    }
    if (!renderer_ || !context_->makeCurrent())
        return {};
    renderer_->resize(w, h);
    if (!renderer_->render(scene)) {
        error_ = QString::fromStdString(renderer_->lastError());
        return {};
    }
    const std::vector<std::uint8_t> rgba = renderer_->readPixelsRGBA(w, h);
    context_->doneCurrent();
    if (rgba.size() != size_t(w) * size_t(h) * 4)
        return {};
    error_.clear();
    return QImage(rgba.data(), w, h, w * 4, QImage::Format_RGBA8888).copy();
}

RobotImageView::RobotImageView(QWidget* parent) : QWidget(parent) {
    setMinimumSize(200, 150);
    setAttribute(Qt::WA_OpaquePaintEvent);
    setToolTip(tr("Drag to orbit, Shift+drag or right-drag to pan, wheel to zoom"));
}

RobotImageView::~RobotImageView() = default;

QImage RobotImageView::renderImage() {
    const qreal dpr = devicePixelRatioF();
    QImage image = renderer_.render(scene_, int(width() * dpr), int(height() * dpr));
    image.setDevicePixelRatio(dpr);
    return image;
}

void RobotImageView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    const QImage image = renderImage();
    if (image.isNull()) {
        p.fillRect(rect(), QColor(60, 60, 66));
        p.setPen(Qt::white);
        p.drawText(rect().adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap,
                   tr("3D view unavailable: %1").arg(renderer_.error()));
        return;
    }
    p.drawImage(QPoint(0, 0), image);
}

void RobotImageView::mousePressEvent(QMouseEvent* event) {
    camera_.mousePress(event);
}

void RobotImageView::mouseMoveEvent(QMouseEvent* event) {
    if (camera_.mouseMove(event, height()))
        cameraChanged();
}

void RobotImageView::wheelEvent(QWheelEvent* event) {
    if (camera_.wheel(event))
        cameraChanged();
}

} // namespace gs::widgets
