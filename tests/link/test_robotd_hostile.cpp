// gaitstudio-robotd under a hostile network (loopback only: 127.0.0.1): the login lockout is
// per client address (a stranger guessing tokens does not lock the owner out), the token from a
// file that only its owner can read or from the environment, a cap on connections, a timeout
// for clients that never say HELLO, rate-limited ERRORs before HELLO, and a client that does
// not read its output is dropped before it grows the daemon.
#include "link/frame.h"
#include "link_test_util.h"
#include "robotd_process.h"

#include <QFile>
#include <QProcessEnvironment>
#include <QTcpSocket>
#include <QTemporaryDir>
#include <QTest>
#include <arpa/inet.h>
#include <cerrno>
#include <memory>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

using namespace linktest;

namespace {

QString writeTokenFile(const QTemporaryDir& dir, const QByteArray& token, int mode) {
    const QString path = dir.filePath("token");
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        qFatal("cannot write the token file");
    f.write(token + "\n");
    f.close();
    ::chmod(path.toLocal8Bit().constData(), mode);
    return path;
}

quint16 portOf(const QString& url) {
    return url.mid(url.lastIndexOf(':') + 1).toUShort();
}

/// A plain blocking socket to 127.0.0.1 with a tiny receive buffer, for clients that never read.
int rawConnect(quint16 port) {
    const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    const int small = 4096;
    ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &small, sizeof small);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
        ::close(fd);
        return -1;
    }
    return fd;
}

bool rawSend(int fd, const Message& m, uint16_t seq) {
    const auto bytes = encode(m, seq);
    return ::send(fd, bytes.data(), bytes.size(), MSG_NOSIGNAL | MSG_DONTWAIT) ==
           ssize_t(bytes.size());
}

Hello hello(const std::string& token = {}) {
    Hello h;
    h.protocolVersion = kProtocolVersion;
    h.jointCount = kJointCount;
    h.token = token;
    h.name = "hostile test";
    h.feedbackRate_hz = 10;
    return h;
}

/// Frames from a Qt socket to the daemon.
struct Peer {
    QTcpSocket socket;
    FrameDecoder decoder;
    std::vector<DecodedFrame> frames;
    bool closed = false;
    explicit Peer(quint16 port) {
        QObject::connect(&socket, &QTcpSocket::readyRead, &socket, [this] {
            const QByteArray b = socket.readAll();
            decoder.feed(reinterpret_cast<const uint8_t*>(b.constData()), size_t(b.size()));
            while (auto f = decoder.next())
                frames.push_back(*f);
        });
        QObject::connect(&socket, &QTcpSocket::disconnected, &socket, [this] { closed = true; });
        socket.connectToHost("127.0.0.1", port);
        socket.waitForConnected(3000);
    }
    void send(const Message& m, uint16_t seq) {
        const auto bytes = encode(m, seq);
        socket.write(reinterpret_cast<const char*>(bytes.data()), qint64(bytes.size()));
    }
    int count(ErrorCode code) const {
        int n = 0;
        for (const auto& f : frames)
            if (const auto* e = std::get_if<Error>(&f.message))
                n += e->code == code;
        return n;
    }
};

} // namespace

class TestRobotdHostile : public QObject {
    Q_OBJECT
private slots:
    // Five wrong tokens from 127.0.0.1 lock that address out (even with the right token); the
    // owner on the serial line (another client address) still gets in with the right token.
    void lockoutIsPerAddress() {
        QTemporaryDir dir;
        const QString file = writeTokenFile(dir, "owner-secret", 0600);
        RobotdProcess robotd({"--require-token", "--token-file", file, "--pty"});
        QVERIFY2(robotd.start(), qPrintable(robotd.log()));
        std::vector<std::unique_ptr<RobotClient>> strangers;
        std::vector<QString> reasons(5);
        for (int i = 0; i < 5; ++i) {
            RobotClient::Options o;
            o.token = "guess" + QByteArray::number(i);
            strangers.push_back(std::make_unique<RobotClient>(createTransport(robotd.tcpUrl()), o));
            QObject::connect(strangers.back().get(), &RobotClient::disconnected,
                             strangers.back().get(), [&, i](const QString& r) { reasons[i] = r; });
            strangers.back()->connectToRobot();
        }
        QVERIFY(waitFor(
            [&] {
                return std::all_of(reasons.begin(), reasons.end(),
                                   [](const QString& r) { return !r.isEmpty(); });
            },
            8000));
        for (const QString& r : reasons)
            QVERIFY2(r.contains("AUTH"), qPrintable(r));
        // The right token from the locked address: refused.
        RobotClient::Options right;
        right.token = "owner-secret";
        QString lockedReason;
        RobotClient again(createTransport(robotd.tcpUrl()), right);
        QObject::connect(&again, &RobotClient::disconnected, &again,
                         [&](const QString& r) { lockedReason = r; });
        again.connectToRobot();
        QVERIFY(waitFor([&] { return !lockedReason.isEmpty(); }, 5000));
        qInfo("right token from the locked 127.0.0.1: %s", qPrintable(lockedReason));
        QVERIFY2(lockedReason.contains("too many wrong tokens"), qPrintable(lockedReason));
        // The owner from another address (the serial line) is not locked out.
        auto owner = connectClient(robotd.serialUrl(), right);
        QVERIFY2(owner->isConnected(), qPrintable(robotd.log()));
    }

    void tokenFileOthersCanReadIsRefused() {
        QTemporaryDir dir;
        const QString file = writeTokenFile(dir, "s3cret", 0644);
        QProcess p;
        p.start(RobotdProcess::robotdPath(),
                {"--listen", "127.0.0.1:0", "--require-token", "--token-file", file});
        QVERIFY(p.waitForFinished(10000));
        const QString err = QString::fromUtf8(p.readAllStandardError());
        QCOMPARE(p.exitCode(), 2);
        QVERIFY2(err.contains(file) && err.contains("0644") && err.contains("--token-file"),
                 qPrintable(err));
        // The CLI refuses it too.
        QProcess cli;
        cli.start(RobotdProcess::cliPath(),
                  {"robot", "info", "--robot", "tcp://127.0.0.1:1", "--token-file", file});
        QVERIFY(cli.waitForFinished(10000));
        QCOMPARE(cli.exitCode(), 2);
        QVERIFY2(QString::fromUtf8(cli.readAllStandardError()).contains("0644"),
                 "the CLI must refuse a token file others can read");
    }

    void tokenFromFileAndEnvironment() {
        QTemporaryDir dir;
        const QString file = writeTokenFile(dir, "from-a-file", 0600);
        // robotd takes the token from the environment; nothing on its command line.
        RobotdProcess robotd({"--require-token"});
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("GAITSTUDIO_ROBOT_TOKEN", "from-a-file");
        robotd.process().setProcessEnvironment(env);
        QVERIFY2(robotd.start(), qPrintable(robotd.log()));
        // The CLI reads it from --token-file ...
        QProcess cli;
        cli.start(RobotdProcess::cliPath(),
                  {"robot", "info", "--robot", robotd.tcpUrl(), "--token-file", file});
        QVERIFY(cli.waitForFinished(20000));
        QVERIFY2(cli.exitCode() == 0, qPrintable(cli.readAllStandardError()));
        // ... or from GAITSTUDIO_ROBOT_TOKEN_FILE.
        QProcess cli2;
        QProcessEnvironment env2 = QProcessEnvironment::systemEnvironment();
        env2.insert("GAITSTUDIO_ROBOT_TOKEN_FILE", file);
        cli2.setProcessEnvironment(env2);
        cli2.start(RobotdProcess::cliPath(), {"robot", "info", "--robot", robotd.tcpUrl()});
        QVERIFY(cli2.waitForFinished(20000));
        QVERIFY2(cli2.exitCode() == 0, qPrintable(cli2.readAllStandardError()));
        // Without a token: refused.
        QProcess cli3;
        cli3.start(RobotdProcess::cliPath(), {"robot", "info", "--robot", robotd.tcpUrl()});
        QVERIFY(cli3.waitForFinished(20000));
        QVERIFY(cli3.exitCode() != 0);
    }

    void connectionsAreCapped() {
        RobotdProcess robotd({"--max-connections", "4"});
        QVERIFY2(robotd.start(), qPrintable(robotd.log()));
        auto owner = connectClient(robotd.tcpUrl());
        QVERIFY(owner->isConnected());
        std::vector<std::unique_ptr<Peer>> peers;
        for (int i = 0; i < 12; ++i)
            peers.push_back(std::make_unique<Peer>(portOf(robotd.tcpUrl())));
        wait(1500);
        int closed = 0;
        for (const auto& p : peers)
            closed += p->closed;
        qInfo("12 connections beside the owner with --max-connections 4: %d closed at once",
              closed);
        QCOMPARE(closed, 9); // 4 = the owner + 3 of them
        QVERIFY(owner->isConnected());
        QVERIFY2(robotd.log().contains("refusing connections"), qPrintable(robotd.log()));
    }

    void silentClientsTimeOut() {
        RobotdProcess robotd({"--hello-timeout-ms", "500"});
        QVERIFY2(robotd.start(), qPrintable(robotd.log()));
        Peer silent(portOf(robotd.tcpUrl()));
        QVERIFY(silent.socket.state() == QAbstractSocket::ConnectedState);
        QElapsedTimer clock;
        clock.start();
        QVERIFY2(waitFor([&] { return silent.closed; }, 4000),
                 "a client that never says HELLO must be closed");
        qInfo("silent client closed after %lld ms", (long long)clock.elapsed());
        // A client that says HELLO in time stays.
        auto owner = connectClient(robotd.tcpUrl());
        QVERIFY(owner->isConnected());
        wait(1500);
        QVERIFY(owner->isConnected());
    }

    void errorsBeforeHelloAreRateLimited() {
        RobotdProcess robotd;
        QVERIFY2(robotd.start(), qPrintable(robotd.log()));
        Peer flood(portOf(robotd.tcpUrl()));
        for (int i = 0; i < 500; ++i)
            flood.send(Heartbeat{uint32_t(i)}, uint16_t(i));
        flood.socket.flush();
        wait(1200);
        const int errors = flood.count(ErrorCode::NotConnected);
        qInfo("500 frames before HELLO in a burst: %d ERROR replies", errors);
        QVERIFY(errors >= 1);
        QVERIFY2(errors <= 3, "ERROR replies before HELLO must be rate-limited");
    }

    void clientThatDoesNotReadIsDropped() {
        RobotdProcess robotd({"--max-output-kib", "64"});
        QVERIFY2(robotd.start(), qPrintable(robotd.log()));
        const int fd = rawConnect(portOf(robotd.tcpUrl()));
        QVERIFY(fd >= 0);
        QVERIFY(rawSend(fd, hello(), 0));
        wait(300);
        // STATUS_REQUESTs, each answered by a STATUS it never reads.
        int sent = 0;
        bool refused = false;
        QElapsedTimer clock;
        clock.start();
        while (!refused && clock.elapsed() < 20000) {
            for (int i = 0; i < 200; ++i) {
                if (!rawSend(fd, StatusRequest{}, uint16_t(1 + sent))) {
                    refused = errno != EAGAIN && errno != EWOULDBLOCK;
                    break;
                }
                ++sent;
            }
            wait(5);
            refused = refused || robotd.log().contains("output it does not read");
        }
        ::close(fd);
        qInfo("STATUS_REQUESTs sent before the daemon dropped the client: %d (%lld ms)", sent,
              (long long)clock.elapsed());
        QVERIFY2(robotd.log().contains("output it does not read"), qPrintable(robotd.log()));
        // The daemon still serves the next client.
        auto owner = connectClient(robotd.tcpUrl());
        QVERIFY(owner->isConnected());
    }
};

QTEST_GUILESS_MAIN(TestRobotdHostile)
#include "test_robotd_hostile.moc"
