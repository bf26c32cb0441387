#include "chart_image.h"

#include "evo/campaign_summary.h"
#include "widgets/common/plot_export.h"
#include "widgets/evolution/campaign_chart.h"

#include <cstdio>

namespace gs::studio {

int renderCampaignChart(const QString& summaryPath, const QString& pngPath, QSize size) {
    if (summaryPath.isEmpty()) {
        std::fprintf(stderr, "gaitstudio: --chart needs a campaign summary CSV (gaitstudio "
                             "--chart fig14.png fig14.csv)\n");
        return 1;
    }
    evo::CampaignSummary summary;
    try {
        summary = evo::loadCampaignSummaryCsv(summaryPath.toStdString());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "gaitstudio: %s\n", e.what());
        return 1;
    }
    widgets::CampaignChart chart;
    chart.resize(size);
    chart.setSummary(summary);
    QString error;
    if (!widgets::exportPlot(chart.plot(), widgets::PlotFormat::Png, pngPath, {}, &error, size)) {
        std::fprintf(stderr, "gaitstudio: %s\n", qPrintable(error)); // names the path
        return 1;
    }
    std::printf("%s\n", qPrintable(pngPath));
    return 0;
}

} // namespace gs::studio
