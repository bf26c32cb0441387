#include "widgets/reality_gap/identification_view.h"

#include "widgets/common/plot_export.h"

#include <qcustomplot.h>

#include <QHeaderView>
#include <QLabel>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

namespace gs::widgets {

namespace {
QTableWidget* makeTable(const QStringList& headers, QWidget* parent, const char* name) {
    auto* t = new QTableWidget(0, int(headers.size()), parent);
    t->setObjectName(name);
    t->setHorizontalHeaderLabels(headers);
    t->horizontalHeader()->setStretchLastSection(true);
    t->verticalHeader()->hide();
    t->setEditTriggers(QAbstractItemView::NoEditTriggers);
    t->setAlternatingRowColors(true);
    return t;
}
QString num(double v, int precision = 4) {
    return std::isfinite(v) ? QString::number(v, 'g', precision) : QString("\u2014");
}
} // namespace

IdentificationView::IdentificationView(QWidget* parent)
    : QWidget(parent), plot_(new QCustomPlot(this)), summary_(new QLabel(this)) {
    plot_->setObjectName("identificationPlot");
    plot_->addGraph();
    plot_->graph(0)->setPen(QPen(QColor(31, 119, 180), 2));
    plot_->graph(0)->setLineStyle(QCPGraph::lsStepLeft);
    plot_->xAxis->setLabel(tr("evaluations"));
    plot_->yAxis->setLabel(tr("error (eq. 8)"));
    plot_->setMinimumHeight(150);
    plot_->graph(0)->setName(tr("error (eq. 8)"));
    PlotExporter::install(plot_, "identification-progress");
    table1_ = makeTable({tr("Exp."), tr("Quantity"), tr("Measured"), tr("Sim. before"),
                         tr("Sim. after"), tr("Error before"), tr("Error after")},
                        this, "table1");
    parameters_ = makeTable(
        {tr("Parameter"), tr("Unit"), tr("Initial"), tr("Estimate"), tr("95 % interval"), tr("")},
        this, "parameterTable");
    summary_->setWordWrap(true);
    auto* split = new QSplitter(Qt::Vertical, this);
    split->addWidget(plot_);
    split->addWidget(table1_);
    split->addWidget(parameters_);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(summary_);
    layout->addWidget(split, 1);
    summary_->setText(tr("Add an effect (Diagnosis) or press Identify to fit the model."));
}

void IdentificationView::start(const QString& title) {
    points_ = 0;
    plot_->graph(0)->data()->clear();
    plot_->replot();
    summary_->setText(title);
}

void IdentificationView::addErrorPoint(int evaluations, double error) {
    if (!std::isfinite(error))
        return;
    plot_->graph(0)->addData(evaluations, error);
    ++points_;
    plot_->rescaleAxes();
    plot_->replot(QCustomPlot::rpQueuedReplot);
}

void IdentificationView::setResult(std::shared_ptr<const ident::IdentifyResult> r) {
    if (!r)
        return;
    if (points_ == 0)
        for (size_t i = 0; i < r->history.size(); ++i)
            addErrorPoint(int(i), r->history[i]);
    summary_->setText(tr("<b>Error %1 \u2192 %2</b> on the fit set (held out: %3 \u2192 %4), "
                         "%5 evaluations in %6 s%7")
                          .arg(num(r->errorBefore), num(r->errorAfter), num(r->heldOutBefore),
                               num(r->heldOutAfter))
                          .arg(r->evaluations)
                          .arg(r->wall_s, 0, 'f', 1)
                          .arg(r->cancelled ? tr(" (cancelled)") : QString()));
    table1_->setRowCount(int(r->table.size()));
    for (int i = 0; i < int(r->table.size()); ++i) {
        const ident::TableRow& t = r->table[i];
        const QStringList cells = {
            QString::fromStdString(t.id),
            QString::fromStdString(t.quantity),
            num(t.measured),
            num(t.simulatedBefore),
            num(t.simulatedAfter),
            QString("%1 (%2 %)").arg(num(t.errorBefore)).arg(t.errorPercentBefore, 0, 'f', 1),
            QString("%1 (%2 %)").arg(num(t.errorAfter)).arg(t.errorPercentAfter, 0, 'f', 1)};
        for (int c = 0; c < cells.size(); ++c)
            table1_->setItem(i, c, new QTableWidgetItem(cells[c]));
    }
    table1_->resizeColumnsToContents();
    parameters_->setRowCount(int(r->parameters.size()));
    for (int i = 0; i < int(r->parameters.size()); ++i) {
        const ident::ParameterEstimate& p = r->parameters[i];
        const QStringList cells = {QString::fromStdString(p.name),
                                   QString::fromStdString(p.unit),
                                   num(p.initial),
                                   num(p.value),
                                   QString("%1 \u2026 %2").arg(num(p.ciLow), num(p.ciHigh)),
                                   p.identifiable ? tr("identifiable")
                                                  : tr("\u26a0 unidentifiable")};
        for (int c = 0; c < cells.size(); ++c) {
            auto* item = new QTableWidgetItem(cells[c]);
            if (!p.identifiable)
                item->setForeground(QColor(190, 90, 0));
            parameters_->setItem(i, c, item);
        }
    }
    parameters_->resizeColumnsToContents();
}

} // namespace gs::widgets
