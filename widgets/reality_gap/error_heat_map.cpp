#include "widgets/reality_gap/error_heat_map.h"

#include <QMouseEvent>
#include <QPainter>

#include <algorithm>
#include <cmath>
#include <limits>

namespace gs::widgets {

namespace {
QColor heat(double v) {
    if (!std::isfinite(v))
        return QColor(245, 245, 245);
    const double u = std::clamp(v / 0.5, 0.0, 1.0);
    // white -> orange -> dark red
    if (u < 0.5)
        return QColor::fromRgbF(1.0, 1.0 - 0.45 * u * 2, 1.0 - 0.9 * u * 2);
    const double w = (u - 0.5) * 2;
    return QColor::fromRgbF(1.0 - 0.45 * w, 0.55 - 0.5 * w, 0.1 - 0.05 * w);
}
} // namespace

ErrorHeatMap::ErrorHeatMap(QWidget* parent) : QWidget(parent) {
    setObjectName("errorHeatMap");
    setToolTip(tr("RMS error relative to the measured span; click a cell to plot it"));
}

void ErrorHeatMap::setResult(const ident::ComparisonResult* result) {
    rows_.clear();
    columns_.clear();
    values_.clear();
    scored_.clear();
    if (result) {
        for (const ident::ExperimentScore& s : result->experiments)
            for (const ident::ChannelError& c : s.channels)
                if (std::find(columns_.begin(), columns_.end(), c.channel) == columns_.end())
                    columns_.push_back(c.channel);
        const auto& known = ident::knownMeasuredChannels();
        std::sort(columns_.begin(), columns_.end(), [&](const auto& a, const auto& b) {
            return std::find(known.begin(), known.end(), a) <
                   std::find(known.begin(), known.end(), b);
        });
        for (const ident::ExperimentScore& s : result->experiments) {
            rows_.push_back(s.id);
            std::vector<double> row(columns_.size(), std::numeric_limits<double>::quiet_NaN());
            std::vector<bool> sc(columns_.size(), false);
            for (const ident::ChannelError& c : s.channels) {
                const size_t j =
                    std::find(columns_.begin(), columns_.end(), c.channel) - columns_.begin();
                row[j] = c.measuredSpan > 0 ? c.rms / c.measuredSpan : c.rms;
                sc[j] = c.scored;
            }
            values_.push_back(row);
            scored_.push_back(sc);
        }
    }
    updateGeometry();
    update();
}

double ErrorHeatMap::value(int row, int column) const {
    return values_.at(row).at(column);
}

QSize ErrorHeatMap::sizeHint() const {
    return {kLabel + int(columns_.size()) * kCell + 10, kHeader + int(rows_.size()) * kCell + 10};
}

void ErrorHeatMap::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), Qt::white);
    QFont f = font();
    f.setPixelSize(10);
    p.setFont(f);
    p.setPen(QColor(70, 70, 70));
    for (size_t j = 0; j < columns_.size(); ++j) {
        p.save();
        p.translate(kLabel + int(j) * kCell + kCell - 4, kHeader - 4);
        p.rotate(-60);
        p.drawText(0, 0, QString::fromStdString(columns_[j]));
        p.restore();
    }
    for (size_t i = 0; i < rows_.size(); ++i) {
        const int y = kHeader + int(i) * kCell;
        p.setPen(QColor(70, 70, 70));
        p.drawText(QRect(2, y, kLabel - 6, kCell), Qt::AlignVCenter | Qt::AlignRight,
                   QString::fromStdString(rows_[i]));
        for (size_t j = 0; j < columns_.size(); ++j) {
            const QRect cell(kLabel + int(j) * kCell, y, kCell - 1, kCell - 1);
            p.fillRect(cell, heat(values_[i][j]));
            if (scored_[i][j]) {
                p.setPen(QPen(QColor(30, 30, 30), 1));
                p.drawRect(cell.adjusted(0, 0, -1, -1));
            }
        }
    }
}

void ErrorHeatMap::mousePressEvent(QMouseEvent* event) {
    const QPoint pos = event->position().toPoint();
    const int j = (pos.x() - kLabel) / kCell, i = (pos.y() - kHeader) / kCell;
    if (pos.x() < kLabel || pos.y() < kHeader || i >= int(rows_.size()) ||
        j >= int(columns_.size()))
        return;
    emit cellClicked(QString::fromStdString(rows_[i]), QString::fromStdString(columns_[j]));
}

} // namespace gs::widgets
