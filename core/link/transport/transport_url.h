#pragma once
// The robot addresses the studio and the CLI accept:
//   tcp://HOST:PORT          e.g. tcp://127.0.0.1:5555, tcp://[::1]:5555, tcp://ragno.local:5555
//   serial:/dev/PATH[?baud=N] e.g. serial:/dev/rfcomm0 (Bluetooth SPP),
//   serial:/dev/ttyUSB0?baud=57600
#include <QString>

namespace gs::link {

struct TransportUrl {
    enum class Kind { Tcp, Serial };
    Kind kind = Kind::Tcp;
    QString host;         // tcp: host name or address (IPv6 without brackets)
    quint16 port = 0;     // tcp
    QString device;       // serial: the device path
    qint32 baud = 115200; // serial

    QString toString() const;
};

/// Parses a robot address. Throws gs::InputError ("robot URL: ... (value ...)") naming what is
/// wrong: unknown scheme, missing or bad port, a serial path that is not absolute, a bad baud.
TransportUrl parseTransportUrl(const QString& url);

} // namespace gs::link
