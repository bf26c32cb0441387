#include "widgets/reality_gap/channel_chart.h"

#include "ident/score.h"
#include "widgets/common/plot_export.h"

#include <qcustomplot.h>

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include <cmath>

namespace gs::widgets {

ChannelChart::ChannelChart(QWidget* parent)
    : QWidget(parent), plot_(new QCustomPlot(this)), channelBox_(new QComboBox(this)),
      info_(new QLabel(this)) {
    plot_->setObjectName("channelPlot");
    plot_->plotLayout()->clear();
    top_ = new QCPAxisRect(plot_);
    bottom_ = new QCPAxisRect(plot_);
    plot_->plotLayout()->addElement(0, 0, top_);
    plot_->plotLayout()->addElement(1, 0, bottom_);
    plot_->plotLayout()->setRowStretchFactors({2.0, 1.0});
    auto* group = new QCPMarginGroup(plot_);
    top_->setMarginGroup(QCP::msLeft | QCP::msRight, group);
    bottom_->setMarginGroup(QCP::msLeft | QCP::msRight, group);
    bottom_->axis(QCPAxis::atBottom)->setLabel(tr("t (s)"));
    bottom_->axis(QCPAxis::atLeft)->setLabel(tr("residual"));
    for (QCPAxisRect* r : {top_, bottom_}) {
        r->setRangeDrag(Qt::Horizontal);
        r->setRangeZoom(Qt::Horizontal);
        for (QCPAxis* a : r->axes())
            a->grid()->setPen(QPen(QColor(228, 228, 228)));
    }
    connect(top_->axis(QCPAxis::atBottom), qOverload<const QCPRange&>(&QCPAxis::rangeChanged),
            bottom_->axis(QCPAxis::atBottom), qOverload<const QCPRange&>(&QCPAxis::setRange));
    plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    auto* legend = new QCPLegend;
    top_->insetLayout()->addElement(legend, Qt::AlignTop | Qt::AlignRight);
    legend->setLayer("legend");
    plot_->legend = legend;
    channelBox_->setObjectName("channelBox");
    channelBox_->setToolTip(tr("Measured channel to show"));
    auto* row = new QHBoxLayout;
    row->addWidget(new QLabel(tr("Channel"), this));
    row->addWidget(channelBox_);
    row->addWidget(info_, 1);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addLayout(row);
    layout->addWidget(plot_, 1);
    connect(channelBox_, &QComboBox::currentIndexChanged, this, [this] { draw(); });
    // CSV: every graph (measured, simulated, residual) with the experiment and channel.
    PlotExporter::install(plot_, "measured-vs-simulated", [this] {
        CsvTable t = graphsTable(plot_);
        t.header.prepend("experiment");
        t.text.insert(t.text.begin(), true);
        for (QStringList& row : t.rows)
            row.prepend(experiment_);
        return t;
    });
}

QString ChannelChart::channel() const {
    return channelBox_->currentText();
}

QStringList ChannelChart::channels() const {
    QStringList out;
    for (int i = 0; i < channelBox_->count(); ++i)
        out << channelBox_->itemText(i);
    return out;
}

void ChannelChart::show(const ident::Dataset& data, const ident::ComparisonResult* result,
                        const QString& experiment, const QString& channel) {
    data_ = &data;
    result_ = result;
    experiment_ = experiment;
    const ident::Experiment* e = data.find(experiment.toStdString());
    const QSignalBlocker block(channelBox_);
    channelBox_->clear();
    if (e) {
        for (const std::string& c : e->channels) // scored channels first
            channelBox_->addItem(QString::fromStdString(c));
        for (const std::string& c : ident::knownMeasuredChannels())
            if (e->table.has(c) && channelBox_->findText(QString::fromStdString(c)) < 0)
                channelBox_->addItem(QString::fromStdString(c));
    }
    if (!channel.isEmpty() && channelBox_->findText(channel) >= 0)
        channelBox_->setCurrentText(channel);
    draw();
}

void ChannelChart::draw() {
    plot_->clearGraphs();
    plot_->clearItems();
    shaded_ = 0;
    const ident::Experiment* e = data_ ? data_->find(experiment_.toStdString()) : nullptr;
    const std::string ch = channel().toStdString();
    if (!e || ch.empty() || !e->table.has(ch)) {
        plot_->replot();
        return;
    }
    const ident::ExperimentReplay* replay = nullptr;
    if (result_)
        for (const auto& r : result_->replays)
            if (r.id == e->id)
                replay = &r;
    auto graph = [this](QCPAxisRect* r) {
        return plot_->addGraph(r->axis(QCPAxis::atBottom), r->axis(QCPAxis::atLeft));
    };
    const QVector<double> t(e->table.t_s.begin(), e->table.t_s.end());
    const std::vector<double>& m = e->table.column(ch);
    QCPGraph* measured = graph(top_);
    measured->setName(tr("measured"));
    measured->setPen(QPen(QColor(20, 20, 20), 1.6));
    measured->setData(t, QVector<double>(m.begin(), m.end()), true);
    top_->axis(QCPAxis::atLeft)->setLabel(QString::fromStdString(ch));
    info_->setText(QString::fromStdString(e->title));
    if (replay && replay->simulated.count(ch)) {
        const std::vector<double>& s = replay->simulated.at(ch);
        QCPGraph* simulated = graph(top_);
        simulated->setName(tr("simulated"));
        simulated->setPen(QPen(QColor(31, 119, 180), 1.6));
        simulated->setData(QVector<double>(replay->t_s.begin(), replay->t_s.end()),
                           QVector<double>(s.begin(), s.end()), true);
        const std::vector<double> res = ident::residualSeries(*e, *replay, ch);
        QCPGraph* residual = graph(bottom_);
        residual->setPen(QPen(QColor(214, 39, 40), 1.2));
        residual->setBrush(QColor(214, 39, 40, 40));
        residual->removeFromLegend();
        QVector<double> rt, rv;
        for (size_t i = 0; i < res.size() && i < e->table.t_s.size(); ++i)
            if (std::isfinite(res[i])) {
                rt << e->table.t_s[i];
                rv << res[i];
            }
        residual->setData(rt, rv, true);
    }
    // Shade the worst windows of this experiment.
    if (result_) {
        const std::string group = ch.substr(0, ch.find('_'));
        for (const ident::WorstWindow& w : result_->worstWindows) {
            if (w.experiment != e->id)
                continue;
            for (QCPAxisRect* r : {top_, bottom_}) {
                auto* rect = new QCPItemRect(plot_);
                rect->setClipAxisRect(r);
                rect->topLeft->setAxes(r->axis(QCPAxis::atBottom), r->axis(QCPAxis::atLeft));
                rect->bottomRight->setAxes(r->axis(QCPAxis::atBottom), r->axis(QCPAxis::atLeft));
                rect->topLeft->setTypeY(QCPItemPosition::ptAxisRectRatio);
                rect->bottomRight->setTypeY(QCPItemPosition::ptAxisRectRatio);
                rect->topLeft->setCoords(w.t0_s, 0);
                rect->bottomRight->setCoords(w.t1_s, 1);
                const bool same = w.channel == ch || w.channel == group;
                rect->setPen(Qt::NoPen);
                rect->setBrush(QColor(255, 170, 0, same ? 70 : 35));
            }
            ++shaded_;
        }
    }
    plot_->rescaleAxes();
    for (QCPAxisRect* r : {top_, bottom_}) {
        QCPRange y = r->axis(QCPAxis::atLeft)->range();
        const double pad = std::max(1e-6, 0.08 * y.size());
        r->axis(QCPAxis::atLeft)->setRange(y.lower - pad, y.upper + pad);
    }
    plot_->replot();
}

} // namespace gs::widgets
