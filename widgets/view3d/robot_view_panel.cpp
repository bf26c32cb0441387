#include "widgets/view3d/robot_view_panel.h"

#include "widgets/view3d/playback_bar.h"
#include "widgets/view3d/playback_controller.h"
#include "widgets/view3d/robot_image_view.h"
#include "widgets/view3d/robot_view.h"

#include <QGuiApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QToolButton>
#include <QVBoxLayout>

namespace gs::widgets {

ViewBackend defaultViewBackend() {
    const QString platform = QGuiApplication::platformName();
    return platform == "offscreen" || platform == "minimal" ? ViewBackend::Headless
                                                            : ViewBackend::OpenGL;
}

RobotViewPanel::RobotViewPanel(ViewBackend backend, QWidget* parent)
    : QWidget(parent), playback_(new PlaybackController(this)) {
    if (backend == ViewBackend::OpenGL)
        view_ = new RobotView(this);
    else
        view_ = new RobotImageView(this);
    view_->widget()->setObjectName("sceneView");
    bar_ = new PlaybackBar(playback_, this);
    caption_ = new QLabel(this);
    caption_->setObjectName("viewCaption");
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    auto* top = new QHBoxLayout;
    top->setContentsMargins(6, 2, 6, 2);
    top->addWidget(caption_, 1);
    top->addWidget(makeToolbar());
    layout->addLayout(top);
    layout->addWidget(view_->widget(), 1);
    layout->addWidget(bar_);
    connect(playback_, &PlaybackController::frameChanged, this, &RobotViewPanel::showFrame);
}

QWidget* RobotViewPanel::makeToolbar() {
    auto* box = new QWidget(this);
    auto* row = new QHBoxLayout(box);
    row->setContentsMargins(0, 0, 0, 0);
    row->setSpacing(2);
    auto toggle = [&](const QString& text, const QString& tip, bool on, auto apply) {
        auto* b = new QToolButton(box);
        b->setText(text);
        b->setToolTip(tip);
        b->setCheckable(true);
        b->setChecked(on);
        b->setAutoRaise(true);
        connect(b, &QToolButton::toggled, this, [this, apply](bool checked) {
            apply(checked);
            showFrame(playback_->frame());
        });
        row->addWidget(b);
    };
    toggle(tr("Shadows"), tr("Planar shadows on the floor"), options_.shadows,
           [this](bool c) { options_.shadows = c; });
    toggle(tr("Contacts"), tr("Markers where feet touch the floor"), options_.contacts,
           [this](bool c) { options_.contacts = c; });
    toggle(tr("Support"), tr("Support polygon of the feet on the floor"), options_.supportPolygon,
           [this](bool c) { options_.supportPolygon = c; });
    toggle(tr("CoM"), tr("Centre of mass projected on the floor"), options_.centreOfMass,
           [this](bool c) { options_.centreOfMass = c; });
    toggle(tr("Trails"), tr("Foot trails over the last second"), options_.trails,
           [this](bool c) { options_.trails = c; });
    toggle(tr("Follow"), tr("Camera follows the robot"), view_->orbitCamera().follow(),
           [this](bool c) { view_->orbitCamera().setFollow(c); });
    auto* reset = new QToolButton(box);
    reset->setText(tr("Reset view"));
    reset->setToolTip(tr("Back to the default camera"));
    reset->setAutoRaise(true);
    connect(reset, &QToolButton::clicked, this, [this] {
        view_->orbitCamera().reset();
        showFrame(playback_->frame());
    });
    row->addWidget(reset);
    return box;
}

void RobotViewPanel::setCaption(const QString& text) {
    caption_->setText(text);
}

void RobotViewPanel::setRecording(render::RecordingPtr recording) {
    playback_->setRecording(std::move(recording));
}

void RobotViewPanel::setGhost(render::RecordingPtr ghost) {
    ghost_ = std::move(ghost);
    showFrame(playback_->frame());
}

void RobotViewPanel::showFrame(int frame) {
    const render::RecordingPtr& rec = playback_->recording();
    if (!rec || rec->empty())
        return;
    const render::PlaybackFrame& f = rec->frames[std::clamp(frame, 0, int(rec->frames.size()) - 1)];
    view_->setScene(
        render::buildScene(*rec, frame, options_, view_->orbitCamera().camera(), ghost_.get()),
        f.centreOfMass_m);
}

} // namespace gs::widgets
