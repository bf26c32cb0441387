#include "widgets/reality_gap/diagnosis_view.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace gs::widgets {

DiagnosisView::DiagnosisView(QWidget* parent)
    : QWidget(parent), table_(new QTableWidget(0, 6, this)), verdict_(new QLabel(this)),
      add_(new QPushButton(tr("Add effect and re-identify"), this)) {
    table_->setObjectName("diagnosisTable");
    table_->setHorizontalHeaderLabels({tr("Effect"), tr("Joint"), tr("Held-out before"),
                                       tr("Held-out after"), tr("\u0394BIC"), tr("Note")});
    const QString whats[] = {
        tr("The physical effect added to the model as a candidate (backlash, a weak servo, "
           "foot friction, a sensor offset, ...)."),
        tr("The joint the effect is placed on, where it acts on one joint."),
        tr("<b>Held-out before</b>: the error on the held-out experiments (weight 0, never "
           "fitted) of the base model, without the effect."),
        tr("<b>Held-out after</b>: the held-out error once the effect is added and the model "
           "identified again. A real missing effect lowers it; an effect that only fits noise "
           "does not."),
        tr("<b>\u0394BIC</b>: the change of the Bayesian information criterion when the effect "
           "is added, n ln(RSS with / RSS without) + k ln n, over the n residuals of the fit "
           "experiments, k the effect's parameters. Negative: the better fit pays for the added "
           "parameters; a candidate needs below \u221210 to count. Positive: not worth its "
           "parameters."),
        tr("Why a candidate was ranked as it was, or why it was set aside.")};
    for (int c = 0; c < table_->columnCount(); ++c)
        table_->horizontalHeaderItem(c)->setWhatsThis(whats[c]);
    table_->setWhatsThis(
        tr("<b>Diagnosis</b>: each candidate effect added to the model in turn and the model "
           "identified again, ranked by the held-out error and \u0394BIC. The verdict names the "
           "effect that explains the residual, or none."));
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->verticalHeader()->hide();
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    verdict_->setWordWrap(true);
    verdict_->setObjectName("verdict");
    verdict_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    verdict_->setText(tr("Diagnose ranks the effects the model may be missing."));
    add_->setObjectName("addEffect");
    add_->setEnabled(false);
    add_->setToolTip(tr("Enable the selected effect and identify the model again"));
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(verdict_);
    layout->addWidget(table_, 1);
    auto* row = new QHBoxLayout;
    row->addStretch(1);
    row->addWidget(add_);
    layout->addLayout(row);
    connect(table_, &QTableWidget::itemSelectionChanged, this,
            [this] { add_->setEnabled(selected() != nullptr); });
    connect(add_, &QPushButton::clicked, this, [this] {
        if (const ident::CandidateResult* c = selected())
            emit addEffect(*c);
    });
}

const ident::CandidateResult* DiagnosisView::selected() const {
    const int row = table_->currentRow();
    if (!result_ || row < 0 || row >= int(result_->ranking.size()) ||
        table_->selectedItems().isEmpty())
        return nullptr;
    return &result_->ranking[row];
}

void DiagnosisView::setResult(std::shared_ptr<const ident::DiagnoseResult> result) {
    result_ = std::move(result);
    table_->setRowCount(0);
    if (!result_)
        return;
    verdict_->setText(tr("<b>Verdict: %1</b><br>%2")
                          .arg(QString::fromStdString(result_->verdict).toHtmlEscaped(),
                               QString::fromStdString(result_->explanation).toHtmlEscaped()));
    table_->setRowCount(int(result_->ranking.size()));
    for (int i = 0; i < int(result_->ranking.size()); ++i) {
        const ident::CandidateResult& c = result_->ranking[i];
        // eq. 7 distances in metres, or the all-channel measure in (residual / noise)^2
        const QString unit =
            c.measure == ident::ErrorMeasure::AllChannels ? tr(" \u03c7\u00b2") : tr(" m");
        const QStringList cells = {QString::fromStdString(c.effect),
                                   QString::fromStdString(c.joint),
                                   QString::number(c.heldoutBefore, 'g', 4) + unit,
                                   QString::number(c.heldoutAfter, 'g', 4) + unit,
                                   QString::number(c.deltaBic, 'f', 1),
                                   QString::fromStdString(c.note)};
        for (int col = 0; col < cells.size(); ++col) {
            auto* item = new QTableWidgetItem(cells[col]);
            if (c.significant) {
                QFont f = item->font();
                f.setBold(true);
                item->setFont(f);
            }
            table_->setItem(i, col, item);
        }
    }
    table_->resizeColumnsToContents();
    if (!result_->ranking.empty())
        table_->selectRow(0);
}

} // namespace gs::widgets
