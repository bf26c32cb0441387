// gaitstudio's command line, run as a user runs it: --chart renders the campaign chart of a
// summary to a PNG of the asked size and exits 0 without a window, a project or the user's
// settings; a malformed summary, a missing one or a bad size exit 1 with a message naming it;
// a summary given as the file argument opens as if dropped (a malformed one fails, named).
#include "../common/cli_run.h"

#include <QDir>
#include <QImage>
#include <QTemporaryDir>
#include <QtTest>

namespace {

using clitest::Run;

const char* kSummary = "stage,evaluations,runs,mean_best_fitness,sd_best_fitness,min_best_fitness,"
                       "max_best_fitness,mean_best_speed_mps\n"
                       "2,50,10,0.02,0.01,0.01,0.04,0.02\n"
                       "2,100,10,0.05,0.01,0.03,0.07,0.05\n"
                       "4,50,10,0.06,0.02,0.03,0.09,0.06\n";

} // namespace

class TestStudioCommandLine : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

    QString write(const QString& name, const QByteArray& text) {
        return clitest::write(dir_, name, text);
    }

    /// gaitstudio with a home of its own: what it writes there is the user's settings or data.
    Run studio(const QStringList& args) {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        for (const char* var : {"HOME", "XDG_CONFIG_HOME", "XDG_DATA_HOME"})
            env.insert(var, dir_.filePath("home"));
        env.insert("XDG_CACHE_HOME", dir_.filePath("cache")); // Mesa's shader cache, not ours
        return clitest::run(GS_STUDIO_PATH, args, env, 120000);
    }

    QStringList homeFiles() const {
        QStringList files;
        QDirIterator it(dir_.filePath("home"), QDir::Files | QDir::Hidden,
                        QDirIterator::Subdirectories);
        while (it.hasNext())
            files << it.next();
        return files;
    }

private slots:
    void initTestCase() {
        QVERIFY(dir_.isValid());
        QVERIFY(QDir(dir_.path()).mkpath("home"));
    }

    void chartOptionWritesThePngOfTheAskedSize() {
        const QString summary = write("fig14.csv", kSummary);
        const QString png = dir_.filePath("fig14.png");
        const Run r = studio({"--chart", png, "--size", "1200x700", summary});
        QVERIFY2(r.code == 0, r.err.constData());
        const QImage image(png);
        QCOMPARE(image.size(), QSize(1200, 700));
        // the default size
        const QString small = dir_.filePath("default.png");
        QCOMPARE(studio({"--chart", small, summary}).code, 0);
        QCOMPARE(QImage(small).size(), QSize(1200, 700));
        QVERIFY2(homeFiles().isEmpty(), qPrintable(homeFiles().join(", ")));
    }

    void chartOptionRefusesABadSummaryOrSize() {
        const QString png = dir_.filePath("never.png");
        const QString bad =
            write("bad-fig14.csv", QByteArray(kSummary) + "4,40,2,0.1,0,0.1,0.1,0.1\n");
        Run r = studio({"--chart", png, bad});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("bad-fig14.csv") && r.err.contains("line 5"), r.err.constData());
        r = studio({"--chart", png, dir_.filePath("missing.csv")});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("missing.csv"), r.err.constData());
        r = studio({"--chart", png});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("campaign summary"), r.err.constData());
        r = studio({"--chart", png, "--size", "big", write("ok.csv", kSummary)});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("--size") && r.err.contains("big"), r.err.constData());
        r = studio({"--chart", dir_.filePath("no-such-folder/fig14.png"), dir_.filePath("ok.csv")});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("no-such-folder"), r.err.constData());
        QVERIFY(!QFile::exists(png));
        QVERIFY2(homeFiles().isEmpty(), qPrintable(homeFiles().join(", ")));
    }

    void summaryAsFileArgumentOpensOrFailsNamed() {
        const QString bad = write("broken-fig14.csv", QByteArray(kSummary) + "2,150,x,0,0,0,0,0\n");
        const Run r = studio({"--screenshot", dir_.filePath("shot.png"), bad});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("broken-fig14.csv") && r.err.contains("line 5"), r.err.constData());
        const Run ok =
            studio({"--screenshot", dir_.filePath("shot.png"), write("good.csv", kSummary)});
        QVERIFY2(ok.code == 0, ok.err.constData());
        QVERIFY(!QImage(dir_.filePath("shot.png")).isNull());
        QVERIFY2(homeFiles().isEmpty(), qPrintable(homeFiles().join(", ")));
    }
};

QTEST_MAIN(TestStudioCommandLine)
#include "test_studio_command_line.moc"
