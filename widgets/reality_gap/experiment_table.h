#pragma once
// The experiments of a comparison: id, title, setup, score, weight and the error F_j (eq. 7),
// the weighted error and the RMS distance; weight-0 (verification) experiments in italics.
#include "ident/compare.h"
#include "ident/dataset.h"

#include <QTableWidget>

namespace gs::widgets {

class ExperimentTable : public QTableWidget {
    Q_OBJECT
public:
    explicit ExperimentTable(QWidget* parent = nullptr);
    void setData(const ident::Dataset& data, const ident::ComparisonResult* result);
    /// The experiment id of a row ("" if none).
    QString experimentAt(int row) const;
    void selectExperiment(const QString& id);

signals:
    void experimentSelected(const QString& id);
};

} // namespace gs::widgets
