#include "widgets/robot_link/link_status_view.h"

#include "widgets/common/plot_export.h"

#include <qcustomplot.h>

#include <QFormLayout>
#include <QLabel>
#include <QVBoxLayout>

#include <cmath>

namespace gs::widgets {

LinkStatusView::LinkStatusView(QWidget* parent) : QWidget(parent) {
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    auto* form = new QFormLayout;
    outer->addLayout(form);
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
    plot_ = new QCustomPlot(this);
    plot_->setObjectName("linkPlot");
    plot_->setMinimumHeight(110);
    plot_->addGraph(plot_->xAxis, plot_->yAxis);
    plot_->graph(0)->setName(tr("round trip (ms)"));
    plot_->graph(0)->setPen(QPen(QColor(31, 119, 180), 1.6));
    plot_->addGraph(plot_->xAxis, plot_->yAxis2);
    plot_->graph(1)->setName(tr("FEEDBACK rate (Hz)"));
    plot_->graph(1)->setPen(QPen(QColor(44, 160, 44), 1.6));
    plot_->xAxis->setLabel(tr("connected, s"));
    plot_->yAxis->setLabel(tr("round trip, ms"));
    plot_->yAxis2->setLabel(tr("FEEDBACK, Hz"));
    plot_->yAxis2->setVisible(true);
    plot_->legend->setVisible(true);
    plot_->legend->setFont(font());
    outer->addWidget(plot_, 1);
    PlotExporter::install(plot_, "link-statistics");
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
    if (!clock_.isValid())
        clock_.start();
    const double t = clock_.elapsed() * 1e-3;
    if (s.rtt_ms.count() && std::isfinite(s.rtt_ms.mean()))
        plot_->graph(0)->addData(t, s.rtt_ms.mean());
    if (std::isfinite(s.feedbackRate_hz))
        plot_->graph(1)->addData(t, s.feedbackRate_hz);
    plot_->rescaleAxes();
    plot_->replot(QCustomPlot::rpQueuedReplot);
    latency_->setText(
        latency.count()
            ? tr("%1 ms (max %2)").arg(latency.mean(), 0, 'f', 1).arg(latency.max(), 0, 'f', 1)
            : tr("\u2014"));
}

void LinkStatusView::clear() {
    state_->setText(tr("not connected"));
    for (QLabel* l : {rtt_, rate_, dropped_, crc_, latency_})
        l->setText(tr("\u2014"));
    clock_.invalidate();
    for (int g = 0; g < plot_->graphCount(); ++g)
        plot_->graph(g)->data()->clear();
    plot_->replot(QCustomPlot::rpQueuedReplot);
}

QString LinkStatusView::stateText() const {
    return state_->text();
}

QString LinkStatusView::statisticsText() const {
    return tr("round trip %1; FEEDBACK %2; dropped %3; CRC %4; latency %5")
        .arg(rtt_->text(), rate_->text(), dropped_->text(), crc_->text(), latency_->text());
}

} // namespace gs::widgets
