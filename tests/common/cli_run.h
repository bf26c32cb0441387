#pragma once
// Runs gaitstudio-cli (GS_CLI_PATH, set by the test's CMake) and collects what it printed.
#include <QByteArray>
#include <QProcess>
#include <QStringList>

namespace clitest {

struct Run {
    int code = -1; // -1: crashed or did not finish
    QByteArray out, err;
};

inline Run cli(const QStringList& args, int timeout_ms = 300000) {
    QProcess p;
    p.start(GS_CLI_PATH, args);
    p.waitForFinished(timeout_ms);
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, p.readAllStandardOutput(),
            p.readAllStandardError()};
}

} // namespace clitest
