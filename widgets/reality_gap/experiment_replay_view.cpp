#include "widgets/reality_gap/experiment_replay_view.h"

#include "render/pose_recording.h"
#include "robot/kinematics.h"

#include <QCheckBox>
#include <QVBoxLayout>

namespace gs::widgets {

namespace {

render::PoseFallback fallbackFor(const robot::RobotDescription& robot, const ident::Experiment& e) {
    render::PoseFallback f;
    f.q_deg = e.table.refs_deg;
    const double height = e.setup == ident::Setup::Stand
                              ? robot.standHeight_m
                              : -robot::footPosition(robot, 0, robot::LegAngles::Zero()).z();
    f.trunk.translation() = Eigen::Vector3d(0, 0, height);
    return f;
}

} // namespace

ExperimentReplayView::ExperimentReplayView(ViewBackend backend, QWidget* parent)
    : QWidget(parent), view_(new RobotViewPanel(backend, this)) {
    ghostToggle_ = new QCheckBox(tr("Show measured ghost"), this);
    ghostToggle_->setObjectName("showMeasuredGhost");
    ghostToggle_->setToolTip(tr("Draw the measured robot translucent over the simulated one"));
    ghostToggle_->setChecked(true);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(ghostToggle_);
    layout->addWidget(view_, 1);
    connect(ghostToggle_, &QCheckBox::toggled, this, &ExperimentReplayView::applyGhost);
}

void ExperimentReplayView::setExperiment(const robot::RobotDescription& robot,
                                         const ident::Experiment& e,
                                         const ident::ExperimentReplay* simulated) {
    const render::PoseFallback fallback = fallbackFor(robot, e);
    measured_ = std::make_shared<const render::Recording>(
        render::poseRecording(robot, e.table.t_s, e.table.measured, fallback));
    const bool haveReplay = simulated && !simulated->t_s.empty() && !simulated->blewUp;
    view_->setRecording(std::make_shared<const render::Recording>(
        haveReplay ? render::poseRecording(robot, simulated->t_s, simulated->simulated, fallback)
                   : render::poseRecording(robot, e.table.t_s, {}, fallback)));
    view_->setCaption(
        tr("<b>%1</b>: %2 robot, measured ghost in blue")
            .arg(QString::fromStdString(e.id), haveReplay ? tr("simulated") : tr("commanded")));
    applyGhost();
}

void ExperimentReplayView::clear() {
    measured_.reset();
    view_->setGhost(nullptr);
    view_->setRecording(nullptr);
    view_->setCaption({});
}

void ExperimentReplayView::applyGhost() {
    view_->setGhost(ghostToggle_->isChecked() ? measured_ : nullptr);
}

} // namespace gs::widgets
