#pragma once
// `gaitstudio --chart FILE.png [--size WxH] SUMMARY.csv`: the campaign chart (the paper's
// Fig. 14) of a campaign summary rendered offscreen into a PNG, with no main window, project,
// autosave or settings involved.
#include <QSize>
#include <QString>

namespace gs::studio {

/// Returns 0 on success, 1 with a message on stderr naming the file on failure.
int renderCampaignChart(const QString& summaryPath, const QString& pngPath, QSize size);

} // namespace gs::studio
