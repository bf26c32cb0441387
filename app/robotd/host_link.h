#pragma once
// One connection to a host as the robot's protocol logic sees it: frames out (numbered per
// connection), and a way to end it. Implemented by the server for TCP connections and the
// pseudo-terminal.
#include "link/messages.h"

#include <string>

namespace gs::robotd {

class HostLink {
public:
    virtual ~HostLink() = default;
    /// Frames `message` with this connection's next sequence number and sends it.
    virtual void send(const link::Message& message) = 0;
    /// A new HELLO restarts the sequence numbers at 0.
    virtual void restartSequence() = 0;
    /// Ends the connection once what was sent went out (a serial line stays open; only the
    /// session ends).
    virtual void closeSoon() = 0;
    /// For logs: "tcp 127.0.0.1:53422", "pty /dev/pts/4".
    virtual std::string name() const = 0;
    /// Who is at the other end, for the per-address login lockout: the peer's IP address
    /// ("127.0.0.1"), "pty" for the serial line.
    virtual std::string peerAddress() const = 0;
};

} // namespace gs::robotd
