// gaitstudio: the desktop studio. A thin main over the app library: parse the command line,
// make the one ProjectDocument, offer crash recovery, show the main window.
#include "chart_image.h"
#include "file_kind.h"
#include "file_opener.h"
#include "main_window.h"
#include "project_actions.h"
#include "project_document.h"
#include "screenshot.h"
#include "widgets/view3d/robot_view_panel.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QMessageBox>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>

#include <cstdio>
#include <memory>

namespace {

/// "1200x700" → 1200 x 700; an invalid size for anything else.
QSize parseSize(const QString& text) {
    const QStringList wh = text.split('x');
    bool okW = false, okH = false;
    const QSize s(wh.value(0).toInt(&okW), wh.value(1).toInt(&okH));
    return wh.size() == 2 && okW && okH && s.width() > 0 && s.height() > 0 ? s : QSize();
}

/// The first file argument opens as the project (as it always did) unless it is another kind
/// the studio opens (a gait, model, data set, campaign summary, ...).
bool opensAsProject(const QString& path) {
    const gs::studio::FileKind kind = gs::studio::detectFileKind(path).kind;
    return kind == gs::studio::FileKind::Project || kind == gs::studio::FileKind::Unknown;
}

} // namespace

int main(int argc, char** argv) {
    // --chart draws without a window: it needs no display (unless a platform was chosen).
    for (int i = 1; i < argc; ++i)
        if (QByteArray(argv[i]) == "--chart" || QByteArray(argv[i]).startsWith("--chart="))
            if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
                qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
    QApplication app(argc, argv);
    QApplication::setApplicationName("gaitstudio");
    QApplication::setApplicationDisplayName("Gait Studio");
    QApplication::setOrganizationName("GaitStudio");
    QApplication::setApplicationVersion("0.1.0");
    // Wayland and the desktop match the window to the installed entry by this name.
    QGuiApplication::setDesktopFileName("org.ragno.gaitstudio");

    QCommandLineParser parser;
    parser.setApplicationDescription("Design, evolve, simulate and upload gaits for Ragno.");
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption screenshot("screenshot", "Render the main window to FILE and exit.",
                                        "FILE");
    const QCommandLineOption project("project", "Open the project FILE.", "FILE");
    const QCommandLineOption chart(
        "chart",
        "Render the campaign chart (the paper's Fig. 14) of the campaign summary CSV given as "
        "the file argument to FILE.png and exit.",
        "FILE");
    const QCommandLineOption size(
        "size",
        "Window size for --screenshot (default 1600x1000), image size for --chart "
        "(default 1200x700).",
        "WxH");
    const QCommandLineOption raise(
        "raise", "Bring the dock NAME to the front (e.g. dockRealityGap).", "NAME");
    parser.addOptions({screenshot, chart, project, size, raise});
    parser.addPositionalArgument("file",
                                 "A .gaitstudio project to open, or another file the studio "
                                 "opens (gait, model, robot, data set, campaign summary CSV).",
                                 "[file...]");
    parser.process(app);

    // The chart alone: no window, project, autosave or settings.
    if (parser.isSet(chart)) {
        const QSize wanted = parser.isSet(size) ? parseSize(parser.value(size)) : QSize(1200, 700);
        if (!wanted.isValid()) {
            std::fprintf(stderr, "gaitstudio: --size: expected WxH, e.g. 1200x700 (value %s)\n",
                         qPrintable(parser.value(size)));
            return 1;
        }
        const QStringList files = parser.positionalArguments();
        if (files.size() > 1) {
            std::fprintf(stderr, "gaitstudio: --chart takes one campaign summary CSV (%d given)\n",
                         int(files.size()));
            return 1;
        }
        return gs::studio::renderCampaignChart(files.value(0), parser.value(chart), wanted);
    }
    const bool shooting = parser.isSet(screenshot);

    // A screenshot never reads or writes the user's settings and autosave.
    QTemporaryDir scratch;
    std::unique_ptr<QSettings> settings =
        shooting
            ? std::make_unique<QSettings>(scratch.path() + "/settings.ini", QSettings::IniFormat)
            : std::make_unique<QSettings>();
    const QString autosaveDir =
        shooting ? scratch.path()
                 : QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/autosave";

    gs::studio::ProjectDocument document(settings.get(), autosaveDir);
    gs::studio::MainWindow window(&document, settings.get(), gs::widgets::defaultViewBackend());
    gs::studio::ProjectActions* actions = window.projectActions();
    actions->setQuiet(shooting);
    gs::studio::FileOpener* opener = window.fileOpener();
    opener->setQuiet(shooting);

    QString projectPath = parser.value(project);
    QStringList files = parser.positionalArguments();
    if (projectPath.isEmpty() && !files.isEmpty() && opensAsProject(files.front()))
        projectPath = files.takeFirst();
    const QString recovery = document.recoverableAutosave();
    if (!shooting && !recovery.isEmpty() &&
        QMessageBox::question(nullptr, "Gait Studio",
                              "Gait Studio did not shut down cleanly. Recover the unsaved "
                              "project from the autosave copy?") == QMessageBox::Yes) {
        try {
            document.recover(recovery);
        } catch (const std::exception& e) {
            QMessageBox::warning(nullptr, "Gait Studio",
                                 QString("The autosave copy cannot be read: %1").arg(e.what()));
        }
    } else if (!projectPath.isEmpty() && !actions->openFile(projectPath) && shooting) {
        std::fprintf(stderr, "gaitstudio: %s\n", qPrintable(actions->lastError()));
        return 1;
    }

    if (shooting) {
        const QStringList wh = parser.value(size).split('x');
        window.resize(wh.value(0).toInt() > 0 ? wh.value(0).toInt() : 1600,
                      wh.value(1).toInt() > 0 ? wh.value(1).toInt() : 1000);
        window.show();
        for (const QString& f : files)
            if (!opener->open(f)) {
                std::fprintf(stderr, "gaitstudio: %s\n", qPrintable(opener->lastError()));
                return 1;
            }
        if (parser.isSet(raise) && !window.raiseDock(parser.value(raise)))
            std::fprintf(stderr, "gaitstudio: no dock named %s\n", qPrintable(parser.value(raise)));
        return gs::studio::takeScreenshot(window, parser.value(screenshot));
    }
    window.resize(1500, 950);
    window.restoreLayout();
    window.show();
    // The other files open as if dropped, once the window is up (a message may ask).
    QTimer::singleShot(0, &window, [opener, files] {
        for (const QString& f : files)
            opener->open(f);
    });
    return app.exec();
}
