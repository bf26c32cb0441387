#include "widgets/reality_gap/error_heat_map.h"

#include "widgets/common/plot_export.h"

#include <qcustomplot.h>

#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <limits>

namespace gs::widgets {

namespace {
constexpr double kWorst = 0.5; // relative error shown darkest

QCPColorGradient heatGradient() {
    QCPColorGradient g;
    g.clearColorStops();
    g.setColorStopAt(0.0, QColor(255, 255, 255));
    g.setColorStopAt(0.5, QColor::fromRgbF(1.0, 0.55, 0.1));
    g.setColorStopAt(1.0, QColor::fromRgbF(0.55, 0.05, 0.05));
    g.setColorInterpolation(QCPColorGradient::ciRGB);
    g.setNanHandling(QCPColorGradient::nhNanColor);
    g.setNanColor(QColor(235, 235, 235));
    g.setLevelCount(256);
    return g;
}
} // namespace

ErrorHeatMap::ErrorHeatMap(QWidget* parent) : QWidget(parent), plot_(new QCustomPlot(this)) {
    setObjectName("errorHeatMap");
    plot_->setObjectName("heatMapPlot");
    plot_->setToolTip(tr("RMS error relative to the measured span; click a cell to plot it. "
                         "Wheel: zoom, drag: pan, double-click: fit, right-click: export"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(plot_);
    plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    map_ = new QCPColorMap(plot_->xAxis, plot_->yAxis);
    map_->setName(tr("relative error"));
    map_->setGradient(heatGradient());
    map_->setDataRange(QCPRange(0, kWorst));
    map_->setInterpolate(false);
    scale_ = new QCPColorScale(plot_);
    plot_->plotLayout()->addElement(0, 1, scale_);
    scale_->setType(QCPAxis::atRight);
    scale_->setGradient(heatGradient());
    scale_->setDataRange(QCPRange(0, kWorst));
    scale_->axis()->setLabel(tr("RMS / measured span"));
    scale_->setBarWidth(10);
    auto* group = new QCPMarginGroup(plot_);
    plot_->axisRect()->setMarginGroup(QCP::msBottom | QCP::msTop, group);
    scale_->setMarginGroup(QCP::msBottom | QCP::msTop, group);
    plot_->yAxis->setRangeReversed(true); // first experiment on top
    plot_->xAxis->setTickLabelRotation(60);
    plot_->xAxis->grid()->setVisible(false);
    plot_->yAxis->grid()->setVisible(false);
    QFont small = font();
    small.setPixelSize(10);
    plot_->xAxis->setTickLabelFont(small);
    plot_->yAxis->setTickLabelFont(small);
    plot_->xAxis->setTicker(QSharedPointer<QCPAxisTickerText>(new QCPAxisTickerText));
    plot_->yAxis->setTicker(QSharedPointer<QCPAxisTickerText>(new QCPAxisTickerText));
    plot_->xAxis->setSubTicks(false);
    plot_->yAxis->setSubTicks(false);

    connect(plot_, &QCustomPlot::mousePress, this,
            [this](QMouseEvent* e) { pressPos_ = e->position().toPoint(); });
    connect(plot_, &QCustomPlot::mouseRelease, this, [this](QMouseEvent* e) {
        const QPoint pos = e->position().toPoint();
        if (e->button() == Qt::LeftButton && (pos - pressPos_).manhattanLength() <= 3)
            clicked(pos);
    });
    connect(plot_, &QCustomPlot::mouseDoubleClick, this, [this] {
        fit();
        plot_->replot();
    });
    exporter_ = PlotExporter::install(plot_, "error-heat-map", [this] {
        CsvTable t;
        t.header = {"experiment", "channel", "relative_error", "scored"};
        t.text = {true, true, false, false};
        for (size_t i = 0; i < rows_.size(); ++i)
            for (size_t j = 0; j < columns_.size(); ++j)
                if (std::isfinite(values_[i][j]))
                    t.rows.push_back(
                        {QString::fromStdString(rows_[i]), QString::fromStdString(columns_[j]),
                         QString::number(values_[i][j], 'g', 10), scored_[i][j] ? "1" : "0"});
        return t;
    });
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
    const int nx = std::max(1, columns()), ny = std::max(1, rows());
    map_->data()->setSize(nx, ny);
    map_->data()->setRange(QCPRange(0, nx - 1), QCPRange(0, ny - 1));
    map_->data()->fill(std::numeric_limits<double>::quiet_NaN());
    for (int i = 0; i < rows(); ++i)
        for (int j = 0; j < columns(); ++j)
            map_->data()->setCell(j, i, values_[i][j]);
    map_->setVisible(rows() > 0 && columns() > 0);
    auto xTicks = qSharedPointerCast<QCPAxisTickerText>(plot_->xAxis->ticker());
    auto yTicks = qSharedPointerCast<QCPAxisTickerText>(plot_->yAxis->ticker());
    xTicks->clear();
    yTicks->clear();
    for (int j = 0; j < columns(); ++j)
        xTicks->addTick(j, QString::fromStdString(columns_[j]));
    for (int i = 0; i < rows(); ++i)
        yTicks->addTick(i, QString::fromStdString(rows_[i]));
    plot_->clearItems();
    for (int i = 0; i < rows(); ++i)
        for (int j = 0; j < columns(); ++j) {
            if (!scored_[i][j])
                continue;
            auto* outline = new QCPItemRect(plot_);
            outline->topLeft->setCoords(j - 0.5, i - 0.5);
            outline->bottomRight->setCoords(j + 0.5, i + 0.5);
            outline->setPen(QPen(QColor(30, 30, 30), 1.2));
            outline->setBrush(Qt::NoBrush);
            outline->setSelectable(false);
        }
    fit();
    updateGeometry();
    plot_->replot();
}

void ErrorHeatMap::fit() {
    plot_->xAxis->setRange(-0.5, std::max(1, columns()) - 0.5);
    plot_->yAxis->setRange(-0.5, std::max(1, rows()) - 0.5);
}

double ErrorHeatMap::value(int row, int column) const {
    return values_.at(row).at(column);
}

QPoint ErrorHeatMap::cellCentre(int row, int column) const {
    return QPointF(plot_->xAxis->coordToPixel(column), plot_->yAxis->coordToPixel(row)).toPoint();
}

QSize ErrorHeatMap::sizeHint() const {
    return {160 + std::max(8, columns()) * 16, 120 + std::max(6, rows()) * 16};
}

void ErrorHeatMap::clicked(const QPoint& pos) {
    if (!plot_->axisRect()->rect().contains(pos))
        return;
    const int j = int(std::lround(plot_->xAxis->pixelToCoord(pos.x())));
    const int i = int(std::lround(plot_->yAxis->pixelToCoord(pos.y())));
    if (i < 0 || j < 0 || i >= rows() || j >= columns())
        return;
    emit cellClicked(QString::fromStdString(rows_[i]), QString::fromStdString(columns_[j]));
}

} // namespace gs::widgets
