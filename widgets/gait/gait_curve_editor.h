#pragma once
// The continuous gait editor: 18 joint references per control step drawn as curves, one row
// per leg (coxa solid, femur dashed, tibia dotted). Drag a point up or down to change it; the
// keyboard moves a cursor (Left/Right: step, Up/Down: joint) and +/- change the reference by
// 1 degree (Shift: 5). Derived legs are drawn on grey and are not editable.
#include <QWidget>

namespace gs::widgets {

class GaitEditModel;

class GaitCurveEditor : public QWidget {
    Q_OBJECT
public:
    explicit GaitCurveEditor(GaitEditModel* model, QWidget* parent = nullptr);
    QSize sizeHint() const override;

    int cursorJoint() const { return joint_; }
    int cursorColumn() const { return column_; }

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;

private:
    static constexpr int kLabelWidth = 70, kHeader = 24, kRow = 72, kCell = 34;
    static constexpr double kMin = -60, kMax = 120;
    double yFor(int leg, double value_deg) const;
    double valueAt(int leg, int y) const;
    QPointF point(int joint, int column) const;
    void change(int joint, int column, double value_deg, int stroke);

    GaitEditModel* model_;
    int joint_ = 0;
    int column_ = 0;
    int stroke_ = 0;
};

} // namespace gs::widgets
