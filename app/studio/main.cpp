// gaitstudio: the desktop studio. A thin main over the app library: parse the command line,
// make the one ProjectDocument, offer crash recovery, show the main window.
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

#include <cstdio>
#include <memory>

int main(int argc, char** argv) {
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
    const QCommandLineOption size("size", "Window size for --screenshot (WxH).", "WxH",
                                  "1600x1000");
    const QCommandLineOption raise(
        "raise", "Bring the dock NAME to the front (e.g. dockRealityGap).", "NAME");
    parser.addOptions({screenshot, project, size, raise});
    parser.addPositionalArgument("project", "A .gaitstudio project to open.", "[project]");
    parser.process(app);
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

    QString projectPath = parser.value(project);
    if (projectPath.isEmpty() && !parser.positionalArguments().isEmpty())
        projectPath = parser.positionalArguments().front();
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
        if (parser.isSet(raise) && !window.raiseDock(parser.value(raise)))
            std::fprintf(stderr, "gaitstudio: no dock named %s\n", qPrintable(parser.value(raise)));
        return gs::studio::takeScreenshot(window, parser.value(screenshot));
    }
    window.resize(1500, 950);
    window.restoreLayout();
    window.show();
    return app.exec();
}
