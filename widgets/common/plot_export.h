#pragma once
// Every chart's export: one context menu (PNG, SVG, PDF, CSV of the plotted data) installed on
// a QCustomPlot. Images come from QCustomPlot's own export (savePng, savePdf; SVG through
// QSvgGenerator), CSV from the chart's data (RFC 4180: text fields quoted, quotes doubled).
// Every file is written beside its target and renamed over it, so a failed export never
// leaves half a file; a failure is shown to the user in a message naming the path and why.
#include <QObject>
#include <QSize>
#include <QString>
#include <QStringList>

#include <functional>
#include <vector>

class QCustomPlot;
class QMenu;

namespace gs::widgets {

enum class PlotFormat { Png, Svg, Pdf, Csv };
QString formatSuffix(PlotFormat format); ///< "png", "svg", "pdf", "csv"

/// A table of plotted data. `text[c]` marks text columns (quoted in every row); the header is
/// always quoted. Number cells are written as given.
struct CsvTable {
    QStringList header;
    std::vector<bool> text;
    std::vector<QStringList> rows;
};

/// One RFC 4180 field: `"` + value with every `"` doubled + `"`.
QString csvQuoted(const QString& value);
/// The whole table, CRLF line ends as RFC 4180 says.
QByteArray csvText(const CsvTable& table);
/// Every graph of `plot` in long form: series name, x-axis label, x, y-axis label, y.
CsvTable graphsTable(const QCustomPlot* plot);

/// Writes `plot` (or, for Csv, `table`) to `path`, images at `size` (default: the plot's own,
/// 800 x 500 if it was never laid out). False with `error` set (path and reason).
bool exportPlot(QCustomPlot* plot, PlotFormat format, const QString& path, const CsvTable& table,
                QString* error, QSize size = {});

/// The export menu of one chart. Installed as a child of the plot (objectName
/// "plotExporter"); right-click opens the menu with the chart's own actions first.
class PlotExporter : public QObject {
    Q_OBJECT
public:
    using TableSource = std::function<CsvTable()>;
    using MenuExtras = std::function<void(QMenu*)>;

    /// `baseName` names the suggested file ("fitness" → fitness.png); `table` gives the CSV
    /// (default: graphsTable of the plot); `beforeExport` runs before an image is written.
    static PlotExporter* install(QCustomPlot* plot, const QString& baseName, TableSource table = {},
                                 MenuExtras extras = {});
    void setBeforeExport(std::function<void()> f) { beforeExport_ = std::move(f); }

    QCustomPlot* plot() const { return plot_; }
    QString baseName() const { return baseName_; }
    CsvTable table() const;
    /// Writes the file; on failure shows a message box (objectName "exportError", non-blocking)
    /// and returns false. lastError() keeps the message.
    bool exportTo(PlotFormat format, const QString& path, QSize size = {});
    QString lastError() const { return lastError_; }
    /// The menu right-click shows (the caller owns it).
    QMenu* buildMenu(QWidget* parent);

private:
    PlotExporter(QCustomPlot* plot, const QString& baseName, TableSource table, MenuExtras extras);
    void askAndExport(PlotFormat format);

    QCustomPlot* plot_;
    QString baseName_;
    TableSource table_;
    MenuExtras extras_;
    std::function<void()> beforeExport_;
    QString lastError_;
};

} // namespace gs::widgets
