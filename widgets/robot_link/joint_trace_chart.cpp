#include "widgets/robot_link/joint_trace_chart.h"

#include "gait/validation.h"
#include "widgets/common/plot_export.h"

#include <qcustomplot.h>

#include <QComboBox>
#include <QSignalBlocker>
#include <QVBoxLayout>
#include <algorithm>

namespace gs::widgets {

JointTraceChart::JointTraceChart(QWidget* parent)
    : QWidget(parent), plot_(new QCustomPlot(this)), jointBox_(new QComboBox(this)) {
    jointBox_->setObjectName("chartJoint");
    for (int j = 0; j < robot::kJoints; ++j)
        jointBox_->addItem(QString::fromStdString(gait::jointLabel(j)));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(jointBox_);
    layout->addWidget(plot_, 1);
    plot_->setMinimumHeight(140);
    plot_->addGraph();
    plot_->graph(0)->setName(tr("reference"));
    plot_->graph(0)->setPen(QPen(QColor(120, 120, 120), 1.5, Qt::DashLine));
    plot_->graph(0)->setLineStyle(QCPGraph::lsStepLeft);
    plot_->addGraph();
    plot_->graph(1)->setName(tr("measured"));
    plot_->graph(1)->setPen(QPen(QColor(30, 100, 200), 2));
    plot_->xAxis->setLabel(tr("robot time, s"));
    plot_->yAxis->setLabel(tr("angle, deg from neutral"));
    plot_->legend->setVisible(true);
    plot_->legend->setFont(font());
    connect(jointBox_, &QComboBox::currentIndexChanged, this, &JointTraceChart::setJoint);
    // CSV: the shown joint's reference and measured angle.
    PlotExporter::install(plot_, "joint-trace", [this] {
        CsvTable t = graphsTable(plot_);
        t.header.prepend("joint");
        t.text.insert(t.text.begin(), true);
        for (QStringList& row : t.rows)
            row.prepend(jointBox_->currentText());
        return t;
    });
    setJoint(joint_);
}

void JointTraceChart::append(double t_s, const robot::JointArray& refs,
                             const robot::JointArray& measured) {
    samples_.push_back({t_s, refs, measured});
    while (!samples_.empty() && samples_.front().t_s < t_s - window_s_)
        samples_.pop_front();
    dirty_ = true;
}

void JointTraceChart::clear() {
    samples_.clear();
    dirty_ = true;
    refresh();
}

void JointTraceChart::setJoint(int joint) {
    if (joint < 0 || joint >= robot::kJoints)
        return;
    joint_ = joint;
    const QSignalBlocker block(jointBox_);
    jointBox_->setCurrentIndex(joint);
    dirty_ = true;
    refresh();
}

void JointTraceChart::refresh() {
    if (!dirty_)
        return;
    dirty_ = false;
    QVector<double> t, ref, measured;
    for (const Sample& s : samples_) {
        t << s.t_s;
        ref << s.refs[joint_];
        measured << s.measured[joint_];
    }
    plot_->graph(0)->setData(t, ref, true);
    plot_->graph(1)->setData(t, measured, true);
    if (!t.isEmpty())
        plot_->xAxis->setRange(std::max(t.front(), t.back() - window_s_), t.back() + 0.2);
    plot_->rescaleAxes(true);
    if (!t.isEmpty())
        plot_->xAxis->setRange(std::max(t.front(), t.back() - window_s_), t.back() + 0.2);
    plot_->yAxis->scaleRange(1.2, plot_->yAxis->range().center());
    plot_->replot(QCustomPlot::rpQueuedReplot);
}

} // namespace gs::widgets
