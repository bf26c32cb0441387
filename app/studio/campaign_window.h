#pragma once
// A campaign summary opened in the studio (File ▸ Open campaign summary, a drop, the command
// line): its own window with the campaign chart (the paper's Fig. 14), titled with the file
// name. One window per file; opening the file again reloads it.
#include "evo/campaign_summary.h"

#include <QWidget>

namespace gs::widgets {
class CampaignChart;
}

namespace gs::studio {

class CampaignWindow : public QWidget {
    Q_OBJECT
public:
    CampaignWindow(const QString& path, QWidget* parent);

    QString path() const { return path_; }
    void setSummary(const evo::CampaignSummary& summary);
    widgets::CampaignChart* chart() const { return chart_; }

private:
    QString path_;
    widgets::CampaignChart* chart_;
};

} // namespace gs::studio
