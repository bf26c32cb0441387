// The daemon under a hostile network for 10 minutes (label `long`; GS_SOAK_SECONDS shortens
// it): the owner streams SET_REFS at 10 Hz with FEEDBACK at 100 Hz through the fault proxy,
// while a flooding client beside it keeps opening connections that send garbage, frames before
// HELLO, HELLOs with wrong tokens and STATUS_REQUESTs they never read. Loopback only, bounded
// in count and time. Reports the daemon's memory at start and end, frames lost and recovered,
// connections tried and refused, and that the owner stayed connected throughout.
#include "fault_proxy.h"
#include "link/frame.h"
#include "link_test_util.h"
#include "robotd_process.h"

#include <QFile>
#include <QTest>
#include <arpa/inet.h>
#include <cerrno>
#include <cmath>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

using namespace linktest;

namespace {

long rssKib(qint64 pid) {
    QFile f(QString("/proc/%1/status").arg(pid));
    if (!f.open(QIODevice::ReadOnly))
        return -1;
    for (const QByteArray& line : f.readAll().split('\n'))
        if (line.startsWith("VmRSS:"))
            return line.mid(6).trimmed().split(' ').front().toLong();
    return -1;
}

struct Flooder {
    quint16 port = 0;
    gs::Rng rng{424242};
    std::vector<int> open;
    uint64_t tried = 0, failedToConnect = 0, closedByDaemon = 0, bytesSent = 0, frames = 0;
    static constexpr size_t kAtOnce = 12;              // connections held at once
    static constexpr uint64_t kMaxConnections = 50000; // in all (bounded)

    int connectOne() {
        const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
        const int small = 4096;
        ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &small, sizeof small);
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_port = htons(port);
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        ++tried;
        if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 && errno != EINPROGRESS) {
            ++failedToConnect;
            ::close(fd);
            return -1;
        }
        return fd;
    }
    bool sendBytes(int fd, const std::vector<uint8_t>& b) {
        const ssize_t n = ::send(fd, b.data(), b.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
        if (n > 0)
            bytesSent += uint64_t(n);
        return n >= 0 || errno == EAGAIN || errno == EWOULDBLOCK || errno == EINPROGRESS;
    }
    /// One round: top up the connections, send each a burst, drop some.
    void round() {
        while (open.size() < kAtOnce && tried < kMaxConnections) {
            const int fd = connectOne();
            if (fd < 0)
                break;
            open.push_back(fd);
        }
        for (size_t i = 0; i < open.size();) {
            const int fd = open[i];
            bool alive = true;
            const int kind = int(rng.uniform(0, 4));
            std::vector<uint8_t> bytes;
            if (kind == 0) { // garbage
                bytes.resize(size_t(rng.uniform(16, 2048)));
                for (auto& b : bytes)
                    b = uint8_t(rng.uniform(0, 256));
            } else if (kind == 1) { // frames before HELLO
                for (int k = 0; k < 50; ++k) {
                    const auto f = encode(Heartbeat{uint32_t(k)}, uint16_t(k));
                    bytes.insert(bytes.end(), f.begin(), f.end());
                    ++frames;
                }
            } else if (kind == 2) { // a HELLO with a wrong token (the owner holds the robot)
                Hello h;
                h.token = "guess";
                h.name = "flooder";
                bytes = encode(h, 0);
                ++frames;
            } else { // STATUS_REQUESTs it never reads the answers to
                for (int k = 0; k < 100; ++k) {
                    const auto f = encode(StatusRequest{}, uint16_t(k));
                    bytes.insert(bytes.end(), f.begin(), f.end());
                    ++frames;
                }
            }
            alive = sendBytes(fd, bytes);
            char probe;
            const ssize_t r = ::recv(fd, &probe, 1, MSG_DONTWAIT | MSG_PEEK);
            if (r == 0 || (r < 0 && errno != EAGAIN && errno != EWOULDBLOCK))
                alive = false;
            if (!alive || rng.uniform(0, 1) < 0.02) {
                closedByDaemon += alive ? 0 : 1;
                ::close(fd);
                open.erase(open.begin() + long(i));
            } else {
                ++i;
            }
        }
    }
    ~Flooder() {
        for (int fd : open)
            ::close(fd);
    }
};

} // namespace

class TestRobotdSoak : public QObject {
    Q_OBJECT
private slots:
    void ownerSurvivesAFlood() {
        const int seconds = qEnvironmentVariableIntValue("GS_SOAK_SECONDS") > 0
                                ? qEnvironmentVariableIntValue("GS_SOAK_SECONDS")
                                : 600;
        RobotdProcess robotd({"--max-connections", "8", "--hello-timeout-ms", "2000"});
        QVERIFY2(robotd.start(), qPrintable(robotd.log()));
        const quint16 port = robotd.tcpUrl().mid(robotd.tcpUrl().lastIndexOf(':') + 1).toUShort();
        FaultMix mix;
        mix.drop = 0.01;
        mix.corrupt = 0.01;
        mix.duplicate = 0.01;
        mix.delay = 0.02;
        mix.maxDelay_ms = 100;
        mix.split = 0.2;
        FaultProxy proxy("127.0.0.1", port, mix, 20261218);

        RobotClient::Options o;
        o.feedbackRate_hz = 100;
        auto owner = connectClient(proxy.url(), o);
        QVERIFY(owner->isConnected());
        int ownerDisconnects = 0;
        QString ownerReason;
        QObject::connect(owner.get(), &RobotClient::disconnected, owner.get(),
                         [&](const QString& r) {
                             ++ownerDisconnects;
                             ownerReason = r;
                         });
        std::vector<JointCentideg> steps;
        for (int k = 0; k < (seconds + 5) * 10; ++k) {
            JointCentideg refs{};
            for (int leg = 0; leg < 6; ++leg)
                refs[leg * 3 + 1] = int16_t(std::lround(800 * std::sin(k * 0.1)));
            steps.push_back(refs);
        }
        owner->resetStatistics();
        owner->playSchedule(steps);
        wait(3000);
        const qint64 pid = robotd.process().processId();
        const long rssStart = rssKib(pid);

        Flooder flood;
        flood.port = port;
        QTimer floodTimer;
        QObject::connect(&floodTimer, &QTimer::timeout, &floodTimer, [&] { flood.round(); });
        floodTimer.start(20);
        QElapsedTimer clock;
        clock.start();
        long rssMax = rssStart;
        while (clock.elapsed() < seconds * 1000LL && ownerDisconnects == 0 &&
               robotd.process().state() == QProcess::Running) {
            wait(1000);
            rssMax = std::max(rssMax, rssKib(pid));
        }
        floodTimer.stop();
        const long rssEnd = rssKib(pid);
        const LinkStatistics s = owner->statistics();
        const bool ownerConnected = owner->isConnected();
        const int lostDuringSoak = ownerDisconnects; // our own disconnect below does not count
        const QString lostReason = ownerReason;
        owner->stopStreaming();
        owner->disconnectFromRobot();
        robotd.kill(); // SIGTERM: the daemon logs what its defences did
        const QString log = robotd.log();
        QString summary;
        for (const QString& line : log.split('\n'))
            if (line.contains("stopping;"))
                summary = line;
        qInfo("soak %d s: daemon VmRSS %ld KiB at start, %ld KiB at the end (max %ld KiB)",
              int(clock.elapsed() / 1000), rssStart, rssEnd, rssMax);
        qInfo("flooder: %llu connections tried, %llu failed to connect, %llu closed by the daemon, "
              "%llu frames and %llu bytes sent",
              (unsigned long long)flood.tried, (unsigned long long)flood.failedToConnect,
              (unsigned long long)flood.closedByDaemon, (unsigned long long)flood.frames,
              (unsigned long long)flood.bytesSent);
        qInfo("owner through the fault proxy: connected throughout: %s; %llu FEEDBACK frames, "
              "%llu frames lost (sequence gaps), %llu CRC errors, %llu resyncs; proxy faults "
              "to host: %llu drops, %llu corruptions, %llu duplicates, %llu delays",
              ownerConnected && lostDuringSoak == 0 ? "yes" : "NO",
              (unsigned long long)s.feedbackFrames, (unsigned long long)s.framesLost,
              (unsigned long long)s.decoder.crcErrors, (unsigned long long)s.resyncs,
              (unsigned long long)proxy.toHost().drops,
              (unsigned long long)proxy.toHost().corruptions,
              (unsigned long long)proxy.toHost().duplicates,
              (unsigned long long)proxy.toHost().delays);
        qInfo("robotd: %s", qPrintable(summary));
        QVERIFY2(lostDuringSoak == 0, qPrintable("owner lost the link: " + lostReason));
        QVERIFY(ownerConnected);
        QVERIFY(flood.tried > 100);
        QVERIFY(rssStart > 0 && rssEnd > 0);
        QVERIFY2(rssEnd < rssStart + 32 * 1024, "the daemon grew by more than 32 MiB");
        QVERIFY(s.feedbackFrames > uint64_t(seconds) * 50);
    }
};

QTEST_GUILESS_MAIN(TestRobotdSoak)
#include "test_robotd_soak.moc"
