#include "widgets/reality_gap/bench_replay_view.h"

#include "common/units.h"
#include "render/pendulum_scene.h"
#include "widgets/view3d/playback_bar.h"
#include "widgets/view3d/playback_controller.h"
#include "widgets/view3d/robot_image_view.h"
#include "widgets/view3d/robot_view.h"

#include <QCheckBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace gs::widgets {

namespace {
constexpr double kFramePeriod_s = 0.02;
constexpr const char* kAngle = "q1_1"; // the pendulum angle (deg, 0 = hanging down)
} // namespace

BenchReplayView::BenchReplayView(ViewBackend backend, QWidget* parent)
    : QWidget(parent), playback_(new PlaybackController(this)) {
    if (backend == ViewBackend::OpenGL)
        view_ = new RobotView(this);
    else
        view_ = new RobotImageView(this);
    view_->widget()->setObjectName("benchSceneView");
    view_->orbitCamera().setFollow(false);
    view_->orbitCamera().setHome(render::pendulumViewTarget(), render::kPendulumViewYaw_rad,
                                 render::kPendulumViewPitch_rad, render::kPendulumViewDistance_m);
    bar_ = new PlaybackBar(playback_, this);
    caption_ = new QLabel(this);
    caption_->setObjectName("benchViewCaption");
    ghostToggle_ = new QCheckBox(tr("Show measured ghost"), this);
    ghostToggle_->setObjectName("showMeasuredPendulum");
    ghostToggle_->setToolTip(tr("Draw the measured pendulum translucent over the simulated one"));
    ghostToggle_->setChecked(true);
    auto* top = new QHBoxLayout;
    top->setContentsMargins(6, 2, 6, 2);
    top->addWidget(caption_, 1);
    top->addWidget(ghostToggle_);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addLayout(top);
    layout->addWidget(view_->widget(), 1);
    layout->addWidget(bar_);
    connect(playback_, &PlaybackController::frameChanged, this, &BenchReplayView::showFrame);
    connect(ghostToggle_, &QCheckBox::toggled, this, [this] { showFrame(playback_->frame()); });
    clear();
}

void BenchReplayView::setExperiment(const ident::Experiment& e,
                                    const ident::BenchReplay* simulated) {
    t_s_ = e.table.t_s;
    measured_deg_ =
        e.table.has(kAngle) ? e.table.column(kAngle) : std::vector<double>(t_s_.size(), 0.0);
    torque_ = e.table.has(ident::kBenchTorqueEnable) ? e.table.column(ident::kBenchTorqueEnable)
                                                     : std::vector<double>(t_s_.size(), 1.0);
    haveReplay_ = simulated && simulated->simulated_deg.size() == t_s_.size() && !simulated->blewUp;
    shown_deg_ = haveReplay_ ? simulated->simulated_deg : measured_deg_;
    length_m_ = e.bench ? e.bench->length_m : 0.1;
    auto rec = std::make_shared<render::Recording>();
    rec->period_s = kFramePeriod_s;
    const double end = t_s_.empty() ? 0.0 : t_s_.back();
    for (int i = 0; i * kFramePeriod_s <= end + 1e-9; ++i) {
        render::PlaybackFrame f;
        f.t_s = i * kFramePeriod_s;
        rec->frames.push_back(std::move(f));
    }
    caption_->setText(haveReplay_ ? tr("<b>%1</b>: simulated pendulum, measured ghost in blue")
                                        .arg(QString::fromStdString(e.id))
                                  : tr("<b>%1</b>: measured pendulum (compare to see the model's)")
                                        .arg(QString::fromStdString(e.id)));
    playback_->setRecording(std::move(rec));
    showFrame(playback_->frame());
}

void BenchReplayView::clear() {
    t_s_.clear();
    shown_deg_.clear();
    measured_deg_.clear();
    torque_.clear();
    caption_->setText(tr("Select an experiment to replay it"));
    playback_->setRecording(nullptr);
    view_->setScene(render::pendulumScene({}), render::pendulumViewTarget()); // the bench at rest
}

int BenchReplayView::rowOfFrame(int frame) const {
    if (t_s_.empty())
        return -1;
    const double t = frame * kFramePeriod_s;
    const auto it = std::upper_bound(t_s_.begin(), t_s_.end(), t + 1e-9);
    return std::max(0, static_cast<int>(it - t_s_.begin()) - 1);
}

void BenchReplayView::showFrame(int frame) {
    const int row = rowOfFrame(frame);
    if (row < 0)
        return;
    const auto at = [row](const std::vector<double>& v, double fallback) {
        const double x = v[static_cast<size_t>(row)];
        return std::isfinite(x) ? x : fallback;
    };
    render::PendulumPose pose;
    pose.length_m = length_m_;
    pose.angle_rad = at(shown_deg_, 0.0) * kRadPerDeg;
    if (haveReplay_ && ghostToggle_->isChecked())
        pose.ghost_rad = at(measured_deg_, 0.0) * kRadPerDeg;
    pose.torqueOn = at(torque_, 1.0) > 0.5;
    view_->setScene(render::pendulumScene(pose), render::pendulumViewTarget());
}

} // namespace gs::widgets
