#include "robot_server.h"

#include <algorithm>
#include <cstdio>

namespace gs::robotd {

namespace {
constexpr int64_t kMaxLag_ms = 250;
constexpr int64_t kMaxStepsPerTick = 20;
constexpr int64_t kWindow_ms = 5000;
} // namespace

RobotServer::RobotServer(RobotController& controller, RobotController::Log log, ServerLimits limits)
    : controller_(controller), log_(std::move(log)), limits_(limits) {
    QObject::connect(&server_, &QTcpServer::newConnection, &server_, [this] { accept(); });
    clock_.setTimerType(Qt::PreciseTimer);
    clock_.setInterval(1);
    QObject::connect(&clock_, &QTimer::timeout, &clock_, [this] { tick(); });
    controller_.setRealTimeSource(
        [this] { return wall_.isValid() ? wall_.elapsed() - offset_ms_ : 0; });
}

RobotServer::~RobotServer() {
    clock_.stop();
    tcp_.clear();
    ptyEndpoint_.reset();
}

bool RobotServer::listen(const QHostAddress& address, quint16 port, QString* error) {
    if (server_.listen(address, port))
        return true;
    *error = server_.errorString();
    return false;
}

bool RobotServer::openPty(std::string* path, std::string* error) {
    pty_ = std::make_unique<PtyPort>();
    if (!pty_->open(error))
        return false;
    *path = pty_->path();
    ptyEndpoint_ = std::make_unique<PtyEndpoint>(controller_, *pty_);
    return true;
}

void RobotServer::accept() {
    while (QTcpSocket* socket = server_.nextPendingConnection()) {
        if (static_cast<int>(tcp_.size()) >= limits_.maxConnections) {
            ++refused_;
            // Logged at most once a second, with the count: a flood must not fill the log.
            const int64_t now = controller_.now_ms();
            if (now - lastRefusalLog_ms_ >= 1000) {
                lastRefusalLog_ms_ = now;
                log_("refusing connections: " + std::to_string(limits_.maxConnections) + " open (" +
                     std::to_string(refused_) + " refused so far)");
            }
            socket->abort();
            socket->deleteLater();
            continue;
        }
        ++accepted_;
        auto it = tcp_.emplace(tcp_.end(), nullptr);
        *it = std::make_unique<TcpEndpoint>(
            controller_, socket, [this, it] { tcp_.erase(it); }, limits_.maxOutgoing_bytes);
    }
}

void RobotServer::start() {
    wall_.start();
    offset_ms_ = -controller_.now_ms();
    windowWall_ms_ = 0;
    windowRobot_ms_ = controller_.now_ms();
    clock_.start();
}

void RobotServer::tick() {
    const int64_t wall = wall_.elapsed();
    int64_t target = wall - offset_ms_;
    const int64_t lag = target - controller_.now_ms();
    if (lag > kMaxLag_ms) {
        const int64_t skip = lag - 1;
        offset_ms_ += skip;
        target -= skip;
        ++overruns_;
        skipped_ms_ += skip;
        log_("the simulation fell " + std::to_string(lag) +
             " ms behind the wall clock; that time is dropped");
    }
    // At most kMaxStepsPerTick steps, then back to the event loop: frames from the host are
    // read between batches even while the simulation catches up.
    controller_.advanceTo(std::min(target, controller_.now_ms() + kMaxStepsPerTick));
    for (const auto& endpoint : tcp_)
        endpoint->poll();
    if (ptyEndpoint_)
        ptyEndpoint_->poll();
    watchRealTime(wall);
}

void RobotServer::watchRealTime(int64_t wall) {
    if (wall - windowWall_ms_ < kWindow_ms)
        return;
    const double factor =
        double(controller_.now_ms() - windowRobot_ms_) / double(wall - windowWall_ms_);
    if (factor < 0.97) {
        char text[160];
        std::snprintf(
            text, sizeof text,
            "the simulation ran at %.2f x real time over the last %.0f s (machine too busy)",
            factor, (wall - windowWall_ms_) / 1000.0);
        log_(text);
    }
    windowWall_ms_ = wall;
    windowRobot_ms_ = controller_.now_ms();
}

} // namespace gs::robotd
