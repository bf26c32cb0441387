#include "widgets/robot_link/link_status_view.h"

#include <QFormLayout>
#include <QLabel>

namespace gs::widgets {

LinkStatusView::LinkStatusView(QWidget* parent) : QWidget(parent) {
    auto* form = new QFormLayout(this);
    form->setContentsMargins(0, 0, 0, 0);
    const auto label = [](const char* name) {
        auto* l = new QLabel;
        l->setObjectName(name);
        l->setTextInteractionFlags(Qt::TextSelectableByMouse);
        return l;
    };
    state_ = label("linkState");
    rtt_ = label("linkRtt");
    rate_ = label("linkRate");
    dropped_ = label("linkDropped");
    crc_ = label("linkCrc");
    latency_ = label("linkLatency");
    form->addRow(tr("State"), state_);
    form->addRow(tr("Round trip"), rtt_);
    form->addRow(tr("FEEDBACK"), rate_);
    form->addRow(tr("Dropped frames"), dropped_);
    form->addRow(tr("CRC failures"), crc_);
    form->addRow(tr("Feedback latency"), latency_);
    clear();
}

void LinkStatusView::setState(const QString& text) {
    state_->setText(text);
}

void LinkStatusView::showStatistics(const link::LinkStatistics& s,
                                    const link::RunningStats& latency) {
    rtt_->setText(s.rtt_ms.count() ? tr("%1 ms (max %2, %3 answers)")
                                         .arg(s.rtt_ms.mean(), 0, 'f', 1)
                                         .arg(s.rtt_ms.max(), 0, 'f', 1)
                                         .arg(s.rtt_ms.count())
                                   : tr("\u2014"));
    rate_->setText(tr("%1 Hz (%2 frames)").arg(s.feedbackRate_hz, 0, 'f', 1).arg(s.feedbackFrames));
    dropped_->setText(QString::number(s.framesLost));
    crc_->setText(QString::number(s.decoder.crcErrors));
    latency_->setText(
        latency.count()
            ? tr("%1 ms (max %2)").arg(latency.mean(), 0, 'f', 1).arg(latency.max(), 0, 'f', 1)
            : tr("\u2014"));
}

void LinkStatusView::clear() {
    state_->setText(tr("not connected"));
    for (QLabel* l : {rtt_, rate_, dropped_, crc_, latency_})
        l->setText(tr("\u2014"));
}

QString LinkStatusView::stateText() const {
    return state_->text();
}

QString LinkStatusView::statisticsText() const {
    return tr("round trip %1; FEEDBACK %2; dropped %3; CRC %4; latency %5")
        .arg(rtt_->text(), rate_->text(), dropped_->text(), crc_->text(), latency_->text());
}

} // namespace gs::widgets
