#pragma once
// The daemon's I/O around the RobotController: the TCP listener (one endpoint per
// connection), the optional pseudo-terminal, and the clock that keeps the simulation on
// wall-clock time (a 1 ms timer; a lag is caught up step by step, but when the machine falls
// more than 250 ms behind, that time is dropped, counted as an overrun, rather than replayed
// as a burst: the robot clock then runs behind the wall clock by the dropped time).
#include "endpoints.h"

#include <QElapsedTimer>
#include <QHostAddress>
#include <QTcpServer>
#include <QTimer>
#include <list>
#include <memory>

namespace gs::robotd {

struct ServerLimits {
    int maxConnections = 16; // TCP connections at once; more are closed at once
    qint64 maxOutgoing_bytes = TcpEndpoint::kDefaultMaxOutgoing_bytes; // per connection
};

class RobotServer {
public:
    RobotServer(RobotController& controller, RobotController::Log log, ServerLimits limits = {});
    ~RobotServer();

    /// Listens on `address:port` (port 0: any free port). False with `error` set on failure.
    bool listen(const QHostAddress& address, quint16 port, QString* error);
    quint16 port() const { return server_.serverPort(); }
    /// Opens the pseudo-terminal; its path in `path`.
    bool openPty(std::string* path, std::string* error);
    /// Starts the clock.
    void start();

    uint64_t overruns() const { return overruns_; }
    /// Connections closed at once because maxConnections were open.
    uint64_t connectionsRefused() const { return refused_; }
    uint64_t connectionsAccepted() const { return accepted_; }
    int64_t skipped_ms() const { return skipped_ms_; }

private:
    void accept();
    void tick();
    /// Logs when the simulation ran noticeably slower than real time over the last window.
    void watchRealTime(int64_t wall_ms);

    RobotController& controller_;
    RobotController::Log log_;
    ServerLimits limits_;
    uint64_t refused_ = 0, accepted_ = 0;
    int64_t lastRefusalLog_ms_ = -1'000'000;
    QTcpServer server_;
    std::list<std::unique_ptr<TcpEndpoint>> tcp_;
    std::unique_ptr<PtyPort> pty_;
    std::unique_ptr<PtyEndpoint> ptyEndpoint_;
    QTimer clock_;
    QElapsedTimer wall_;
    int64_t offset_ms_ = 0;
    uint64_t overruns_ = 0;
    int64_t skipped_ms_ = 0;
    int64_t windowWall_ms_ = 0, windowRobot_ms_ = 0;
};

} // namespace gs::robotd
