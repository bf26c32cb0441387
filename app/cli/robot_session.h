#pragma once
// A blocking wrapper around gs::link::RobotClient for the CLI: connect, wait for answers and
// conditions while running the Qt event loop, and turn failures into exceptions with the
// client's words. Needs a QCoreApplication.
#include "link/transport/robot_client.h"

#include <functional>
#include <memory>
#include <string>

namespace gs::cli {

struct RobotSessionOptions {
    std::string url;
    std::string token;
    int feedbackRate_hz = 10;
    bool mocap = false;
    double connectTimeout_s = 5.0;
};

class RobotSession {
public:
    explicit RobotSession(const RobotSessionOptions& options);
    ~RobotSession();

    /// Connects and does the handshake. Throws gs::InputError for a bad URL and
    /// std::runtime_error (the client's message) when the robot cannot be reached or refuses.
    void connect();
    link::RobotClient& client() { return *client_; }

    /// Runs the event loop until `done()` is true (checked after every event and every
    /// 20 ms). False on timeout. Throws std::runtime_error when the link is lost or on Ctrl-C.
    bool waitUntil(const std::function<bool()>& done, double timeout_s);
    /// Runs the event loop for `seconds` (throws like waitUntil).
    void waitFor(double seconds);

    /// Sends a command (`send` returns its sequence number) and waits for its ACK. Throws
    /// std::runtime_error with the robot's answer on NACK or when no answer comes.
    void command(const std::function<uint16_t()>& send, double timeout_s = 3.0);
    /// STATUS_REQUEST and the STATUS that answers it.
    link::Status status(double timeout_s = 2.0);

    /// From now on Ctrl-C no longer ends waits (for the STOP after an interrupt).
    void ignoreInterrupts() { ignoreInterrupts_ = true; }

    bool linkLost() const { return lost_; }
    const std::string& lostReason() const { return lostReason_; }
    /// Errors the robot reported (ERROR frames and refused commands), in order.
    const std::vector<std::string>& robotMessages() const { return messages_; }

private:
    void throwIfLost() const;

    RobotSessionOptions options_;
    std::unique_ptr<link::RobotClient> client_;
    bool lost_ = false;
    bool ignoreInterrupts_ = false;
    std::string lostReason_;
    std::vector<std::string> messages_;
};

} // namespace gs::cli
