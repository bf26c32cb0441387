#include "widgets/reality_gap/experiment_table.h"

#include <QHeaderView>

namespace gs::widgets {

ExperimentTable::ExperimentTable(QWidget* parent) : QTableWidget(0, 7, parent) {
    setObjectName("experimentTable");
    setHorizontalHeaderLabels({tr("Experiment"), tr("Setup"), tr("Score"), tr("Weight"),
                               tr("Error F (m)"), tr("Weighted"), tr("RMS dist. (mm)")});
    horizontalHeader()->setStretchLastSection(true);
    verticalHeader()->hide();
    setSelectionBehavior(SelectRows);
    setSelectionMode(SingleSelection);
    setEditTriggers(NoEditTriggers);
    setAlternatingRowColors(true);
    setSortingEnabled(false);
    verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 6);
    connect(this, &QTableWidget::currentCellChanged, this, [this](int row, int, int, int) {
        if (row >= 0)
            emit experimentSelected(experimentAt(row));
    });
}

void ExperimentTable::setData(const ident::Dataset& data, const ident::ComparisonResult* result) {
    setRowCount(int(data.experiments.size()));
    for (int i = 0; i < int(data.experiments.size()); ++i) {
        const ident::Experiment& e = data.experiments[i];
        const ident::ExperimentScore* s = nullptr;
        if (result)
            for (const auto& score : result->experiments)
                if (score.id == e.id)
                    s = &score;
        const QStringList cells = {QString::fromStdString(e.id),
                                   QString::fromStdString(ident::setupName(e.setup)),
                                   QString::fromStdString(ident::scoreName(e.score)),
                                   QString::number(e.weight),
                                   s ? QString::number(s->error, 'g', 4) : QString("\u2014"),
                                   s ? QString::number(s->weighted, 'g', 4) : QString("\u2014"),
                                   s ? QString::number(s->rmsDistance * 1000, 'f', 1)
                                     : QString("\u2014")};
        for (int c = 0; c < cells.size(); ++c) {
            auto* item = new QTableWidgetItem(cells[c]);
            item->setToolTip(QString::fromStdString(e.title));
            if (e.weight == 0) {
                QFont f = item->font();
                f.setItalic(true);
                item->setFont(f);
            }
            if (s && s->blewUp)
                item->setForeground(QColor(200, 30, 30));
            setItem(i, c, item);
        }
    }
    resizeColumnsToContents();
}

QString ExperimentTable::experimentAt(int row) const {
    const QTableWidgetItem* it = item(row, 0);
    return it ? it->text() : QString();
}

void ExperimentTable::selectExperiment(const QString& id) {
    for (int r = 0; r < rowCount(); ++r)
        if (experimentAt(r) == id)
            selectRow(r);
}

} // namespace gs::widgets
