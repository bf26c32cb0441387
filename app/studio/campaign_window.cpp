#include "campaign_window.h"

#include "widgets/evolution/campaign_chart.h"

#include <QFileInfo>
#include <QVBoxLayout>

namespace gs::studio {

CampaignWindow::CampaignWindow(const QString& path, QWidget* parent)
    : QWidget(parent, Qt::Window), path_(path), chart_(new widgets::CampaignChart(this)) {
    setObjectName("campaignWindow");
    setAttribute(Qt::WA_DeleteOnClose);
    setWindowTitle(tr("%1 \u2014 campaign summary").arg(QFileInfo(path).fileName()));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(chart_);
    resize(900, 560);
}

void CampaignWindow::setSummary(const evo::CampaignSummary& summary) {
    chart_->setSummary(summary);
}

} // namespace gs::studio
