#include "widgets/gait/gait_diagram_editor.h"

#include "robot/leg_states.h"
#include "widgets/gait/gait_edit_model.h"

#include <QAction>
#include <QContextMenuEvent>
#include <QHelpEvent>
#include <QKeyEvent>
#include <QMenu>
#include <QPainter>
#include <QToolTip>

#include <algorithm>

namespace gs::widgets {

GaitDiagramEditor::GaitDiagramEditor(GaitEditModel* model, QWidget* parent)
    : QWidget(parent), model_(model) {
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(false);
    setAttribute(Qt::WA_OpaquePaintEvent);
    copy_ = makeAction(tr("Copy columns"), QKeySequence::Copy, &GaitDiagramEditor::copySelection);
    cut_ = makeAction(tr("Cut columns"), QKeySequence::Cut, &GaitDiagramEditor::cutSelection);
    paste_ =
        makeAction(tr("Paste columns"), QKeySequence::Paste, &GaitDiagramEditor::pasteAtCursor);
    insert_ = makeAction(tr("Insert column"), QKeySequence(Qt::Key_Insert),
                         &GaitDiagramEditor::insertColumn);
    delete_ =
        makeAction(tr("Delete columns"), QKeySequence::Delete, &GaitDiagramEditor::deleteSelection);
    duplicate_ = makeAction(tr("Duplicate columns"), QKeySequence(Qt::CTRL | Qt::Key_D),
                            &GaitDiagramEditor::duplicateSelection);
    connect(model_, &GaitEditModel::changed, this, &GaitDiagramEditor::modelChanged);
    modelChanged();
}

QAction* GaitDiagramEditor::makeAction(const QString& text, const QKeySequence& key,
                                       void (GaitDiagramEditor::*slot)()) {
    auto* a = new QAction(text, this);
    a->setShortcut(key);
    a->setShortcutContext(Qt::WidgetShortcut);
    connect(a, &QAction::triggered, this, slot);
    addAction(a);
    return a;
}

QSize GaitDiagramEditor::sizeHint() const {
    return {layout_.width(), layout_.height()};
}
QSize GaitDiagramEditor::minimumSizeHint() const {
    return sizeHint();
}

void GaitDiagramEditor::modelChanged() {
    const int steps = model_->gait().steps;
    if (layout_.steps != steps) {
        layout_.steps = steps;
        updateGeometry();
        resize(sizeHint().expandedTo(size()));
    }
    state_.cursorColumn = std::clamp(state_.cursorColumn, 0, steps - 1);
    if (state_.selectionFirst >= steps)
        state_.selectionFirst = state_.selectionLast = -1;
    else if (state_.selectionLast >= steps)
        state_.selectionLast = steps - 1;
    update();
}

int GaitDiagramEditor::selectionFirst() const {
    if (state_.selectionFirst < 0)
        return state_.cursorColumn;
    return std::min(state_.selectionFirst, state_.selectionLast);
}

int GaitDiagramEditor::selectionCount() const {
    if (state_.selectionFirst < 0)
        return 1;
    return std::abs(state_.selectionLast - state_.selectionFirst) + 1;
}

void GaitDiagramEditor::selectColumns(int first, int last) {
    const int n = model_->gait().steps;
    state_.selectionFirst = std::clamp(first, 0, n - 1);
    state_.selectionLast = std::clamp(last, 0, n - 1);
    update();
}

void GaitDiagramEditor::setCursorCell(int leg, int column) {
    state_.cursorLeg = std::clamp(leg, 0, robot::kLegs - 1);
    state_.cursorColumn = std::clamp(column, 0, model_->gait().steps - 1);
    emit cursorMoved(state_.cursorLeg, state_.cursorColumn);
    update();
}

void GaitDiagramEditor::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), Qt::white);
    state_.hasFocus = hasFocus();
    paintGaitDiagram(p, model_->gait(), layout_, state_);
}

void GaitDiagramEditor::setState(int leg, int column, int value, const QString& text, int stroke) {
    gait::Gait g = model_->gait();
    if (setCell(g, leg, column, value))
        model_->edit(text.arg(leg + 1).arg(column + 1).arg(value), g, stroke);
}

void GaitDiagramEditor::mousePressEvent(QMouseEvent* event) {
    const QPoint pos = event->position().toPoint();
    if (event->button() != Qt::LeftButton)
        return;
    const int column = layout_.columnAt(pos.x());
    if (column < 0)
        return;
    const bool extend = event->modifiers() & Qt::ShiftModifier;
    if (layout_.inHeader(pos)) {
        selectingHeader_ = true;
        anchor_ = extend && state_.selectionFirst >= 0 ? state_.selectionFirst : column;
        selectColumns(anchor_, column);
        setCursorCell(state_.cursorLeg, column);
        return;
    }
    const int leg = layout_.legAt(pos.y());
    if (leg < 0)
        return;
    if (extend) {
        selectColumns(state_.selectionFirst >= 0 ? state_.selectionFirst : state_.cursorColumn,
                      column);
        setCursorCell(leg, column);
        return;
    }
    state_.selectionFirst = state_.selectionLast = -1;
    setCursorCell(leg, column);
    const gait::Gait& g = model_->gait();
    if (!isEditableCell(g, leg, column)) {
        QToolTip::showText(event->globalPosition().toPoint(),
                           tr("Derived by a rule or repeated by the cycle: edit the free leg "
                              "or the first cycle instead"),
                           this);
        return;
    }
    stroke_ = model_->newStroke();
    paintValue_ = (g.states[leg][column] + 1) % robot::kLegStateCount;
    setState(leg, column, paintValue_, tr("Set leg %1, step %2 to %3"), stroke_);
}

void GaitDiagramEditor::mouseMoveEvent(QMouseEvent* event) {
    const QPoint pos = event->position().toPoint();
    const int column = layout_.columnAt(pos.x());
    if (column < 0)
        return;
    if (selectingHeader_) {
        selectColumns(anchor_, column);
        return;
    }
    const int leg = layout_.legAt(pos.y());
    if (stroke_ == 0 || leg < 0)
        return;
    if (leg != state_.cursorLeg || column != state_.cursorColumn) {
        setCursorCell(leg, column);
        setState(leg, column, paintValue_, tr("Paint leg %1, step %2 with %3"), stroke_);
    }
}

void GaitDiagramEditor::mouseReleaseEvent(QMouseEvent*) {
    stroke_ = 0;
    selectingHeader_ = false;
}

void GaitDiagramEditor::moveCursor(int dLeg, int dColumn, bool extend) {
    const int before = state_.cursorColumn;
    setCursorCell(state_.cursorLeg + dLeg, state_.cursorColumn + dColumn);
    if (extend)
        selectColumns(state_.selectionFirst >= 0 ? state_.selectionFirst : before,
                      state_.cursorColumn);
    else if (dColumn != 0)
        state_.selectionFirst = state_.selectionLast = -1;
}

void GaitDiagramEditor::keyPressEvent(QKeyEvent* event) {
    const bool shift = event->modifiers() & Qt::ShiftModifier;
    const int key = event->key();
    const int leg = state_.cursorLeg, column = state_.cursorColumn;
    switch (key) {
    case Qt::Key_Left:
        return moveCursor(0, -1, shift);
    case Qt::Key_Right:
        return moveCursor(0, 1, shift);
    case Qt::Key_Up:
        return moveCursor(-1, 0, false);
    case Qt::Key_Down:
        return moveCursor(1, 0, false);
    case Qt::Key_Home:
        return moveCursor(0, -column, shift);
    case Qt::Key_End:
        return moveCursor(0, model_->gait().steps - 1 - column, shift);
    case Qt::Key_Space: {
        const int next = (model_->gait().states[leg][column] + 1) % robot::kLegStateCount;
        return setState(leg, column, next, tr("Set leg %1, step %2 to %3"));
    }
    case Qt::Key_L: {
        gait::Gait g = model_->gait();
        if (!g.rules.periodic)
            return;
        setCycleLength(g, column + 1);
        return model_->edit(tr("Cycle length %1").arg(column + 1), g);
    }
    default:
        break;
    }
    if (key >= Qt::Key_0 && key <= Qt::Key_5 && !(event->modifiers() & Qt::ControlModifier)) {
        setState(leg, column, key - Qt::Key_0, tr("Set leg %1, step %2 to %3"));
        moveCursor(0, 1, false);
        return;
    }
    QWidget::keyPressEvent(event);
}

void GaitDiagramEditor::contextMenuEvent(QContextMenuEvent* event) {
    const int column = layout_.columnAt(event->pos().x());
    if (column >= 0 && (column < selectionFirst() || column >= selectionFirst() + selectionCount()))
        selectColumns(column, column);
    QMenu menu(this);
    menu.addActions({copy_, cut_, paste_});
    menu.addSeparator();
    menu.addActions({insert_, duplicate_, delete_});
    menu.exec(event->globalPos());
}

void GaitDiagramEditor::focusInEvent(QFocusEvent* event) {
    QWidget::focusInEvent(event);
    update();
}

void GaitDiagramEditor::focusOutEvent(QFocusEvent* event) {
    QWidget::focusOutEvent(event);
    update();
}

bool GaitDiagramEditor::event(QEvent* event) {
    if (event->type() == QEvent::ToolTip) {
        auto* help = static_cast<QHelpEvent*>(event);
        const int leg = layout_.legAt(help->pos().y());
        const int column = layout_.columnAt(help->pos().x());
        const gait::Gait& g = model_->gait();
        if (leg >= 0 && column >= 0 && g.encoding == gait::Encoding::Discrete) {
            const int s = g.states[leg][column];
            QString role =
                isEditableCell(g, leg, column) ? tr("editable")
                : g.cellRole(leg, column) == gait::CellRole::Repeated
                    ? tr("repeated by the cycle")
                    : tr("derived by the %1 rule").arg(gait::legDerivation(g.rules, leg).rule);
            QToolTip::showText(help->globalPos(),
                               tr("Leg %1, step %2: state %3 (%4), %5")
                                   .arg(leg + 1)
                                   .arg(column + 1)
                                   .arg(s)
                                   .arg(robot::legStateName(s))
                                   .arg(role),
                               this);
            return true;
        }
        QToolTip::hideText();
        return true;
    }
    return QWidget::event(event);
}

void GaitDiagramEditor::copySelection() {
    clip_ = copyColumns(model_->gait(), selectionFirst(), selectionCount());
}

void GaitDiagramEditor::cutSelection() {
    copySelection();
    deleteSelection();
}

void GaitDiagramEditor::pasteAtCursor() {
    if (clip_.columns() == 0)
        return;
    gait::Gait g = model_->gait();
    pasteColumns(g, state_.cursorColumn, clip_);
    model_->edit(tr("Paste %1 columns").arg(clip_.columns()), g);
}

void GaitDiagramEditor::insertColumn() {
    gait::Gait g = model_->gait();
    insertBlankColumns(g, state_.cursorColumn, 1);
    model_->edit(tr("Insert column"), g);
}

void GaitDiagramEditor::deleteSelection() {
    gait::Gait g = model_->gait();
    const int n = selectionCount();
    deleteColumns(g, selectionFirst(), n);
    state_.selectionFirst = state_.selectionLast = -1;
    model_->edit(tr("Delete %1 columns").arg(n), g);
}

void GaitDiagramEditor::duplicateSelection() {
    gait::Gait g = model_->gait();
    duplicateColumns(g, selectionFirst(), selectionCount());
    model_->edit(tr("Duplicate %1 columns").arg(selectionCount()), g);
}

} // namespace gs::widgets
