#include "robotd_process.h"

#include "link_test_util.h"
#include <QRegularExpression>

RobotdProcess::RobotdProcess(QStringList extraArgs) : args_(std::move(extraArgs)) {}

RobotdProcess::~RobotdProcess() {
    kill();
}

QString RobotdProcess::robotdPath() {
    return QStringLiteral(GS_ROBOTD_PATH);
}

QString RobotdProcess::cliPath() {
    return QStringLiteral(GS_CLI_PATH);
}

void RobotdProcess::readStdout() {
    while (process_.canReadLine()) {
        const QString line = QString::fromUtf8(process_.readLine()).trimmed();
        const QRegularExpressionMatch tcp = QRegularExpression("(tcp://\\S+)").match(line);
        if (tcp.hasMatch())
            tcpUrl_ = tcp.captured(1);
        const QRegularExpressionMatch serial = QRegularExpression("(serial:\\S+)").match(line);
        if (serial.hasMatch())
            serialUrl_ = serial.captured(1);
        if (line.endsWith("ready"))
            ready_ = true;
    }
}

bool RobotdProcess::start(int timeout_ms) {
    QStringList args = args_;
    // The *_mujoco runs of the link tests: the virtual robot simulates on the engine under test.
    if (const QString engine = qEnvironmentVariable("GS_TEST_ENGINE");
        !engine.isEmpty() && !args.contains("--engine") && !args.contains("--quick"))
        args << "--engine" << engine;
    if (!args.contains("--listen"))
        args << "--listen"
             << "127.0.0.1:0";
    QObject::connect(&process_, &QProcess::readyReadStandardOutput, &process_,
                     [this] { readStdout(); });
    QObject::connect(&process_, &QProcess::readyReadStandardError, &process_,
                     [this] { log_ += QString::fromUtf8(process_.readAllStandardError()); });
    process_.start(robotdPath(), args);
    if (!process_.waitForStarted(5000))
        return false;
    return linktest::waitFor([&] { return ready_ || process_.state() == QProcess::NotRunning; },
                             timeout_ms) &&
           ready_;
}

void RobotdProcess::kill() {
    if (process_.state() == QProcess::NotRunning)
        return;
    process_.terminate();
    if (!process_.waitForFinished(3000)) {
        process_.kill();
        process_.waitForFinished(3000);
    }
}

QString RobotdProcess::log() {
    log_ += QString::fromUtf8(process_.readAllStandardError());
    return log_;
}
