#include "widgets/reality_gap/bench_loop_view.h"

#include "widgets/common/plot_export.h"

#include <qcustomplot.h>

#include <QHeaderView>
#include <QLabel>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

namespace gs::widgets {

BenchLoopView::BenchLoopView(QWidget* parent)
    : QWidget(parent), plot_(new QCustomPlot(this)), table_(new QTableWidget(0, 5, this)),
      summary_(new QLabel(this)) {
    plot_->setObjectName("benchLoopChart");
    plot_->xAxis->setLabel(tr("diagnosis step (term added)"));
    plot_->yAxis->setLabel(tr("held-out error (rad)"));
    plot_->setMinimumHeight(180);
    PlotExporter::install(plot_, "bench-diagnosis-steps");
    table_->setObjectName("benchLoopSteps");
    table_->setHorizontalHeaderLabels(
        {tr("Step"), tr("Added"), tr("Held out before (rad)"), tr("After (rad)"), tr("Evidence")});
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->verticalHeader()->hide();
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    summary_->setWordWrap(true);
    summary_->setText(tr("Diagnose runs the loop on the bench data: add the term that lowers the "
                         "held-out error most, identify again, until none is significant."));
    auto* split = new QSplitter(Qt::Vertical, this);
    split->addWidget(plot_);
    split->addWidget(table_);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(summary_);
    layout->addWidget(split, 1);
}

void BenchLoopView::setStatus(const QString& text) {
    summary_->setText(text);
}

std::vector<double> BenchLoopView::chartedErrors() const {
    std::vector<double> out;
    if (!result_)
        return out;
    out.push_back(result_->steps.empty() ? result_->startFit.heldOutAfter_rad
                                         : result_->steps.front().heldOutBefore_rad);
    for (const auto& s : result_->steps)
        if (s.added != "none")
            out.push_back(s.heldOutAfter_rad);
    return out;
}

void BenchLoopView::setResult(std::shared_ptr<const ident::BenchDiagnoseResult> result) {
    result_ = std::move(result);
    plot_->clearPlottables();
    table_->setRowCount(0);
    if (!result_)
        return;
    const std::vector<double> errors = chartedErrors();
    QVector<double> x, y;
    QVector<QString> labels{tr("start")};
    for (size_t i = 0; i < errors.size(); ++i) {
        x.push_back(double(i));
        y.push_back(errors[i]);
    }
    for (const auto& s : result_->steps)
        if (s.added != "none")
            labels.push_back(QString("+ %1").arg(QString::fromStdString(s.added)));
    auto* bars = new QCPBars(plot_->xAxis, plot_->yAxis);
    bars->setName(tr("held-out angle error"));
    bars->setBrush(QColor(31, 119, 180, 170));
    bars->setPen(QPen(QColor(31, 119, 180)));
    bars->setWidth(0.6);
    bars->setData(x, y);
    auto ticker = QSharedPointer<QCPAxisTickerText>::create();
    ticker->addTicks(x, labels);
    plot_->xAxis->setTicker(ticker);
    plot_->xAxis->setRange(-0.6, double(errors.size()) - 0.4);
    plot_->yAxis->setRange(
        0, (errors.empty() ? 0.1 : *std::max_element(errors.begin(), errors.end())) * 1.15);
    plot_->replot();
    for (size_t i = 0; i < result_->steps.size(); ++i) {
        const auto& s = result_->steps[i];
        const int row = table_->rowCount();
        table_->insertRow(row);
        const QString window = s.added == "none"
                                   ? tr("no candidate significant")
                                   : tr("%1, t = %2\u2013%3 s: %4 \u2192 %5 rad")
                                         .arg(QString::fromStdString(s.window.experiment))
                                         .arg(s.window.t0_s, 0, 'g', 3)
                                         .arg(s.window.t1_s, 0, 'g', 3)
                                         .arg(s.window.before_rad, 0, 'f', 3)
                                         .arg(s.window.after_rad, 0, 'f', 3);
        const QStringList cells = {QString::number(i + 1), QString::fromStdString(s.added),
                                   QString::number(s.heldOutBefore_rad, 'f', 4),
                                   QString::number(s.heldOutAfter_rad, 'f', 4), window};
        for (int c = 0; c < cells.size(); ++c) {
            auto* item = new QTableWidgetItem(cells[c]);
            if (c == 4)
                item->setToolTip(QString::fromStdString(s.explanation));
            table_->setItem(row, c, item);
        }
    }
    table_->resizeColumnsToContents();
    summary_->setText(tr("Held-out mean absolute angle error %1 \u2192 %2 rad in %3 steps (%4 s)")
                          .arg(errors.front(), 0, 'f', 4)
                          .arg(errors.back(), 0, 'f', 4)
                          .arg(errors.size() - 1)
                          .arg(result_->wall_s, 0, 'f', 0));
}

} // namespace gs::widgets
