#pragma once
// Live quality of the robot link: robot state, round-trip time, FEEDBACK rate, frames
// dropped, CRC failures and the feedback latency (SET_REFS sent → first FEEDBACK naming it);
// below, a chart of the round trip and the FEEDBACK rate over the connection (exportable).
#include "link/transport/link_stats.h"

#include <QElapsedTimer>
#include <QWidget>

class QCustomPlot;
class QLabel;

namespace gs::widgets {

class LinkStatusView : public QWidget {
    Q_OBJECT
public:
    explicit LinkStatusView(QWidget* parent = nullptr);

    void setState(const QString& text);
    void showStatistics(const link::LinkStatistics& stats, const link::RunningStats& latency_ms);
    void clear();

    QString stateText() const;
    QString statisticsText() const; // all figures in one line (tests, tooltips)
    QCustomPlot* plot() const { return plot_; }

private:
    QLabel* state_;
    QLabel* rtt_;
    QLabel* rate_;
    QLabel* dropped_;
    QLabel* crc_;
    QLabel* latency_;
    QCustomPlot* plot_;
    QElapsedTimer clock_;
};

} // namespace gs::widgets
