// writeFileAtomically under late write errors (injected through gs::io::failNthCall): the
// previous file stays intact and the error names the path; the mode is kept, a symlink is
// written through, stale temporaries are removed.
#include "common/atomic_file.h"
#include "common/io_fault.h"

#include <QTemporaryDir>
#include <QTest>
#include <cerrno>
#include <filesystem>
#include <fstream>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

std::vector<std::string> names(const fs::path& dir) {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir))
        out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
}

} // namespace

class TestAtomicFile : public QObject {
    Q_OBJECT
private slots:
    void cleanup() { gs::io::clearFailure(); }

    void lateFailureKeepsTheOldFile_data() {
        QTest::addColumn<int>("op");
        QTest::addColumn<int>("n");
        QTest::addColumn<int>("err");
        QTest::newRow("first write, full disk") << int(gs::io::Op::Write) << 1 << ENOSPC;
        QTest::newRow("any second call (fsync), quota") << int(gs::io::Op::Any) << 2 << EDQUOT;
        QTest::newRow("fsync, I/O error") << int(gs::io::Op::Sync) << 1 << EIO;
        QTest::newRow("close, NFS full disk") << int(gs::io::Op::Close) << 1 << ENOSPC;
    }
    void lateFailureKeepsTheOldFile() {
        QFETCH(int, op);
        QFETCH(int, n);
        QFETCH(int, err);
        QTemporaryDir dir;
        const fs::path file = fs::path(dir.path().toStdString()) / "project.gaitstudio";
        const std::string good = "the good project\n";
        gs::writeFileAtomically(file.string(), good);

        const std::string next(1 << 20, 'x');
        gs::io::failNthCall(n, err, static_cast<gs::io::Op>(op));
        bool threw = false;
        std::string message;
        try {
            gs::writeFileAtomically(file.string(), next);
        } catch (const std::runtime_error& e) {
            threw = true;
            message = e.what();
        }
        gs::io::clearFailure();
        QVERIFY2(threw, "a failed write/fsync/close must be reported");
        QVERIFY2(message.find(file.string()) != std::string::npos, message.c_str());
        QVERIFY2(message.find(std::strerror(err)) != std::string::npos, message.c_str());
        QCOMPARE(slurp(file), good);
        QCOMPARE(names(file.parent_path()), std::vector<std::string>{"project.gaitstudio"});
    }

    void folderSyncFailureIsReported() {
        QTemporaryDir dir;
        const fs::path file = fs::path(dir.path().toStdString()) / "a.json";
        // Sync calls: 1 = the file, 2 = the folder.
        gs::io::failNthCall(2, EIO, gs::io::Op::Sync);
        QVERIFY_THROWS_EXCEPTION(std::runtime_error,
                                 gs::writeFileAtomically(file.string(), "{}\n"));
        QCOMPARE(gs::io::callsSinceArmed(), 2);
        QCOMPARE(slurp(file), std::string("{}\n")); // the rename had happened
    }

    void keepsTheMode() {
        QTemporaryDir dir;
        const fs::path file = fs::path(dir.path().toStdString()) / "private.json";
        gs::writeFileAtomically(file.string(), "1");
        QVERIFY(::chmod(file.c_str(), 0600) == 0);
        gs::writeFileAtomically(file.string(), "2");
        struct stat st {};
        QVERIFY(::stat(file.c_str(), &st) == 0);
        QCOMPARE(int(st.st_mode & 07777), 0600);
        QVERIFY(::chmod(file.c_str(), 0664) == 0);
        gs::writeFileAtomically(file.string(), "3");
        QVERIFY(::stat(file.c_str(), &st) == 0);
        QCOMPARE(int(st.st_mode & 07777), 0664);
        QCOMPARE(slurp(file), std::string("3"));
    }

    void writesThroughASymlink() {
        QTemporaryDir dir;
        const fs::path root(dir.path().toStdString());
        fs::create_directory(root / "real");
        const fs::path target = root / "real" / "gait.json";
        gs::writeFileAtomically(target.string(), "old");
        const fs::path link = root / "link.json";
        fs::create_symlink(fs::path("real") / "gait.json", link); // relative link
        const fs::path link2 = root / "link2.json";
        fs::create_symlink(link, link2); // a chain
        gs::writeFileAtomically(link2.string(), "new");
        QVERIFY(fs::is_symlink(fs::symlink_status(link)));
        QVERIFY(fs::is_symlink(fs::symlink_status(link2)));
        QCOMPARE(slurp(target), std::string("new"));
        QCOMPARE(names(root / "real"), std::vector<std::string>{"gait.json"});
    }

    void removesStaleTemporaries() {
        QTemporaryDir dir;
        const fs::path root(dir.path().toStdString());
        const fs::path file = root / "data.json";
        // A writer that died: a process that has exited, so its pid is free.
        const pid_t child = ::fork();
        if (child == 0)
            ::_exit(0);
        int status = 0;
        ::waitpid(child, &status, 0);
        const std::string dead = std::to_string(child);
        { std::ofstream(root / ("data.json.tmp." + dead)) << "half"; }
        { std::ofstream(root / ("data.json.tmp." + dead + ".3")) << "half"; }
        // A live writer (this test's parent) and an unrelated file stay.
        const std::string live = "data.json.tmp." + std::to_string(::getppid()) + ".0";
        { std::ofstream(root / live) << "busy"; }
        { std::ofstream(root / "other.json.tmp.1") << "not ours"; }
        gs::writeFileAtomically(file.string(), "x");
        QCOMPARE(names(root), (std::vector<std::string>{"data.json", live, "other.json.tmp.1"}));
    }

    void refusesAFolder() {
        QTemporaryDir dir;
        QVERIFY_THROWS_EXCEPTION(std::runtime_error,
                                 gs::writeFileAtomically(dir.path().toStdString(), "x"));
    }
};

QTEST_APPLESS_MAIN(TestAtomicFile)
#include "test_atomic_file.moc"
