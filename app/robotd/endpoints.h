#pragma once
// The daemon's connections to hosts: the byte stream of a TCP connection or of the
// pseudo-terminal, decoded into frames for the RobotController, and its frames encoded back.
#include "host_link.h"
#include "link/transport/resyncing_decoder.h"
#include "pty_port.h"
#include "robot_controller.h"

#include <QElapsedTimer>
#include <QSocketNotifier>
#include <QTcpSocket>
#include <functional>
#include <memory>

namespace gs::robotd {

/// Framing and decoding shared by every kind of connection.
class StreamEndpoint : public HostLink {
public:
    explicit StreamEndpoint(RobotController& controller) : controller_(controller) {
        clock_.start();
    }
    void send(const link::Message& message) override;
    void restartSequence() override { seq_ = 0; }
    /// Rescans the input if a false frame header holds the decoder up (call every few ms).
    void poll();

protected:
    void received(const uint8_t* data, size_t size);
    virtual void writeBytes(const std::vector<uint8_t>& bytes) = 0;
    RobotController& controller_;

private:
    void takeFrames();
    QElapsedTimer clock_;
    link::ResyncingDecoder decoder_;
    link::FrameDecoder::Stats reported_;
    uint16_t seq_ = 0;
    std::vector<uint8_t> out_;
};

class TcpEndpoint : public StreamEndpoint {
public:
    /// Takes the connected socket; `onGone` runs (from the event loop) when it disconnects.
    TcpEndpoint(RobotController& controller, QTcpSocket* socket, std::function<void()> onGone);
    ~TcpEndpoint() override;
    void closeSoon() override;
    std::string name() const override { return name_; }

private:
    void writeBytes(const std::vector<uint8_t>& bytes) override;
    QTcpSocket* socket_;
    std::string name_;
};

class PtyEndpoint : public StreamEndpoint {
public:
    PtyEndpoint(RobotController& controller, PtyPort& port);
    ~PtyEndpoint() override { controller_.linkClosed(this); }
    void closeSoon() override {} // a serial line stays open; the controller ends the session
    std::string name() const override { return "pty " + port_.path(); }

private:
    void writeBytes(const std::vector<uint8_t>& bytes) override;
    void readAvailable();
    PtyPort& port_;
    std::unique_ptr<QSocketNotifier> notifier_;
};

} // namespace gs::robotd
