#pragma once
// The gait panel: rule switches, cycle length and steps, the diagram (discrete) or curve
// (continuous) editor, undo/redo, and live feedback from re-simulating every edit.
// Emits the edited gait and the recording for the 3D view; holds no project state.
#include "gait/gait.h"
#include "widgets/gait/live_simulator.h"

#include <QWidget>

class QAction;
class QCheckBox;
class QLabel;
class QScrollArea;
class QSpinBox;
class QStackedWidget;

namespace gs::widgets {

class GaitCurveEditor;
class GaitDiagramEditor;
class GaitEditModel;
class GaitFeedbackBar;

class GaitEditorPanel : public QWidget {
    Q_OBJECT
public:
    explicit GaitEditorPanel(QWidget* parent = nullptr);

    /// Shows a gait (clears the undo history) and simulates it at once.
    void loadGait(const gait::Gait& gait);
    const gait::Gait& gait() const;
    void setModel(const sim::SimModel& model);

    GaitEditModel* editModel() const { return model_; }
    GaitDiagramEditor* diagram() const { return diagram_; }
    GaitCurveEditor* curves() const { return curves_; }
    GaitFeedbackBar* feedback() const { return feedback_; }
    LiveSimulator* simulator() const { return live_; }
    QAction* undoAction() const { return undo_; }
    QAction* redoAction() const { return redo_; }

signals:
    /// After every edit, undo or redo (not after loadGait).
    void gaitEdited(const gs::gait::Gait& gait);
    void recordingReady(gs::render::RecordingPtr recording);
    void evaluated(const gs::widgets::LiveEvaluation& result);

private:
    QWidget* makeControls();
    void syncControls();
    void applyRules();

    GaitEditModel* model_;
    LiveSimulator* live_;
    GaitDiagramEditor* diagram_;
    GaitCurveEditor* curves_;
    QStackedWidget* stack_;
    GaitFeedbackBar* feedback_;
    QLabel* title_;
    QCheckBox *periodic_, *contra_, *ipsi_;
    QSpinBox *cycle_, *steps_;
    QAction *undo_, *redo_;
};

} // namespace gs::widgets
