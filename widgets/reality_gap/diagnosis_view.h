#pragma once
// The diagnosis: candidate effects ranked by how much they cut the held-out error (with the
// BIC penalty), the verdict and its explanation, and "Add effect" for the selected candidate.
#include "ident/diagnose.h"

#include <QWidget>

#include <memory>

class QLabel;
class QPushButton;
class QTableWidget;

namespace gs::widgets {

class DiagnosisView : public QWidget {
    Q_OBJECT
public:
    explicit DiagnosisView(QWidget* parent = nullptr);
    void setResult(std::shared_ptr<const ident::DiagnoseResult> result);
    QTableWidget* table() const { return table_; }
    QPushButton* addButton() const { return add_; }
    /// The selected candidate (null if none).
    const ident::CandidateResult* selected() const;

signals:
    /// "Add effect": the candidate's model (effect enabled, fitted) to re-identify from.
    void addEffect(const gs::ident::CandidateResult& candidate);

private:
    std::shared_ptr<const ident::DiagnoseResult> result_;
    QTableWidget* table_;
    QLabel* verdict_;
    QPushButton* add_;
};

} // namespace gs::widgets
