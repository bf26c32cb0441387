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
    /// A client that lets more than `maxOutgoing_bytes` pile up unread is dropped.
    TcpEndpoint(RobotController& controller, QTcpSocket* socket, std::function<void()> onGone,
                qint64 maxOutgoing_bytes = kDefaultMaxOutgoing_bytes);
    ~TcpEndpoint() override;
    void closeSoon() override;
    std::string name() const override { return name_; }
    std::string peerAddress() const override { return address_; }
    /// The outgoing buffer overflowed and the connection was dropped.
    bool overflowed() const { return overflowed_; }

    static constexpr qint64 kDefaultMaxOutgoing_bytes = 256 * 1024;

private:
    void writeBytes(const std::vector<uint8_t>& bytes) override;
    QTcpSocket* socket_;
    std::string name_;
    std::string address_;
    qint64 maxOutgoing_bytes_;
    bool overflowed_ = false;
    bool closing_ = false;
};

class PtyEndpoint : public StreamEndpoint {
public:
    PtyEndpoint(RobotController& controller, PtyPort& port);
    ~PtyEndpoint() override { controller_.linkClosed(this); }
    void closeSoon() override {} // a serial line stays open; the controller ends the session
    std::string name() const override { return "pty " + port_.path(); }
    std::string peerAddress() const override { return "pty"; }

private:
    void writeBytes(const std::vector<uint8_t>& bytes) override;
    void readAvailable();
    PtyPort& port_;
    std::unique_ptr<QSocketNotifier> notifier_;
};

} // namespace gs::robotd
