#pragma once
// The discrete gait editor. Mouse: click a cell to cycle its state, drag to paint the new
// state over other cells (one undo step), click or drag in the header to select columns,
// Shift+click extends. Keys: arrows move the cursor (Shift extends the column selection),
// 0-5 set the state and advance, Space cycles, Ctrl+C/X/V copy, cut and paste columns, Insert
// inserts a column, Delete removes the selected columns, Ctrl+D duplicates them, L ends the
// cycle at the cursor. Cells derived by a rule or repeated by the cycle are not editable.
#include "widgets/gait/gait_diagram_layout.h"
#include "widgets/gait/gait_diagram_painter.h"
#include "widgets/gait/gait_edits.h"

#include <QWidget>

class QAction;

namespace gs::widgets {

class GaitEditModel;

class GaitDiagramEditor : public QWidget {
    Q_OBJECT
public:
    explicit GaitDiagramEditor(GaitEditModel* model, QWidget* parent = nullptr);

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

    const GaitDiagramLayout& layoutGeometry() const { return layout_; }
    const GaitDiagramState& viewState() const { return state_; }
    /// Selected columns [first, first + count).
    int selectionFirst() const;
    int selectionCount() const;
    void selectColumns(int first, int last);
    void setCursorCell(int leg, int column);
    const GaitClip& clipboard() const { return clip_; }

    QAction* copyAction() const { return copy_; }
    QAction* cutAction() const { return cut_; }
    QAction* pasteAction() const { return paste_; }
    QAction* insertAction() const { return insert_; }
    QAction* deleteAction() const { return delete_; }
    QAction* duplicateAction() const { return duplicate_; }

    void copySelection();
    void cutSelection();
    void pasteAtCursor();
    void insertColumn();
    void deleteSelection();
    void duplicateSelection();

signals:
    void cursorMoved(int leg, int column);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void contextMenuEvent(QContextMenuEvent* event) override;
    void focusInEvent(QFocusEvent* event) override;
    void focusOutEvent(QFocusEvent* event) override;
    bool event(QEvent* event) override;

private:
    void modelChanged();
    void setState(int leg, int column, int value, const QString& text, int stroke = 0);
    void moveCursor(int dLeg, int dColumn, bool extend);
    QAction* makeAction(const QString& text, const QKeySequence& key,
                        void (GaitDiagramEditor::*)());

    GaitEditModel* model_;
    GaitDiagramLayout layout_;
    GaitDiagramState state_;
    GaitClip clip_;
    int stroke_ = 0;      // the drag stroke being painted (0: none)
    int paintValue_ = -1; // the state a drag paints
    bool selectingHeader_ = false;
    int anchor_ = 0; // column where a selection started
    QAction *copy_, *cut_, *paste_, *insert_, *delete_, *duplicate_;
};

} // namespace gs::widgets
