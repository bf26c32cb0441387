#include "main_window.h"
#include "engine_menu.h"

#include "evolution_dock.h"
#include "file_opener.h"
#include "help_windows.h"
#include "project_actions.h"
#include "project_document.h"
#include "sim/parameters.h"
#include "widgets/common/last_folder.h"
#include "widgets/evolution/evolution_runner.h"
#include "widgets/evolution/fitness_chart.h"
#include "widgets/gait/gait_edit_model.h"
#include "widgets/gait/gait_editor_panel.h"
#include "widgets/gait/gait_list_panel.h"
#include "widgets/gait/live_simulator.h"
#include "widgets/reality_gap/reality_gap_panel.h"
#include "widgets/reality_gap/reality_gap_runner.h"
#include "widgets/robot_link/robot_connection_panel.h"
#include "widgets/view3d/playback_controller.h"
#include "widgets/view3d/robot_view_panel.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDateTime>
#include <QDialog>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QWhatsThis>

namespace gs::studio {

MainWindow::MainWindow(ProjectDocument* document, QSettings* settings, widgets::ViewBackend backend,
                       QWidget* parent)
    : QMainWindow(parent), document_(document), settings_(settings) {
    setObjectName("mainWindow");
    setWindowIcon(QIcon(":/icons/gaitstudio.svg"));
    setDockNestingEnabled(true);
    setDockOptions(AnimatedDocks | AllowNestedDocks | AllowTabbedDocks);
    widgets::setLastFolderSettings(settings_);
    setAcceptDrops(true); // files dropped anywhere on the window open where they belong
    actions_ = new ProjectActions(document_, this);
    robot_ = new widgets::RobotViewPanel(backend);
    gait_ = new widgets::GaitEditorPanel;
    gaits_ = new widgets::GaitListPanel;
    evolution_ = new EvolutionDock(document_);
    realityGap_ = new widgets::RealityGapPanel;
    robotConnection_ = new widgets::RobotConnectionPanel;
    robotConnection_->installEmergencyStopKey(this);
    opener_ = new FileOpener(document_, actions_, realityGap_, settings_, this);
    messages_ = new QPlainTextEdit;
    messages_->setReadOnly(true);
    messages_->setObjectName("messages");
    messages_->setMaximumBlockCount(2000);

    // No central widget: every panel is a dock. Gaits on the left, the 3D view and the
    // evolution chart side by side, the gait editor (tabbed with messages) under both.
    QDockWidget* list = addPanel(gaits_, tr("Gaits"), "dockGaits", Qt::LeftDockWidgetArea);
    QDockWidget* view = addPanel(robot_, tr("3D view"), "dock3d", Qt::LeftDockWidgetArea);
    QDockWidget* editor = addPanel(gait_, tr("Gait editor"), "dockGait", Qt::LeftDockWidgetArea);
    QDockWidget* chart =
        addPanel(evolution_, tr("Evolution"), "dockEvolution", Qt::LeftDockWidgetArea);
    QDockWidget* gap =
        addPanel(realityGap_, tr("Reality gap"), "dockRealityGap", Qt::LeftDockWidgetArea);
    QDockWidget* logDock =
        addPanel(messages_, tr("Messages"), "dockMessages", Qt::LeftDockWidgetArea);
    QDockWidget* robotDock =
        addPanel(robotConnection_, tr("Robot"), "dockRobot", Qt::LeftDockWidgetArea);
    splitDockWidget(list, view, Qt::Horizontal);
    splitDockWidget(view, editor, Qt::Vertical);
    splitDockWidget(view, chart, Qt::Horizontal);
    tabifyDockWidget(editor, gap);
    tabifyDockWidget(editor, logDock);
    tabifyDockWidget(chart, robotDock);
    chart->raise();
    editor->raise();
    resizeDocks({list, view, chart}, {220, 820, 560}, Qt::Horizontal);
    resizeDocks({view, editor}, {470, 420}, Qt::Vertical);

    buildMenus();
    buildStatusBar();

    connect(actions_, &ProjectActions::message, this, &MainWindow::log);
    connect(evolution_, &EvolutionDock::message, this, &MainWindow::log);
    connect(opener_, &FileOpener::message, this, &MainWindow::log);
    connect(opener_, &FileOpener::datasetOpened, this, [this] { raiseDock("dockRealityGap"); });
    connect(document_, &ProjectDocument::projectReplaced, this, &MainWindow::projectReplaced);
    connect(document_, &ProjectDocument::modifiedChanged, this, &MainWindow::updateTitle);
    connect(document_, &ProjectDocument::pathChanged, this, &MainWindow::updateTitle);
    // An autosave failure stays in the status bar until the next autosave succeeds.
    connect(document_, &ProjectDocument::autosaveFailed, this, [this](const QString& message) {
        log(message);
        statusBar()->showMessage(message);
    });
    connect(document_, &ProjectDocument::autosaveRecovered, this,
            [this] { log(tr("Autosave works again")); });
    connect(document_, &ProjectDocument::gaitsChanged, this, [this] {
        const Project& p = document_->project();
        gaits_->setGaits(p.gaits, p.currentGait);
        if (!(gait_->gait() == p.gaits[p.currentGait]))
            gait_->loadGait(p.gaits[p.currentGait]);
    });
    connect(gaits_, &widgets::GaitListPanel::currentChanged, document_,
            &ProjectDocument::setCurrentGait);
    connect(gait_, &widgets::GaitEditorPanel::gaitEdited, this, [this](const gait::Gait& g) {
        document_->setGait(document_->project().currentGait, g);
    });
    connect(gait_, &widgets::GaitEditorPanel::recordingReady, this,
            [this](render::RecordingPtr rec) {
                robot_->setRecording(rec);
                robot_->playback()->play();
                shownRecording_ = true;
            });
    connect(gait_, &widgets::GaitEditorPanel::evaluated, this,
            [this](const widgets::LiveEvaluation& r) {
                const auto& e = r.evaluation;
                robot_->setCaption(
                    tr("<b>%1</b> \u2014 %2 m/s, %3")
                        .arg(QString::fromStdString(gait_->gait().name).toHtmlEscaped())
                        .arg(e.speed_mps, 0, 'f', 3)
                        .arg(e.feasible ? tr("feasible") : tr("infeasible")));
                for (const std::string& reason : e.reasons)
                    log(tr("%1: %2").arg(QString::fromStdString(gait_->gait().name),
                                         QString::fromStdString(reason)));
                for (const std::string& warning : e.warnings)
                    log(tr("%1: warning: %2")
                            .arg(QString::fromStdString(gait_->gait().name),
                                 QString::fromStdString(warning)));
            });
    connect(gait_->simulator(), &widgets::LiveSimulator::failed, this, &MainWindow::log);
    connectRealityGap();
    connectRobotConnection();
    defaultState_ = saveState();
    projectReplaced();
}

QDockWidget* MainWindow::addPanel(QWidget* panel, const QString& title, const QString& name,
                                  Qt::DockWidgetArea area) {
    auto* dock = new QDockWidget(title, this);
    dock->setObjectName(name);
    dock->setWidget(panel);
    dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable |
                      QDockWidget::DockWidgetClosable);
    addDockWidget(area, dock);
    return dock;
}

void MainWindow::buildMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addActions({actions_->newAction(), actions_->openAction()});
    file->addMenu(actions_->recentMenu());
    file->addSeparator();
    file->addActions({actions_->saveAction(), actions_->saveAsAction()});
    file->addSeparator();
    file->addActions({actions_->importGaitAction(), actions_->exportGaitAction()});
    file->addAction(tr("Open &data set\u2026"), this, [this] {
        const QString dir = QFileDialog::getExistingDirectory(this, tr("Open data set"),
                                                              widgets::lastFolder("dataset"));
        if (!dir.isEmpty())
            opener_->openDataset(dir);
    });
    file->addMenu(opener_->recentDatasetsMenu());
    file->addAction(tr("Open &model or robot\u2026"), this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open model or robot"),
                                                          widgets::lastFolder("model"),
                                                          tr("Model or robot files (*.json)"));
        if (!path.isEmpty())
            opener_->openModel(path);
    });
    file->addMenu(opener_->recentModelsMenu());
    file->addAction(tr("Open &campaign summary\u2026"), this, [this] {
        const QString path = QFileDialog::getOpenFileName(
            this, tr("Open campaign summary"), widgets::lastFolder("campaign"),
            tr("Campaign summaries (gaitstudio-cli evolve --summary, fig14) (*.csv)"));
        if (!path.isEmpty())
            opener_->open(path);
    });
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    edit->addActions({gait_->undoAction(), gait_->redoAction()});

    QMenu* play = menuBar()->addMenu(tr("&Playback"));
    widgets::PlaybackController* pb = robot_->playback();
    QAction* toggle =
        play->addAction(tr("Play / pause"), pb, &widgets::PlaybackController::togglePlay);
    toggle->setShortcut(Qt::Key_Space);
    toggle->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    robot_->addAction(toggle);
    play->addAction(tr("Step forward"), QKeySequence(Qt::Key_Period), pb,
                    &widgets::PlaybackController::stepForward);
    play->addAction(tr("Step back"), QKeySequence(Qt::Key_Comma), pb,
                    &widgets::PlaybackController::stepBackward);
    play->addAction(tr("Faster"), QKeySequence(Qt::CTRL | Qt::Key_Plus), pb,
                    [pb] { pb->setSpeed(pb->speed() * 2); });
    play->addAction(tr("Slower"), QKeySequence(Qt::CTRL | Qt::Key_Minus), pb,
                    [pb] { pb->setSpeed(pb->speed() / 2); });

    QMenu* evo = menuBar()->addMenu(tr("E&volution"));
    evo->addActions({evolution_->newExperimentAction(), evolution_->cancelAction()});
    evo->addSeparator();
    evo->addMenu(makeEngineMenu(document_, this));

    viewMenu_ = menuBar()->addMenu(tr("&View"));
    for (QDockWidget* dock : findChildren<QDockWidget*>())
        viewMenu_->addAction(dock->toggleViewAction());
    viewMenu_->addSeparator();
    viewMenu_->addAction(tr("&Reset layout"), this, &MainWindow::resetLayout);

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("Gait Studio &guide"), QKeySequence::HelpContents, this,
                    [this] { showHelpWindow("helpWindow"); });
    help->addAction(tr("&Keyboard shortcuts"), this, [this] { showHelpWindow("shortcutsWindow"); });
    QAction* whatsThis = QWhatsThis::createAction(this);
    whatsThis->setShortcut(QKeySequence::WhatsThis);
    help->addAction(whatsThis);
    help->addSeparator();
    help->addAction(tr("&About Gait Studio"), this,
                    [this] { QMessageBox::about(this, tr("About Gait Studio"), aboutText()); });

    QToolBar* tools = addToolBar(tr("Main"));
    tools->setObjectName("mainToolbar");
    tools->setMovable(false);
    tools->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    tools->addActions({actions_->newAction(), actions_->openAction(), actions_->saveAction()});
    tools->addSeparator();
    tools->addActions({gait_->undoAction(), gait_->redoAction()});
    tools->addSeparator();
    tools->addActions({evolution_->newExperimentAction(), evolution_->cancelAction()});
}

void MainWindow::buildStatusBar() {
    modelLabel_ = new QLabel(this);
    modelLabel_->setObjectName("modelLabel");
    robotLabel_ = new QLabel(tr("\u25cf Robot: not connected"), this);
    robotLabel_->setStyleSheet("color: #888;");
    robotLabel_->setToolTip(tr("Connection to the robot (gaitstudio-robotd)"));
    jobsLabel_ = new QLabel(this);
    jobsLabel_->setObjectName("jobsLabel");
    statusBar()->addPermanentWidget(modelLabel_);
    statusBar()->addPermanentWidget(robotLabel_);
    statusBar()->addPermanentWidget(jobsLabel_);
    auto* poll = new QTimer(this);
    poll->setInterval(250);
    auto updateJobs = [this] {
        const int jobs = int(gait_->simulator()->busy()) + int(evolution_->runner()->isRunning()) +
                         int(realityGap_->runner()->isBusy());
        jobsLabel_->setText(jobs == 0 ? tr("idle") : tr("%1 job(s) running").arg(jobs));
    };
    connect(poll, &QTimer::timeout, this, updateJobs);
    connect(gait_->simulator(), &widgets::LiveSimulator::idle, this, updateJobs);
    connect(realityGap_->runner(), &widgets::RealityGapRunner::busyChanged, this, updateJobs);
    connect(evolution_->runner(), &widgets::EvolutionRunner::finished, this, updateJobs);
    poll->start();
    statusBar()->showMessage(tr("Ready"), 3000);
}

void MainWindow::projectReplaced() {
    const Project& p = document_->project();
    gaits_->setGaits(p.gaits, p.currentGait);
    gait_->simulator()->setModel(p.model);
    realityGap_->setModel(p.model);
    if (!p.datasets.empty())
        realityGap_->openDataset(QString::fromStdString(p.datasets.front()), nullptr, false);
    gait_->loadGait(p.gaits[p.currentGait]);
    showModelName();
    updateTitle();
}

void MainWindow::showModelName() {
    const sim::SimModel& m = document_->project().model;
    modelLabel_->setText(
        tr("Model: %1 \u00b7 %2")
            .arg(QString::fromStdString(m.name), QString::fromStdString(m.robot.name)));
}

void MainWindow::connectRealityGap() {
    connect(realityGap_, &widgets::RealityGapPanel::message, this, &MainWindow::log);
    connect(realityGap_, &widgets::RealityGapPanel::datasetOpened, document_,
            &ProjectDocument::addDataset);
    connect(
        realityGap_, &widgets::RealityGapPanel::modelIdentified, this,
        [this](const sim::SimModel& model, std::shared_ptr<const ident::IdentifyResult> r) {
            IdentificationRecord record;
            record.dataset = realityGap_->dataset() ? realityGap_->dataset()->folder : "";
            record.effects = sim::enabledEffects(model);
            for (const ident::ParameterEstimate& p : r->parameters)
                record.parameters.emplace_back(p.name, p.value);
            record.errorBefore = r->errorBefore;
            record.errorAfter = r->errorAfter;
            document_->addIdentification(record);
            document_->setModel(model);
            log(tr("Model identified: error %1 \u2192 %2").arg(r->errorBefore).arg(r->errorAfter));
        });
    connect(realityGap_, &widgets::RealityGapPanel::modelDiagnosed, this,
            [this](const sim::SimModel& model, const QString& summary) {
                document_->setModel(model);
                log(tr("Model diagnosed: %1; it is the model in use").arg(summary));
            });
    connect(document_, &ProjectDocument::modelChanged, this, [this] {
        gait_->setModel(document_->project().model);
        realityGap_->setModel(document_->project().model);
        showModelName(); // the status bar names the model in use
    });
}

void MainWindow::connectRobotConnection() {
    robotConnection_->setGaitProvider([this] { return gait_->gait(); });
    const auto followModel = [this] { robotConnection_->setModel(document_->project().model); };
    connect(document_, &ProjectDocument::modelChanged, robotConnection_, followModel);
    connect(document_, &ProjectDocument::projectReplaced, robotConnection_, followModel);
    followModel();
    connect(robotConnection_, &widgets::RobotConnectionPanel::message, this, &MainWindow::log);
    connect(robotConnection_, &widgets::RobotConnectionPanel::connectionChanged, this,
            [this](bool connected, const QString& text) {
                robotLabel_->setText(tr("\u25cf Robot: %1").arg(text));
                const bool estopped = text.contains(tr("e-stopped"));
                robotLabel_->setStyleSheet(estopped    ? "color: #c62828; font-weight: bold;"
                                           : connected ? "color: #2e7d32;"
                                                       : "color: #888;");
            });
    connect(robotConnection_, &widgets::RobotConnectionPanel::openDatasetRequested, opener_,
            &FileOpener::openDataset);
}

void MainWindow::updateTitle() {
    setWindowTitle(tr("%1%2 \u2014 Gait Studio")
                       .arg(document_->displayName(), document_->isModified() ? "*" : ""));
}

void MainWindow::log(const QString& message) {
    messages_->appendPlainText(
        QStringLiteral("%1  %2").arg(QTime::currentTime().toString("HH:mm:ss"), message));
    statusBar()->showMessage(message, 5000);
}

void MainWindow::restoreLayout() {
    if (!settings_)
        return;
    restoreGeometry(settings_->value("window/geometry").toByteArray());
    restoreState(settings_->value("window/state").toByteArray());
}

void MainWindow::resetLayout() {
    restoreState(defaultState_);
    for (QDockWidget* dock : findChildren<QDockWidget*>())
        dock->show();
}

bool MainWindow::raiseDock(const QString& objectName) {
    auto* dock = findChild<QDockWidget*>(objectName);
    if (!dock)
        return false;
    dock->show();
    dock->raise();
    if (dock->widget() == realityGap_ && realityGap_->dataset() && !realityGap_->comparison())
        realityGap_->compare();
    return true;
}

QDialog* MainWindow::showHelpWindow(const QString& objectName) {
    if (auto* open = findChild<QDialog*>(objectName)) {
        open->raise();
        open->activateWindow();
        return open;
    }
    QDialog* d =
        objectName == "shortcutsWindow" ? makeShortcutsWindow(this) : makeGuideWindow(this);
    d->show();
    return d;
}

namespace {
QStringList localFiles(const QMimeData* mime) {
    QStringList files;
    if (mime && mime->hasUrls())
        for (const QUrl& url : mime->urls())
            if (url.isLocalFile())
                files << url.toLocalFile();
    return files;
}
} // namespace

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
    if (!localFiles(event->mimeData()).isEmpty())
        event->acceptProposedAction();
}

void MainWindow::dragMoveEvent(QDragMoveEvent* event) {
    if (!localFiles(event->mimeData()).isEmpty())
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
    const QStringList files = localFiles(event->mimeData());
    if (files.isEmpty())
        return;
    event->acceptProposedAction();
    // Opened after the drop has returned: a project prompt or an error dialog must not run
    // inside the drag-and-drop event loop of the source application.
    QTimer::singleShot(0, this, [this, files] {
        for (const QString& f : files)
            opener_->open(f);
    });
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!actions_->maybeSave()) {
        event->ignore();
        return;
    }
    if (settings_) {
        settings_->setValue("window/geometry", saveGeometry());
        settings_->setValue("window/state", saveState());
    }
    evolution_->runner()->cancel();
    event->accept();
}

} // namespace gs::studio
