#pragma once
// A read-only gait diagram (wizard results, thumbnails), scaled to fit its widget.
#include "gait/gait.h"

#include <QWidget>

namespace gs::widgets {

class GaitDiagramView : public QWidget {
    Q_OBJECT
public:
    explicit GaitDiagramView(QWidget* parent = nullptr);
    void setGait(const gait::Gait& gait);
    void clear();
    QSize sizeHint() const override;

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    gait::Gait gait_;
    bool has_ = false;
};

} // namespace gs::widgets
