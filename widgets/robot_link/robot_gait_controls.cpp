#include "widgets/robot_link/robot_gait_controls.h"

#include <QGridLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <algorithm>
#include <initializer_list>

namespace gs::widgets {

RobotGaitControls::RobotGaitControls(QWidget* parent) : QWidget(parent) {
    slot_ = new QSpinBox;
    slot_->setObjectName("gaitSlot");
    slot_->setPrefix(tr("slot "));
    cycles_ = new QSpinBox;
    cycles_->setObjectName("gaitCycles");
    cycles_->setRange(0, 0xFFFF);
    cycles_->setValue(4);
    cycles_->setSpecialValueText(tr("until Stop"));
    cycles_->setSuffix(tr(" cycles"));
    stream_ = new QPushButton(tr("Stream"));
    stream_->setObjectName("gaitStream");
    stream_->setToolTip(tr("Send the edited gait's references live at 10 Hz, cycle after cycle"));
    upload_ = new QPushButton(tr("Upload"));
    upload_->setObjectName("gaitUpload");
    upload_->setToolTip(tr("Store the edited gait in the slot (the robot checks its CRC-32)"));
    play_ = new QPushButton(tr("Play"));
    play_->setObjectName("gaitPlay");
    play_->setToolTip(tr("Play the gait stored in the slot"));
    stop_ = new QPushButton(tr("Stop"));
    stop_->setObjectName("gaitStop");
    stop_->setToolTip(tr("End streaming or playing: the robot walks back to neutral"));
    bar_ = new QProgressBar;
    bar_->setObjectName("uploadProgress");
    bar_->setRange(0, 1);
    bar_->setValue(0);
    bar_->setFormat(tr("upload %v/%m chunks"));
    message_ = new QLabel;
    message_->setObjectName("gaitMessage");
    message_->setWordWrap(true);
    auto* grid = new QGridLayout(this);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->addWidget(slot_, 0, 0);
    grid->addWidget(cycles_, 0, 1);
    grid->addWidget(stream_, 1, 0);
    grid->addWidget(upload_, 1, 1);
    grid->addWidget(play_, 1, 2);
    grid->addWidget(stop_, 1, 3);
    grid->addWidget(bar_, 2, 0, 1, 4);
    grid->addWidget(message_, 3, 0, 1, 4);
    connect(stream_, &QPushButton::clicked, this, &RobotGaitControls::streamRequested);
    connect(upload_, &QPushButton::clicked, this, [this] { emit uploadRequested(slot_->value()); });
    connect(play_, &QPushButton::clicked, this,
            [this] { emit playRequested(slot_->value(), cycles_->value()); });
    connect(stop_, &QPushButton::clicked, this, &RobotGaitControls::stopRequested);
    setSlotCount(1);
}

void RobotGaitControls::setUploadProgress(int done, int count) {
    bar_->setRange(0, std::max(1, count));
    bar_->setValue(done);
}

void RobotGaitControls::setMessage(const QString& text) {
    message_->setText(text);
}

QString RobotGaitControls::message() const {
    return message_->text();
}

void RobotGaitControls::setBusy(bool busy) {
    for (QWidget* w : std::initializer_list<QWidget*>{stream_, upload_, play_, slot_})
        w->setEnabled(!busy);
}

void RobotGaitControls::setSlotCount(int slots) {
    slot_->setRange(0, std::max(0, slots - 1));
}

} // namespace gs::widgets
