#include "widgets/gait/gait_editor_panel.h"

#include "widgets/gait/gait_curve_editor.h"
#include "widgets/gait/gait_diagram_editor.h"
#include "widgets/gait/gait_edit_model.h"
#include "widgets/gait/gait_edits.h"
#include "widgets/gait/gait_feedback_bar.h"

#include <QAction>
#include <QCheckBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QStackedWidget>
#include <QToolButton>
#include <QVBoxLayout>

namespace gs::widgets {

namespace {
QScrollArea* scrolled(QWidget* inner, QWidget* parent) {
    auto* area = new QScrollArea(parent);
    area->setWidget(inner);
    area->setWidgetResizable(false);
    area->setFrameShape(QFrame::NoFrame);
    area->setBackgroundRole(QPalette::Base);
    return area;
}
} // namespace

GaitEditorPanel::GaitEditorPanel(QWidget* parent)
    : QWidget(parent), model_(new GaitEditModel(this)), live_(new LiveSimulator(this)) {
    undo_ = model_->undoStack()->createUndoAction(this, tr("&Undo"));
    undo_->setShortcut(QKeySequence::Undo);
    redo_ = model_->undoStack()->createRedoAction(this, tr("&Redo"));
    redo_->setShortcuts(
        {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
    addAction(undo_);
    addAction(redo_);
    diagram_ = new GaitDiagramEditor(model_);
    diagram_->setObjectName("gaitDiagram");
    curves_ = new GaitCurveEditor(model_);
    curves_->setObjectName("gaitCurves");
    stack_ = new QStackedWidget(this);
    stack_->addWidget(scrolled(diagram_, this));
    stack_->addWidget(scrolled(curves_, this));
    feedback_ = new GaitFeedbackBar(this);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addWidget(makeControls());
    layout->addWidget(stack_, 1);
    layout->addWidget(feedback_);

    connect(model_, &GaitEditModel::changed, this, &GaitEditorPanel::syncControls);
    connect(model_, &GaitEditModel::edited, this, [this] {
        live_->request(model_->gait());
        feedback_->showBusy();
        emit gaitEdited(model_->gait());
    });
    connect(live_, &LiveSimulator::evaluated, this, [this](const LiveEvaluation& r) {
        feedback_->showResult(r);
        emit evaluated(r);
    });
    connect(live_, &LiveSimulator::recorded, this, &GaitEditorPanel::recordingReady);
    connect(live_, &LiveSimulator::failed, feedback_, &GaitFeedbackBar::showError);
    syncControls();
}

QWidget* GaitEditorPanel::makeControls() {
    auto* bar = new QWidget(this);
    auto* row = new QHBoxLayout(bar);
    row->setContentsMargins(8, 4, 8, 4);
    title_ = new QLabel(bar);
    QFont f = title_->font();
    f.setBold(true);
    title_->setFont(f);
    periodic_ = new QCheckBox(tr("Periodic"), bar);
    periodic_->setToolTip(tr("The gait repeats its first L control steps (cycle-length gene)"));
    contra_ = new QCheckBox(tr("Contralateral"), bar);
    contra_->setToolTip(tr("Legs 4-6 play legs 1-3 shifted by half a cycle"));
    ipsi_ = new QCheckBox(tr("Ipsilateral"), bar);
    ipsi_->setToolTip(tr("Neighbouring legs on a side play each other shifted by half a cycle"));
    cycle_ = new QSpinBox(bar);
    cycle_->setObjectName("cycleLength");
    cycle_->setPrefix(tr("L = "));
    cycle_->setToolTip(tr("Cycle length L in control steps (periodic gaits)"));
    steps_ = new QSpinBox(bar);
    steps_->setObjectName("steps");
    steps_->setPrefix(tr("n = "));
    steps_->setRange(kMinSteps, kMaxSteps);
    steps_->setToolTip(tr("Columns of the grid (Ts = n \u00b7 Tp)"));
    auto tool = [bar](QAction* a) {
        auto* b = new QToolButton(bar);
        b->setDefaultAction(a);
        b->setAutoRaise(true);
        return b;
    };
    row->addWidget(title_, 1);
    for (QWidget* w : std::initializer_list<QWidget*>{periodic_, contra_, ipsi_, cycle_, steps_,
                                                      tool(undo_), tool(redo_)})
        row->addWidget(w);
    for (QCheckBox* box : {periodic_, contra_, ipsi_})
        connect(box, &QCheckBox::toggled, this, &GaitEditorPanel::applyRules);
    connect(cycle_, &QSpinBox::valueChanged, this, [this](int value) {
        gait::Gait g = model_->gait();
        setCycleLength(g, value);
        model_->edit(tr("Cycle length %1").arg(value), g);
    });
    connect(steps_, &QSpinBox::valueChanged, this, [this](int value) {
        gait::Gait g = model_->gait();
        setSteps(g, value);
        model_->edit(tr("%1 steps").arg(value), g);
    });
    return bar;
}

void GaitEditorPanel::applyRules() {
    gait::Gait g = model_->gait();
    setRules(g, {periodic_->isChecked(), contra_->isChecked(), ipsi_->isChecked(),
                 g.rules.ipsilateralRightOnly && ipsi_->isChecked()});
    model_->edit(tr("Rules: %1").arg(QString::fromStdString(gait::rulesText(g.rules))), g);
}

void GaitEditorPanel::syncControls() {
    const gait::Gait& g = model_->gait();
    const QSignalBlocker b1(periodic_), b2(contra_), b3(ipsi_), b4(cycle_), b5(steps_);
    title_->setText(tr("%1  \u00b7  %2, Tp = %3 s")
                        .arg(QString::fromStdString(g.name.empty() ? "Untitled gait" : g.name))
                        .arg(gait::encodingName(g.encoding))
                        .arg(g.controlPeriod_s, 0, 'g', 3));
    periodic_->setChecked(g.rules.periodic);
    contra_->setChecked(g.rules.contralateral);
    ipsi_->setChecked(g.rules.ipsilateral);
    cycle_->setRange(2, g.steps);
    cycle_->setValue(g.cycleLength);
    cycle_->setEnabled(g.rules.periodic);
    steps_->setValue(g.steps);
    stack_->setCurrentIndex(g.encoding == gait::Encoding::Discrete ? 0 : 1);
    diagram_->adjustSize();
    curves_->adjustSize();
}

void GaitEditorPanel::loadGait(const gait::Gait& gait) {
    model_->load(gait);
    feedback_->showBusy();
    live_->requestNow(gait);
}

const gait::Gait& GaitEditorPanel::gait() const {
    return model_->gait();
}

void GaitEditorPanel::setModel(const sim::SimModel& model) {
    live_->setModel(model);
    live_->requestNow(model_->gait());
}

} // namespace gs::widgets
