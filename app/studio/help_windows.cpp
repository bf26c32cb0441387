#include "help_windows.h"

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <ode/common.h>
#include <ode/version.h>
#include <qcustomplot.h>
#if __has_include(<pagmo/config.hpp>)
#include <pagmo/config.hpp>
#endif
#if __has_include(<ceres/version.h>)
#include <ceres/version.h>
#endif

#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFile>
#include <QHeaderView>
#include <QSet>
#include <QTableWidget>
#include <QTextBrowser>
#include <QVBoxLayout>

// The guide's resource lives in the static library gaitstudio_app: register it explicitly.
static void initHelpResource() {
    Q_INIT_RESOURCE(help);
}

namespace gs::studio {

namespace {
QDialog* dialog(QWidget* parent, const QString& title, const char* name, QWidget* body) {
    auto* d = new QDialog(parent);
    d->setObjectName(name);
    d->setWindowTitle(title);
    d->setAttribute(Qt::WA_DeleteOnClose);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, d);
    QObject::connect(buttons, &QDialogButtonBox::rejected, d, &QDialog::close);
    auto* layout = new QVBoxLayout(d);
    layout->addWidget(body, 1);
    layout->addWidget(buttons);
    body->setParent(d);
    return d;
}
} // namespace

QDialog* makeGuideWindow(QWidget* parent) {
    auto* browser = new QTextBrowser;
    browser->setObjectName("guideBrowser");
    browser->setOpenExternalLinks(true);
    initHelpResource();
    QFile guide(":/help/guide.md");
    if (guide.open(QIODevice::ReadOnly))
        browser->setMarkdown(QString::fromUtf8(guide.readAll()));
    else
        browser->setPlainText(QObject::tr("The user guide is missing from this build."));
    QDialog* d = dialog(parent, QObject::tr("Gait Studio guide"), "helpWindow", browser);
    d->resize(780, 680);
    return d;
}

QDialog* makeShortcutsWindow(QWidget* window) {
    auto* table = new QTableWidget(0, 2);
    table->setObjectName("shortcutsTable");
    table->setHorizontalHeaderLabels({QObject::tr("Action"), QObject::tr("Shortcut")});
    table->horizontalHeader()->setStretchLastSection(true);
    table->verticalHeader()->hide();
    table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table->setAlternatingRowColors(true);
    QSet<QString> seen;
    for (const QAction* a : window->findChildren<QAction*>()) {
        if (a->shortcuts().isEmpty())
            continue;
        QString text = a->text();
        text.remove('&');
        text.remove(QChar(0x2026));
        QStringList keys;
        for (const QKeySequence& k : a->shortcuts())
            keys << k.toString(QKeySequence::NativeText);
        const QString key = keys.join(QObject::tr(" or "));
        if (text.isEmpty() || seen.contains(text + key))
            continue;
        seen.insert(text + key);
        const int row = table->rowCount();
        table->insertRow(row);
        table->setItem(row, 0, new QTableWidgetItem(text));
        table->setItem(row, 1, new QTableWidgetItem(key));
    }
    table->sortItems(0);
    table->resizeColumnsToContents();
    QDialog* d = dialog(window, QObject::tr("Keyboard shortcuts"), "shortcutsWindow", table);
    d->resize(460, 560);
    return d;
}

QString aboutText() {
    QStringList libs;
    libs << QObject::tr("Qt %1 (built with %2)").arg(qVersion(), QT_VERSION_STR);
    libs << QObject::tr("ODE %1 (%2 precision)")
                .arg(dODE_VERSION, dCheckConfiguration("ODE_double_precision")
                                       ? QObject::tr("double")
                                       : QObject::tr("single"));
    libs << QObject::tr("Eigen %1.%2.%3")
                .arg(EIGEN_WORLD_VERSION)
                .arg(EIGEN_MAJOR_VERSION)
                .arg(EIGEN_MINOR_VERSION);
    libs << QObject::tr("QCustomPlot %1").arg(QCUSTOMPLOT_VERSION_STR);
    libs << QObject::tr("nlohmann-json %1.%2.%3")
                .arg(NLOHMANN_JSON_VERSION_MAJOR)
                .arg(NLOHMANN_JSON_VERSION_MINOR)
                .arg(NLOHMANN_JSON_VERSION_PATCH);
#ifdef PAGMO_VERSION
    libs << QObject::tr("pagmo %1").arg(PAGMO_VERSION);
#endif
#ifdef CERES_VERSION_STRING
    libs << QObject::tr("Ceres Solver %1").arg(CERES_VERSION_STRING);
#endif
    return QObject::tr("<b>Gait Studio %1</b><p>Design, evolve, simulate and upload gaits for the "
                       "hexapod Ragno, and close the reality gap between simulator and robot."
                       "</p><p>Built with:</p><ul><li>%2</li></ul>")
        .arg(QApplication::applicationVersion(), libs.join("</li><li>"));
}

} // namespace gs::studio
