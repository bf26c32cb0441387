#include "widgets/reality_gap/experiment_table.h"

#include <QHeaderView>

namespace gs::widgets {

ExperimentTable::ExperimentTable(QWidget* parent) : QTableWidget(0, 7, parent) {
    setObjectName("experimentTable");
    setHorizontalHeaderLabels({tr("Experiment"), tr("Setup"), tr("Score"), tr("Weight"),
                               tr("Error F (m)"), tr("Weighted"), tr("RMS dist. (mm)")});
    // "What's this" (Help menu, Shift+F1) on the table and on each column.
    const QString whats[] = {
        tr("The experiment's id in the data set's dataset.json."),
        tr("<b>Setup</b>: <i>floor</i>, the robot walks on the floor; <i>stand</i>, the trunk "
           "is clamped above the floor and only the legs move."),
        tr("<b>Score</b>: what the comparison scores for this experiment. <i>trajectory</i>: "
           "the trunk's path over the whole run; <i>end_position</i>: only where the robot ends "
           "up (the paper's eq. 7)."),
        tr("<b>Weight</b> of the experiment in the fit's error (eq. 8). Weight 0 means "
           "<i>held out</i>: the experiment is replayed and reported but never fitted, so it "
           "checks whether an identified model predicts what it was not tuned on."),
        tr("<b>Error F</b>: the distance (m) between the measured and the simulated trunk, eq. "
           "7 of the paper, before weighting."),
        tr("<b>Weighted</b>: the error times the weight, the experiment's share of eq. 8."),
        tr("<b>RMS dist.</b>: the root-mean-square distance (mm) between the measured and the "
           "simulated trunk over the run.")};
    for (int c = 0; c < columnCount(); ++c)
        horizontalHeaderItem(c)->setWhatsThis(whats[c]);
    setWhatsThis(tr("<b>Experiments</b> of the open data set, one row each, with the score the "
                    "comparison gives the current model. Held-out experiments (weight 0) are "
                    "replayed but not fitted. Select a row to plot its channels and replay it."));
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
