#pragma once
// Helpers shared by the link tests that talk to a running gaitstudio-robotd: connecting a
// RobotClient, waiting for command answers, collecting what the robot sends.
#include "link/transport/robot_client.h"

#include <QElapsedTimer>
#include <QEventLoop>
#include <QTest>
#include <QTimer>
#include <memory>
#include <vector>

namespace linktest {

using namespace gs::link;

/// Runs the event loop for `ms` (QTest::qWait sleeps 10 ms between event batches, which would
/// blur the timing these tests measure).
inline void wait(int ms) {
    QEventLoop loop;
    QTimer::singleShot(ms, Qt::PreciseTimer, &loop, &QEventLoop::quit);
    loop.exec();
}

/// Runs the event loop until `done()` or `timeout_ms`; checks after every event and every ms.
template <class Pred> [[nodiscard]] bool waitFor(Pred done, int timeout_ms = 5000) {
    if (done())
        return true;
    QEventLoop loop;
    QTimer poll;
    poll.setTimerType(Qt::PreciseTimer);
    QElapsedTimer clock;
    clock.start();
    bool ok = false;
    QObject::connect(&poll, &QTimer::timeout, &loop, [&] {
        if (done()) {
            ok = true;
            loop.quit();
        } else if (clock.elapsed() >= timeout_ms) {
            loop.quit();
        }
    });
    poll.start(1);
    loop.exec();
    return ok || done();
}

inline std::unique_ptr<RobotClient> connectClient(const QString& url, RobotClient::Options o = {}) {
    auto client = std::make_unique<RobotClient>(createTransport(url), o);
    client->connectToRobot();
    (void)waitFor(
        [&] {
            return client->state() != RobotClient::State::Opening &&
                   client->state() != RobotClient::State::Handshaking;
        },
        8000);
    return client;
}

struct CommandResult {
    bool answered = false;
    bool ok = false;
    QString message;
};

/// Sends a command and waits for its ACK/NACK (or the tracker giving up).
inline CommandResult runCommand(RobotClient& c, const std::function<uint16_t()>& send,
                                int timeout_ms = 4000) {
    CommandResult r;
    uint16_t seq = 0;
    const auto conn = QObject::connect(&c, &RobotClient::commandFinished, &c,
                                       [&](quint16 s, MessageType, bool ok, const QString& m) {
                                           if (s != seq)
                                               return;
                                           r.answered = true;
                                           r.ok = ok;
                                           r.message = m;
                                       });
    seq = send();
    (void)waitFor([&] { return r.answered; }, timeout_ms);
    QObject::disconnect(conn);
    return r;
}

/// Everything the robot sends, with host arrival times.
struct Collector {
    explicit Collector(RobotClient& c) {
        clock.start();
        conns.push_back(
            QObject::connect(&c, &RobotClient::feedbackReceived, &c, [this](const Feedback& f) {
                feedback.push_back(f);
                feedbackAt_ms.push_back(clock.nsecsElapsed() / 1e6);
            }));
        conns.push_back(QObject::connect(&c, &RobotClient::mocapReceived, &c,
                                         [this](const Mocap& m) { mocap.push_back(m); }));
        conns.push_back(QObject::connect(&c, &RobotClient::statusReceived, &c,
                                         [this](const Status& s) { status.push_back(s); }));
        conns.push_back(QObject::connect(&c, &RobotClient::refClamped, &c,
                                         [this](const RefClamped& r) { clamped.push_back(r); }));
        conns.push_back(QObject::connect(&c, &RobotClient::robotError, &c,
                                         [this](ErrorCode code, const QString&) {
                                             errors.push_back(code);
                                             errorAt_ms.push_back(clock.nsecsElapsed() / 1e6);
                                         }));
        conns.push_back(
            QObject::connect(&c, &RobotClient::frameReceived, &c, [this](const DecodedFrame& f) {
                if (const auto* n = std::get_if<Nack>(&f.message))
                    nacks.push_back(*n);
            }));
    }
    ~Collector() {
        for (const auto& c : conns)
            QObject::disconnect(c);
    }
    void clear() {
        feedback.clear();
        feedbackAt_ms.clear();
        mocap.clear();
        status.clear();
        clamped.clear();
        errors.clear();
        errorAt_ms.clear();
        nacks.clear();
    }
    QElapsedTimer clock;
    std::vector<QMetaObject::Connection> conns;
    std::vector<Feedback> feedback;
    std::vector<double> feedbackAt_ms;
    std::vector<Mocap> mocap;
    std::vector<Status> status;
    std::vector<RefClamped> clamped;
    std::vector<ErrorCode> errors;
    std::vector<double> errorAt_ms;
    std::vector<Nack> nacks;
};

inline double deg(int16_t cdeg) {
    return cdeg / 100.0;
}

} // namespace linktest
