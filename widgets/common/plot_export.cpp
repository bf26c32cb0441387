#include "widgets/common/plot_export.h"

#include "common/atomic_file.h"
#include "widgets/common/last_folder.h"

#include <qcustomplot.h>

#include <QBuffer>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QSvgGenerator>
#include <QTemporaryFile>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

namespace gs::widgets {

namespace {

QString number(double v) {
    return std::isfinite(v) ? QString::number(v, 'g', 10) : QString();
}

/// Image size: the plot's own, or 800 x 500 when it was never laid out (hidden, tests).
QSize exportSize(const QCustomPlot* plot, QSize wanted) {
    if (wanted.width() > 0 && wanted.height() > 0)
        return wanted;
    return plot->width() >= 50 && plot->height() >= 50 ? plot->size() : QSize(800, 500);
}

QString folderProblem(const QString& path) {
    const QFileInfo target(path);
    const QFileInfo folder(target.absolutePath());
    if (!folder.exists())
        return QObject::tr("the folder %1 does not exist").arg(folder.filePath());
    if (!folder.isDir())
        return QObject::tr("%1 is not a folder").arg(folder.filePath());
    if (target.isDir())
        return QObject::tr("it is a folder");
    return {};
}

/// Lets `write` fill a temporary file beside `path`, then renames it over `path`.
bool writeBeside(const QString& path, const std::function<bool(const QString&)>& write,
                 QString* why) {
    QTemporaryFile tmp(QFileInfo(path).absolutePath() + "/." + QFileInfo(path).fileName() +
                       ".XXXXXX");
    if (!tmp.open()) {
        *why = tmp.errorString();
        return false;
    }
    tmp.close();
    if (!write(tmp.fileName())) {
        *why = QObject::tr("the chart could not be drawn into the file");
        return false;
    }
    QFile::setPermissions(tmp.fileName(), QFile::ReadOwner | QFile::WriteOwner | QFile::ReadGroup |
                                              QFile::ReadOther);
    if (std::rename(QFile::encodeName(tmp.fileName()).constData(),
                    QFile::encodeName(path).constData()) != 0) {
        *why = QString::fromLocal8Bit(std::strerror(errno));
        return false;
    }
    return true;
}

QByteArray svgBytes(QCustomPlot* plot, QSize size) {
    QBuffer buffer;
    buffer.open(QIODevice::WriteOnly);
    QSvgGenerator svg;
    svg.setOutputDevice(&buffer);
    svg.setSize(size);
    svg.setViewBox(QRect(QPoint(0, 0), size));
    svg.setTitle(plot->objectName());
    svg.setDescription(QObject::tr("Gait Studio chart"));
    QCPPainter painter;
    if (!painter.begin(&svg))
        return {};
    plot->toPainter(&painter, size.width(), size.height());
    painter.end();
    return buffer.data();
}

} // namespace

QString formatSuffix(PlotFormat format) {
    switch (format) {
    case PlotFormat::Png:
        return "png";
    case PlotFormat::Svg:
        return "svg";
    case PlotFormat::Pdf:
        return "pdf";
    case PlotFormat::Csv:
        return "csv";
    }
    return {};
}

QString csvQuoted(const QString& value) {
    QString v = value;
    v.replace('"', "\"\"");
    return '"' + v + '"';
}

QByteArray csvText(const CsvTable& table) {
    QString out;
    QStringList header;
    for (const QString& h : table.header)
        header << csvQuoted(h);
    out += header.join(',') + "\r\n";
    for (const QStringList& row : table.rows) {
        QStringList cells;
        for (int c = 0; c < row.size(); ++c) {
            const bool text = size_t(c) < table.text.size() && table.text[c];
            cells << (text ? csvQuoted(row[c]) : row[c]);
        }
        out += cells.join(',') + "\r\n";
    }
    return out.toUtf8();
}

CsvTable graphsTable(const QCustomPlot* plot) {
    CsvTable t;
    t.header = {"series", "x_axis", "x", "y_axis", "y"};
    t.text = {true, true, false, true, false};
    for (int g = 0; g < plot->graphCount(); ++g) {
        const QCPGraph* graph = plot->graph(g);
        if (!graph->visible() || graph->data()->isEmpty())
            continue;
        const QString name = graph->name().isEmpty() ? (graph->valueAxis()->label().isEmpty()
                                                            ? QObject::tr("graph %1").arg(g + 1)
                                                            : graph->valueAxis()->label())
                                                     : graph->name();
        const QString xLabel = graph->keyAxis()->label(), yLabel = graph->valueAxis()->label();
        for (const QCPGraphData& d : *graph->data())
            t.rows.push_back({name, xLabel, number(d.key), yLabel, number(d.value)});
    }
    return t;
}

bool exportPlot(QCustomPlot* plot, PlotFormat format, const QString& path, const CsvTable& table,
                QString* error, QSize wanted) {
    const QSize s = exportSize(plot, wanted);
    QString why = folderProblem(path);
    if (why.isEmpty()) {
        try {
            switch (format) {
            case PlotFormat::Png: {
                writeBeside(
                    path, [&](const QString& f) { return plot->savePng(f, s.width(), s.height()); },
                    &why);
                break;
            }
            case PlotFormat::Pdf: {
                writeBeside(
                    path, [&](const QString& f) { return plot->savePdf(f, s.width(), s.height()); },
                    &why);
                break;
            }
            case PlotFormat::Svg: {
                const QByteArray svg = svgBytes(plot, s);
                if (svg.isEmpty())
                    why = QObject::tr("the chart could not be drawn as SVG");
                else
                    writeFileAtomically(path.toStdString(), svg.toStdString());
                break;
            }
            case PlotFormat::Csv:
                writeFileAtomically(path.toStdString(), csvText(table).toStdString());
                break;
            }
        } catch (const std::exception& e) {
            why = QString::fromStdString(e.what());
        }
    }
    if (why.isEmpty())
        return true;
    if (error)
        *error = QObject::tr("Cannot write %1: %2").arg(path, why);
    return false;
}

PlotExporter::PlotExporter(QCustomPlot* plot, const QString& baseName, TableSource table,
                           MenuExtras extras)
    : QObject(plot), plot_(plot), baseName_(baseName), table_(std::move(table)),
      extras_(std::move(extras)) {
    setObjectName("plotExporter");
}

PlotExporter* PlotExporter::install(QCustomPlot* plot, const QString& baseName, TableSource table,
                                    MenuExtras extras) {
    auto* e = new PlotExporter(plot, baseName, std::move(table), std::move(extras));
    plot->setContextMenuPolicy(Qt::CustomContextMenu);
    connect(plot, &QWidget::customContextMenuRequested, e, [e](const QPoint& pos) {
        std::unique_ptr<QMenu> menu(e->buildMenu(e->plot_));
        menu->exec(e->plot_->mapToGlobal(pos));
    });
    return e;
}

CsvTable PlotExporter::table() const {
    return table_ ? table_() : graphsTable(plot_);
}

bool PlotExporter::exportTo(PlotFormat format, const QString& path, QSize size) {
    if (format != PlotFormat::Csv && beforeExport_)
        beforeExport_();
    const CsvTable data = format == PlotFormat::Csv ? table() : CsvTable{};
    if (exportPlot(plot_, format, path, data, &lastError_, size)) {
        lastError_.clear();
        return true;
    }
    auto* box = new QMessageBox(QMessageBox::Warning, tr("Export failed"), lastError_,
                                QMessageBox::Ok, plot_->window());
    box->setObjectName("exportError");
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
    return false;
}

QMenu* PlotExporter::buildMenu(QWidget* parent) {
    auto* menu = new QMenu(parent);
    if (extras_) {
        extras_(menu);
        menu->addSeparator();
    }
    const std::pair<PlotFormat, QString> items[] = {
        {PlotFormat::Png, tr("Export PNG\u2026")},
        {PlotFormat::Svg, tr("Export SVG\u2026")},
        {PlotFormat::Pdf, tr("Export PDF\u2026")},
        {PlotFormat::Csv, tr("Export data as CSV\u2026")}};
    for (const auto& [format, text] : items) {
        QAction* a = menu->addAction(text, this, [this, f = format] { askAndExport(f); });
        a->setObjectName("export" + formatSuffix(format).toUpper());
    }
    return menu;
}

void PlotExporter::askAndExport(PlotFormat format) {
    const QString suffix = formatSuffix(format);
    const QString kind = "export-" + suffix;
    const QString folder = lastFolder(kind);
    const QString suggested =
        (folder.isEmpty() ? QString() : folder + "/") + baseName_ + "." + suffix;
    const QString filter = format == PlotFormat::Png   ? tr("PNG images (*.png)")
                           : format == PlotFormat::Svg ? tr("SVG drawings (*.svg)")
                           : format == PlotFormat::Pdf ? tr("PDF files (*.pdf)")
                                                       : tr("CSV files (*.csv)");
    QString path = QFileDialog::getSaveFileName(plot_, tr("Export chart"), suggested, filter);
    if (path.isEmpty())
        return;
    if (QFileInfo(path).suffix().isEmpty())
        path += "." + suffix;
    rememberFolder(kind, path);
    exportTo(format, path);
}

} // namespace gs::widgets
