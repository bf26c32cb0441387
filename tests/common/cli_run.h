#pragma once
// Runs a program of the project as a user does (gaitstudio-cli: GS_CLI_PATH, set by the test's
// CMake) and collects what it printed; writes the input files the runs read.
#include <QByteArray>
#include <QFile>
#include <QProcess>
#include <QStringList>
#include <QTemporaryDir>
#include <QTest>

namespace clitest {

struct Run {
    int code = -1; // -1: crashed or did not finish
    QByteArray out, err;
};

/// `program` with `args` in the environment `env`.
inline Run run(const QString& program, const QStringList& args,
               const QProcessEnvironment& env = QProcessEnvironment::systemEnvironment(),
               int timeout_ms = 300000) {
    QProcess p;
    p.setProcessEnvironment(env);
    p.start(program, args);
    p.waitForFinished(timeout_ms);
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, p.readAllStandardOutput(),
            p.readAllStandardError()};
}

/// Writes `text` to the file `name` in `dir`; returns its path.
inline QString write(const QTemporaryDir& dir, const QString& name, const QByteArray& text) {
    const QString path = dir.filePath(name);
    QFile f(path);
    f.open(QIODevice::WriteOnly);
    f.write(text);
    return path;
}

#ifdef GS_CLI_PATH
inline Run cli(const QStringList& args, int timeout_ms = 300000) {
    return run(GS_CLI_PATH, args, QProcessEnvironment::systemEnvironment(), timeout_ms);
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
#endif

} // namespace clitest
