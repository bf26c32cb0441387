// Qt's `emit` keyword would collide with gs::cli::emit (cli_output.h).
#define QT_NO_EMIT
#include "robot_session.h"

#include "cli_output.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>
#include <stdexcept>

namespace gs::cli {

RobotSession::RobotSession(const RobotSessionOptions& options) : options_(options) {
    link::RobotClient::Options o;
    o.hostName = QStringLiteral("gaitstudio-cli 0.1");
    o.token = QByteArray::fromStdString(options.token);
    o.feedbackRate_hz = options.feedbackRate_hz;
    o.requestMocap = options.mocap;
    o.helloTimeout_ms = static_cast<int>(options.connectTimeout_s * 1000);
    client_ = std::make_unique<link::RobotClient>(
        link::createTransport(QString::fromStdString(options.url)), o);
    QObject::connect(client_.get(), &link::RobotClient::disconnected, client_.get(),
                     [this](const QString& reason) {
                         if (reason.isEmpty())
                             return;
                         lost_ = true;
                         lostReason_ = reason.toStdString();
                     });
    QObject::connect(
        client_.get(), &link::RobotClient::errorOccurred, client_.get(),
        [this](const QString& message) { messages_.push_back(message.toStdString()); });
}

RobotSession::~RobotSession() {
    if (client_->isConnected()) {
        client_->disconnectFromRobot();
        QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
    }
}

void RobotSession::throwIfLost() const {
    if (lost_)
        throw std::runtime_error(lostReason_);
    if (interrupted() && !ignoreInterrupts_)
        throw std::runtime_error("interrupted");
}

bool RobotSession::waitUntil(const std::function<bool()>& done, double timeout_s) {
    QElapsedTimer clock;
    clock.start();
    QTimer poll; // wakes the loop up at least every 20 ms
    poll.setInterval(20);
    QObject::connect(&poll, &QTimer::timeout, &poll, [] {});
    poll.start();
    for (;;) {
        if (done())
            return true;
        throwIfLost();
        if (clock.elapsed() >= static_cast<qint64>(timeout_s * 1000))
            return false;
        QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents);
    }
}

void RobotSession::waitFor(double seconds) {
    QElapsedTimer clock;
    clock.start();
    waitUntil([&] { return clock.elapsed() >= static_cast<qint64>(seconds * 1000); }, seconds + 1);
}

void RobotSession::connect() {
    client_->connectToRobot();
    const bool ok =
        waitUntil([&] { return client_->isConnected(); }, options_.connectTimeout_s + 1);
    if (!ok)
        throw std::runtime_error("no answer from " + options_.url);
}

void RobotSession::command(const std::function<uint16_t()>& send, double timeout_s) {
    bool finished = false, ok = false;
    QString message;
    uint16_t seq = 0;
    const auto c =
        QObject::connect(client_.get(), &link::RobotClient::commandFinished, client_.get(),
                         [&](quint16 s, link::MessageType, bool good, const QString& text) {
                             if (s != seq)
                                 return;
                             finished = true;
                             ok = good;
                             message = text;
                         });
    seq = send();
    const bool answered = waitUntil([&] { return finished; }, timeout_s);
    QObject::disconnect(c);
    if (!answered)
        throw std::runtime_error("no answer from the robot within " + std::to_string(timeout_s) +
                                 " s");
    if (!ok)
        throw std::runtime_error(message.toStdString());
}

link::Status RobotSession::status(double timeout_s) {
    std::optional<link::Status> got;
    const auto c = QObject::connect(client_.get(), &link::RobotClient::statusReceived,
                                    client_.get(), [&](const link::Status& s) { got = s; });
    client_->requestStatus();
    const bool answered = waitUntil([&] { return got.has_value(); }, timeout_s);
    QObject::disconnect(c);
    if (!answered)
        throw std::runtime_error("no STATUS from the robot within " + std::to_string(timeout_s) +
                                 " s");
    return *got;
}

} // namespace gs::cli
