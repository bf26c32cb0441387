#include "widgets/reality_gap/identification_view.h"

#include "ident/table1.h"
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
    table1_ = makeTable({tr("Gait"), tr("Measured (m/s)"), tr("Sim. before (m/s)"),
                         tr("Sim. after (m/s)"), tr("Error before (%)"), tr("Error after (%)")},
                        this, "table1");
    table1_->setToolTip(tr("The paper's Table 1: forward speed of each gait experiment, measured "
                           "and simulated before and after identification, and the relative "
                           "error of the simulated speed (* verification gait, not fitted)"));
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

void IdentificationView::start(const QString& title, double errorInUse) {
    points_ = 0;
    plot_->graph(0)->data()->clear();
    inUse_ = errorInUse;
    before_ = errorInUse;
    after_ = std::nan("");
    kept_ = adopted_ = false;
    result_.reset();
    if (std::isfinite(errorInUse))
        addErrorPoint(0, errorInUse);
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

double IdentificationView::plottedFirst() const {
    const auto data = plot_->graph(0)->data();
    return data->isEmpty() ? std::nan("") : data->constBegin()->value;
}

double IdentificationView::plottedLast() const {
    const auto data = plot_->graph(0)->data();
    return data->isEmpty() ? std::nan("") : (data->constEnd() - 1)->value;
}

QString IdentificationView::headline() const {
    return summary_->text();
}

void IdentificationView::setKeptError(double compareTotal, bool adopted) {
    if (!result_ || !std::isfinite(compareTotal) || !std::isfinite(inUse_))
        return; // without the error seen before, the headline stays on the fit set
    kept_ = true;
    adopted_ = adopted;
    after_ = compareTotal;
    const auto data = plot_->graph(0)->data();
    const double x = data->isEmpty() ? 0.0 : (data->constEnd() - 1)->key;
    addErrorPoint(int(x) + 1, compareTotal);
    showHeadline();
}

void IdentificationView::showHeadline() {
    const ident::IdentifyResult& r = *result_;
    QString what;
    if (!std::isfinite(inUse_))
        what = tr("on the fit set");
    else if (!kept_)
        what = tr("comparing the identified model\u2026");
    else if (adopted_)
        what = tr("compare total: the model in use \u2192 the identified model, now in use");
    else
        what = tr("compare total: the identified model was not better, the model in use stays");
    summary_->setText(tr("<b>Error %1 \u2192 %2</b> (%3). Fit set %4 \u2192 %5, held out %6 "
                         "\u2192 %7; %8 evaluations in %9 s%10")
                          .arg(num(before_), num(after_), what, num(r.errorBefore),
                               num(r.errorAfter), num(r.heldOutBefore), num(r.heldOutAfter))
                          .arg(r.evaluations)
                          .arg(r.wall_s, 0, 'f', 1)
                          .arg(r.cancelled ? tr(" (cancelled)") : QString()));
}

void IdentificationView::setResult(std::shared_ptr<const ident::IdentifyResult> r) {
    if (!r)
        return;
    result_ = r;
    if (points_ == 0 || (points_ == 1 && std::isfinite(inUse_)))
        for (size_t i = 0; i < r->history.size(); ++i)
            addErrorPoint(int(i) + 1, r->history[i]);
    kept_ = false;
    if (std::isfinite(inUse_)) {
        after_ = std::nan(""); // the compare total of the model kept follows (setKeptError)
    } else {
        before_ = r->errorBefore;
        after_ = r->errorAfter;
    }
    showHeadline();
    const ident::Table1 t1 = ident::paperTable1({*r}, {});
    table1_->setRowCount(int(t1.rows.size()));
    for (int i = 0; i < int(t1.rows.size()); ++i) {
        const ident::Table1Row& t = t1.rows[size_t(i)];
        const QStringList cells = {QString::fromStdString(t.id) + (t.heldOut ? "*" : ""),
                                   num(t.measured_mps),
                                   num(t.before_mps),
                                   num(t.afterMean_mps),
                                   QString::number(t.errorBefore_pct, 'f', 1),
                                   QString::number(t.errorAfterMean_pct, 'f', 1)};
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
            if (!p.identifiable) {
                item->setForeground(QColor(190, 90, 0));
                item->setToolTip(QString::fromStdString(p.problem));
            }
            parameters_->setItem(i, c, item);
        }
    }
    parameters_->resizeColumnsToContents();
}

} // namespace gs::widgets
