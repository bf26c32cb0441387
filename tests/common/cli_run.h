#pragma once
// Runs gaitstudio-cli (GS_CLI_PATH, set by the test's CMake) and collects what it printed.
#include <QByteArray>
#include <QProcess>
#include <QStringList>
#include <QTest>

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

/// The CLI refused bad input as the issue asks: exit code 2, one non-empty line on stderr
/// naming each of `mustName`.
inline void expectBadInput(const QStringList& args, const QStringList& mustName) {
    const Run r = cli(args);
    QVERIFY2(r.code == 2, qPrintable("exit " + QString::number(r.code) + ": " + r.err));
    const QString err = QString::fromUtf8(r.err).trimmed();
    QVERIFY2(!err.isEmpty() && !err.contains('\n'), qPrintable(err));
    for (const auto& s : mustName)
        QVERIFY2(err.contains(s), qPrintable(err + "  (expected to name " + s + ")"));
}

} // namespace clitest
