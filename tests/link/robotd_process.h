#pragma once
// gaitstudio-robotd as a child process for the link tests: started on a free loopback port
// (--listen 127.0.0.1:0; the daemon prints the port), its stdout parsed for the TCP URL and
// the pty, its stderr (the robot's log) kept for the test to inspect.
#include <QProcess>
#include <QString>
#include <QStringList>

class RobotdProcess {
public:
    explicit RobotdProcess(QStringList extraArgs = {});
    ~RobotdProcess();

    /// Starts the daemon and waits (running the event loop) for its "ready" line.
    bool start(int timeout_ms = 20000);
    void kill();

    QString tcpUrl() const { return tcpUrl_; }
    QString serialUrl() const { return serialUrl_; }
    /// Everything the daemon logged so far.
    QString log();
    QProcess& process() { return process_; }

    static QString robotdPath();
    static QString cliPath();

private:
    void readStdout();
    QStringList args_;
    QProcess process_;
    QString tcpUrl_, serialUrl_;
    QString log_;
    bool ready_ = false;
};
