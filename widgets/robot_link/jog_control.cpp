#include "widgets/robot_link/jog_control.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QPushButton>
#include <algorithm>

namespace gs::widgets {

JogControl::JogControl(QWidget* parent) : QWidget(parent) {
    leg_ = new QComboBox;
    leg_->setObjectName("jogLeg");
    joint_ = new QComboBox;
    joint_->setObjectName("jogJoint");
    joint_->addItems({tr("coxa"), tr("femur"), tr("tibia")});
    offset_ = new QDoubleSpinBox;
    offset_->setObjectName("jogOffset");
    offset_->setSuffix(tr(" \u00b0"));
    offset_->setDecimals(1);
    offset_->setSingleStep(5);
    offset_->setToolTip(tr("Angle relative to the neutral pose"));
    jog_ = new QPushButton(tr("Jog"));
    jog_->setObjectName("jogButton");
    jog_->setToolTip(tr("Neutral pose with this joint at the offset (SET_REFS)"));
    auto* row = new QHBoxLayout(this);
    row->setContentsMargins(0, 0, 0, 0);
    row->addWidget(leg_);
    row->addWidget(joint_);
    row->addWidget(offset_, 1);
    row->addWidget(jog_);
    connect(joint_, &QComboBox::currentIndexChanged, this, &JogControl::updateRange);
    connect(jog_, &QPushButton::clicked, this,
            [this] { emit jogRequested(joint(), offset_deg()); });
    setRobot(robot_);
}

void JogControl::setRobot(const robot::RobotDescription& robot) {
    robot_ = robot;
    const int current = leg_->currentIndex();
    leg_->clear();
    for (int leg = 0; leg < robot::kLegs; ++leg) {
        const QString name = QString::fromStdString(robot.legs[leg].name);
        leg_->addItem(name.isEmpty() ? tr("leg %1").arg(leg + 1)
                                     : tr("leg %1 (%2)").arg(leg + 1).arg(name));
    }
    leg_->setCurrentIndex(std::max(0, current));
    updateRange();
}

void JogControl::updateRange() {
    const robot::JointRange& r = robot_.range_deg[std::max(0, joint_->currentIndex())];
    offset_->setRange(r.min_deg, r.max_deg);
}

int JogControl::joint() const {
    return robot::jointIndex(leg_->currentIndex(), joint_->currentIndex());
}

double JogControl::offset_deg() const {
    return offset_->value();
}

void JogControl::select(int leg, int joint, double offset_deg) {
    leg_->setCurrentIndex(leg);
    joint_->setCurrentIndex(joint);
    offset_->setValue(offset_deg);
}

} // namespace gs::widgets
