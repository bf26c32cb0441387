#include "widgets/robot_link/robot_recording_box.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>

namespace gs::widgets {

RobotRecordingBox::RobotRecordingBox(QWidget* parent) : QWidget(parent) {
    set_ = new QComboBox;
    set_->setObjectName("recordSet");
    set_->addItem(tr("Paper's 8 identification experiments"));
    set_->addItem(tr("All 25 standard experiments"));
    set_->addItem(tr("The gait being edited (floor)"));
    folder_ = new QLineEdit(QDir::home().filePath("gaitstudio-recording"));
    folder_->setObjectName("recordFolder");
    browse_ = new QPushButton(tr("\u2026"));
    browse_->setToolTip(tr("Choose the data set folder"));
    overwrite_ = new QCheckBox(tr("replace experiments already recorded"));
    record_ = new QPushButton(tr("Record"));
    record_->setObjectName("recordStart");
    cancel_ = new QPushButton(tr("Cancel"));
    cancel_->setObjectName("recordCancel");
    open_ = new QPushButton(tr("Open in workbench"));
    open_->setObjectName("recordOpen");
    open_->setEnabled(false);
    bar_ = new QProgressBar;
    bar_->setObjectName("recordProgress");
    bar_->setRange(0, 1000);
    bar_->setValue(0);
    bar_->setTextVisible(false);
    status_ = new QLabel;
    status_->setObjectName("recordStatus");
    status_->setWordWrap(true);
    auto* grid = new QGridLayout(this);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->addWidget(set_, 0, 0, 1, 3);
    grid->addWidget(folder_, 1, 0, 1, 2);
    grid->addWidget(browse_, 1, 2);
    grid->addWidget(overwrite_, 2, 0, 1, 3);
    grid->addWidget(record_, 3, 0);
    grid->addWidget(cancel_, 3, 1);
    grid->addWidget(open_, 3, 2);
    grid->addWidget(bar_, 4, 0, 1, 3);
    grid->addWidget(status_, 5, 0, 1, 3);
    connect(browse_, &QPushButton::clicked, this, [this] {
        const QString dir =
            QFileDialog::getExistingDirectory(this, tr("Data set folder"), folder_->text());
        if (!dir.isEmpty())
            folder_->setText(dir);
    });
    connect(record_, &QPushButton::clicked, this, &RobotRecordingBox::recordRequested);
    connect(cancel_, &QPushButton::clicked, this, &RobotRecordingBox::cancelRequested);
    connect(open_, &QPushButton::clicked, this,
            [this] { emit openInWorkbenchRequested(recorded_); });
    setRunning(false);
}

RecordSet RobotRecordingBox::recordSet() const {
    return static_cast<RecordSet>(set_->currentIndex());
}

void RobotRecordingBox::setRecordSet(RecordSet set) {
    set_->setCurrentIndex(static_cast<int>(set));
}

QString RobotRecordingBox::folder() const {
    return folder_->text().trimmed();
}

void RobotRecordingBox::setFolder(const QString& folder) {
    folder_->setText(folder);
}

bool RobotRecordingBox::overwrite() const {
    return overwrite_->isChecked();
}

void RobotRecordingBox::setRunning(bool running) {
    record_->setEnabled(!running);
    cancel_->setEnabled(running);
    set_->setEnabled(!running);
    folder_->setEnabled(!running);
    browse_->setEnabled(!running);
    if (running)
        bar_->setValue(0);
}

void RobotRecordingBox::setProgress(double fraction) {
    bar_->setValue(static_cast<int>(fraction * bar_->maximum()));
}

void RobotRecordingBox::setStatus(const QString& text) {
    status_->setText(text);
}

QString RobotRecordingBox::status() const {
    return status_->text();
}

void RobotRecordingBox::setRecorded(const QString& folder) {
    recorded_ = folder;
    open_->setEnabled(!folder.isEmpty());
}

} // namespace gs::widgets
