#pragma once
// The workbench's 3D replay of one experiment: the simulated robot (the replay's channels;
// the commanded pose before a comparison) with the measured robot as a translucent ghost over
// it, both posed by forward kinematics, and a "Show measured ghost" toggle.
#include "ident/replay.h"
#include "widgets/view3d/robot_view_panel.h"

#include <QWidget>

class QCheckBox;

namespace gs::widgets {

class ExperimentReplayView : public QWidget {
    Q_OBJECT
public:
    explicit ExperimentReplayView(ViewBackend backend, QWidget* parent = nullptr);

    /// Shows `experiment`; `simulated` (optional) is its replay in the model.
    void setExperiment(const robot::RobotDescription& robot, const ident::Experiment& experiment,
                       const ident::ExperimentReplay* simulated);
    void clear();

    RobotViewPanel* robotView() const { return view_; }
    QCheckBox* ghostToggle() const { return ghostToggle_; }
    const render::RecordingPtr& measured() const { return measured_; }

private:
    void applyGhost();

    RobotViewPanel* view_;
    QCheckBox* ghostToggle_;
    render::RecordingPtr measured_;
};

} // namespace gs::widgets
