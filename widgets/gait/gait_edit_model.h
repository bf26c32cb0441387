#pragma once
// The gait being edited and its undo history. Editors (diagram, curves, panel controls) push
// edits here as before/after gait values; undo and redo restore whole values, so every edit is
// exactly reversible. A drag that paints several cells is one undoable stroke.
#include "gait/gait.h"

#include <QObject>
#include <QUndoStack>

namespace gs::widgets {

class GaitEditModel : public QObject {
    Q_OBJECT
public:
    explicit GaitEditModel(QObject* parent = nullptr);

    const gait::Gait& gait() const { return gait_; }
    /// Replaces the gait (a newly loaded one) and clears the undo history.
    void load(const gait::Gait& gait);
    /// Pushes an undoable edit from the current gait to `after` (nothing if equal). Edits with
    /// the same non-zero `stroke` merge into one undo step.
    void edit(const QString& text, const gait::Gait& after, int stroke = 0);
    /// A fresh id for a drag stroke.
    int newStroke() { return ++lastStroke_; }

    QUndoStack* undoStack() { return &undo_; }

signals:
    /// The gait changed (edit, undo, redo or load).
    void changed();
    /// The gait changed by an edit, undo or redo (not by load).
    void edited();

private:
    friend class GaitEditCommand;
    void restore(const gait::Gait& gait);

    gait::Gait gait_;
    QUndoStack undo_;
    int lastStroke_ = 0;
};

} // namespace gs::widgets
