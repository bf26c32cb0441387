#pragma once
// The workbench's 3D replay of a bench experiment (setup bench): the servo bench's pendulum
// (render/pendulum_scene.h) at the simulated angle of the bench model's replay (the measured
// angle before a comparison), the measured pendulum as a translucent ghost over it, the
// servo green while its torque is on; played with the 3D views' playback bar.
#include "ident/bench_compare.h"
#include "widgets/view3d/robot_view_panel.h"

#include <QWidget>

class QCheckBox;
class QLabel;

namespace gs::widgets {

class PlaybackBar;
class PlaybackController;
class SceneView;

class BenchReplayView : public QWidget {
    Q_OBJECT
public:
    explicit BenchReplayView(ViewBackend backend, QWidget* parent = nullptr);

    /// Shows a bench experiment; `simulated` (optional) is its replay in the bench model.
    void setExperiment(const ident::Experiment& experiment, const ident::BenchReplay* simulated);
    void clear();

    SceneView* view() const { return view_; }
    PlaybackController* playback() const { return playback_; }
    QCheckBox* ghostToggle() const { return ghostToggle_; }
    /// The frame's sample row of the experiment (-1 when nothing is shown).
    int rowOfFrame(int frame) const;

private:
    void showFrame(int frame);

    SceneView* view_ = nullptr;
    PlaybackController* playback_;
    PlaybackBar* bar_;
    QLabel* caption_;
    QCheckBox* ghostToggle_;
    double length_m_ = 0.1;
    std::vector<double> t_s_, shown_deg_, measured_deg_, torque_;
    bool haveReplay_ = false;
};

} // namespace gs::widgets
