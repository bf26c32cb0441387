#include "widgets/gait/gait_edit_model.h"

#include <QUndoCommand>

namespace gs::widgets {

class GaitEditCommand : public QUndoCommand {
public:
    GaitEditCommand(GaitEditModel* model, const QString& text, gait::Gait before, gait::Gait after,
                    int stroke)
        : QUndoCommand(text), model_(model), before_(std::move(before)), after_(std::move(after)),
          stroke_(stroke) {}

    void undo() override { model_->restore(before_); }
    void redo() override { model_->restore(after_); }
    int id() const override { return stroke_ ? 1 : -1; }
    bool mergeWith(const QUndoCommand* other) override {
        const auto* o = static_cast<const GaitEditCommand*>(other);
        if (o->stroke_ != stroke_)
            return false;
        after_ = o->after_;
        return true;
    }

private:
    GaitEditModel* model_;
    gait::Gait before_, after_;
    int stroke_;
};

GaitEditModel::GaitEditModel(QObject* parent) : QObject(parent) {
    undo_.setUndoLimit(500);
}

void GaitEditModel::load(const gait::Gait& gait) {
    undo_.clear();
    gait_ = gait;
    emit changed();
}

void GaitEditModel::edit(const QString& text, const gait::Gait& after, int stroke) {
    if (after == gait_)
        return;
    undo_.push(new GaitEditCommand(this, text, gait_, after, stroke));
}

void GaitEditModel::restore(const gait::Gait& gait) {
    gait_ = gait;
    emit changed();
    emit edited();
}

} // namespace gs::widgets
