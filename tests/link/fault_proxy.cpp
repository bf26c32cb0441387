#include "fault_proxy.h"

#include <algorithm>

FaultCounts& FaultCounts::operator+=(const FaultCounts& o) {
    pieces += o.pieces;
    bytes += o.bytes;
    drops += o.drops;
    droppedBytes += o.droppedBytes;
    corruptions += o.corruptions;
    duplicates += o.duplicates;
    delays += o.delays;
    splits += o.splits;
    return *this;
}

FaultProxy::FaultProxy(QString targetHost, quint16 targetPort, FaultMix mix, uint64_t seed)
    : targetHost_(std::move(targetHost)), targetPort_(targetPort), mix_(mix), rng_(seed) {
    clock_.start();
    QObject::connect(&server_, &QTcpServer::newConnection, &server_, [this] { accept(); });
    server_.listen(QHostAddress::LocalHost, 0);
    pump_.setInterval(1);
    pump_.setTimerType(Qt::PreciseTimer);
    QObject::connect(&pump_, &QTimer::timeout, &pump_, [this] { flush(); });
    pump_.start();
}

FaultProxy::~FaultProxy() {
    pump_.stop();
    for (auto& p : pairs_) {
        QObject::disconnect(p->host, nullptr, nullptr, nullptr);
        QObject::disconnect(p->robot, nullptr, nullptr, nullptr);
        p->host->abort();
        p->robot->abort();
        delete p->host;
        delete p->robot;
    }
}

void FaultProxy::accept() {
    while (QTcpSocket* host = server_.nextPendingConnection()) {
        host->setParent(nullptr);
        auto pair = std::make_unique<Pair>();
        Pair* p = pair.get();
        p->host = host;
        p->robot = new QTcpSocket;
        p->up.to = p->robot;
        p->down.to = p->host;
        p->robot->connectToHost(targetHost_, targetPort_);
        p->robot->waitForConnected(2000);
        // No Nagle: small frames go out at once, as the client and the daemon send them.
        host->setSocketOption(QAbstractSocket::LowDelayOption, 1);
        p->robot->setSocketOption(QAbstractSocket::LowDelayOption, 1);
        QObject::connect(host, &QTcpSocket::readyRead, host,
                         [this, p] { damage(p->up, p->host->readAll()); });
        QObject::connect(p->robot, &QTcpSocket::readyRead, p->robot,
                         [this, p] { damage(p->down, p->robot->readAll()); });
        // Either side closing closes the other (after what is queued went out).
        QObject::connect(host, &QTcpSocket::disconnected, p->robot,
                         [p] { p->robot->disconnectFromHost(); });
        QObject::connect(p->robot, &QTcpSocket::disconnected, host,
                         [p] { p->host->disconnectFromHost(); });
        pairs_.push_back(std::move(pair));
    }
}

void FaultProxy::damage(Direction& d, QByteArray bytes) {
    if (bytes.isEmpty())
        return;
    ++d.counts.pieces;
    d.counts.bytes += uint64_t(bytes.size());
    const qint64 now = clock_.elapsed();
    qint64 release = std::max(now, d.lastRelease);
    if (enabled_) {
        if (rng_.chance(mix_.drop)) {
            const int from = int(rng_.below(uint64_t(bytes.size())));
            const int len = 1 + int(rng_.below(uint64_t(bytes.size() - from)));
            bytes.remove(from, len);
            ++d.counts.drops;
            d.counts.droppedBytes += uint64_t(len);
        }
        if (!bytes.isEmpty() && rng_.chance(mix_.corrupt)) {
            const int at = int(rng_.below(uint64_t(bytes.size())));
            bytes[at] = char(uint8_t(bytes[at]) ^ uint8_t(1u << rng_.below(8)));
            ++d.counts.corruptions;
        }
        if (rng_.chance(mix_.duplicate)) {
            bytes += bytes;
            ++d.counts.duplicates;
        }
        if (rng_.chance(mix_.delay)) {
            release += 1 + qint64(rng_.below(uint64_t(mix_.maxDelay_ms)));
            ++d.counts.delays;
        }
        if (bytes.size() > 1 && rng_.chance(mix_.split)) {
            const int pieces = 2 + int(rng_.below(3));
            int pos = 0;
            for (int i = 0; i < pieces && pos < bytes.size(); ++i) {
                const int len = i == pieces - 1 ? int(bytes.size()) - pos
                                                : 1 + int(rng_.below(uint64_t(bytes.size() - pos)));
                d.queue.push_back({release + i * 2, bytes.mid(pos, len)});
                pos += len;
            }
            ++d.counts.splits;
            d.lastRelease = release + pieces * 2;
            return;
        }
    }
    if (!bytes.isEmpty())
        d.queue.push_back({release, bytes});
    d.lastRelease = release;
}

void FaultProxy::flush() {
    const qint64 now = clock_.elapsed();
    for (auto& p : pairs_)
        for (Direction* d : {&p->up, &p->down})
            while (!d->queue.empty() && d->queue.front().first <= now) {
                if (d->to->state() == QAbstractSocket::ConnectedState)
                    d->to->write(d->queue.front().second);
                d->queue.pop_front();
            }
}

FaultCounts FaultProxy::toRobot() const {
    FaultCounts c = closedUp_;
    for (const auto& p : pairs_)
        c += p->up.counts;
    return c;
}

FaultCounts FaultProxy::toHost() const {
    FaultCounts c = closedDown_;
    for (const auto& p : pairs_)
        c += p->down.counts;
    return c;
}
