#pragma once
// A TCP proxy for the link tests that damages the byte stream, loopback only and bounded: it
// listens on 127.0.0.1 (a free port), forwards each connection to a target and, with a seeded
// RNG, drops spans of bytes, flips bits, duplicates pieces, delays them (order is kept: a
// delayed piece holds back everything behind it) and splits them into small writes.
#include "common/rng.h"

#include <QElapsedTimer>
#include <QTcpServer>
#include <QTcpSocket>
#include <QTimer>
#include <deque>
#include <memory>

struct FaultMix {
    double drop = 0.0;      // per piece: lose a random span of it
    double corrupt = 0.0;   // per piece: flip one bit
    double duplicate = 0.0; // per piece: send it twice
    double delay = 0.0;     // per piece: hold it (and what follows) back
    int maxDelay_ms = 300;
    double split = 0.0; // per piece: deliver in 2..4 writes
};

struct FaultCounts {
    uint64_t pieces = 0, bytes = 0;
    uint64_t drops = 0, droppedBytes = 0, corruptions = 0, duplicates = 0, delays = 0, splits = 0;
    FaultCounts& operator+=(const FaultCounts& o);
};

class FaultProxy {
public:
    FaultProxy(QString targetHost, quint16 targetPort, FaultMix mix, uint64_t seed);
    ~FaultProxy();
    quint16 port() const { return server_.serverPort(); }
    QString url() const { return QString("tcp://127.0.0.1:%1").arg(port()); }
    /// Faults so far, host -> robot and robot -> host.
    FaultCounts toRobot() const;
    FaultCounts toHost() const;
    /// Switches the damage on or off (off: a plain forwarder).
    void setEnabled(bool on) { enabled_ = on; }

private:
    struct Direction {
        QTcpSocket* to = nullptr;
        std::deque<std::pair<qint64, QByteArray>> queue; // release time, bytes
        qint64 lastRelease = 0;
        FaultCounts counts;
    };
    struct Pair {
        QTcpSocket* host = nullptr;
        QTcpSocket* robot = nullptr;
        Direction up, down; // up: host -> robot
    };
    void accept();
    void damage(Direction& d, QByteArray bytes);
    void flush();

    QString targetHost_;
    quint16 targetPort_;
    FaultMix mix_;
    gs::Rng rng_;
    bool enabled_ = true;
    QTcpServer server_;
    QTimer pump_;
    QElapsedTimer clock_;
    std::vector<std::unique_ptr<Pair>> pairs_;
    FaultCounts closedUp_, closedDown_;
};
