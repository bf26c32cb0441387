#include "endpoints.h"

#include "link/frame.h"

#include <QHostAddress>
#include <QTimer>
#include <algorithm>

namespace gs::robotd {

void StreamEndpoint::send(const link::Message& message) {
    out_.clear();
    link::appendFrame(out_, message, seq_++);
    writeBytes(out_);
}

void StreamEndpoint::received(const uint8_t* data, size_t size) {
    // Feed in pieces the decoder can always hold, taking every frame after each piece.
    constexpr size_t kPiece = link::kMaxFrameSize;
    for (size_t pos = 0; pos < size; pos += kPiece) {
        decoder_.feed(data + pos, std::min(kPiece, size - pos), clock_.elapsed());
        takeFrames();
    }
}

void StreamEndpoint::poll() {
    if (decoder_.poll(clock_.elapsed()))
        takeFrames();
}

void StreamEndpoint::takeFrames() {
    while (auto frame = decoder_.next())
        controller_.frame(this, *frame);
    const link::FrameDecoder::Stats s = decoder_.stats();
    const bool bad = s.crcErrors + s.lengthErrors + s.payloadErrors >
                     reported_.crcErrors + reported_.lengthErrors + reported_.payloadErrors;
    const bool unknown = s.unknownTypes > reported_.unknownTypes;
    reported_ = s;
    if (bad || unknown)
        controller_.decodeErrors(this, bad, unknown);
}

TcpEndpoint::TcpEndpoint(RobotController& controller, QTcpSocket* socket,
                         std::function<void()> onGone, qint64 maxOutgoing_bytes)
    : StreamEndpoint(controller), socket_(socket), maxOutgoing_bytes_(maxOutgoing_bytes) {
    QHostAddress peer = socket->peerAddress();
    bool v4 = false;
    const quint32 ip4 = peer.toIPv4Address(&v4); // ::ffff:a.b.c.d counts as a.b.c.d
    if (v4)
        peer = QHostAddress(ip4);
    address_ = peer.toString().toStdString();
    name_ = "tcp " + address_ + ":" + std::to_string(socket->peerPort());
    socket_->setSocketOption(QAbstractSocket::LowDelayOption, 1);
    QObject::connect(socket_, &QTcpSocket::readyRead, socket_, [this] {
        const QByteArray bytes = socket_->readAll();
        if (closing_)
            return; // being closed: what it still sends is not decoded
        received(reinterpret_cast<const uint8_t*>(bytes.constData()),
                 static_cast<size_t>(bytes.size()));
    });
    QObject::connect(socket_, &QTcpSocket::disconnected, socket_, std::move(onGone),
                     Qt::QueuedConnection);
    controller_.linkOpened(this);
}

TcpEndpoint::~TcpEndpoint() {
    controller_.linkClosed(this);
    QObject::disconnect(socket_, nullptr, nullptr, nullptr);
    socket_->deleteLater();
}

void TcpEndpoint::closeSoon() {
    closing_ = true;
    socket_->disconnectFromHost(); // after the pending output ...
    // ... unless the client never reads it: then it is dropped after 2 s.
    QTimer::singleShot(2000, socket_, [s = socket_] {
        if (s->state() != QAbstractSocket::UnconnectedState)
            s->abort();
    });
}

void TcpEndpoint::writeBytes(const std::vector<uint8_t>& bytes) {
    if (socket_->state() != QAbstractSocket::ConnectedState)
        return;
    if (socket_->bytesToWrite() + static_cast<qint64>(bytes.size()) > maxOutgoing_bytes_) {
        // A client that does not read would grow the daemon without bound: drop it (the
        // controller hears of it through the disconnect, as with any other loss).
        overflowed_ = true;
        controller_.outgoingOverflow(this, socket_->bytesToWrite());
        socket_->abort();
        return;
    }
    socket_->write(reinterpret_cast<const char*>(bytes.data()), static_cast<qint64>(bytes.size()));
}

PtyEndpoint::PtyEndpoint(RobotController& controller, PtyPort& port)
    : StreamEndpoint(controller), port_(port) {
    notifier_ = std::make_unique<QSocketNotifier>(port_.masterFd(), QSocketNotifier::Read);
    QObject::connect(notifier_.get(), &QSocketNotifier::activated, notifier_.get(),
                     [this] { readAvailable(); });
    controller_.linkOpened(this);
}

void PtyEndpoint::readAvailable() {
    uint8_t buffer[4096];
    for (;;) {
        const size_t n = port_.read(buffer, sizeof buffer);
        if (n == 0)
            return;
        received(buffer, n);
    }
}

void PtyEndpoint::writeBytes(const std::vector<uint8_t>& bytes) {
    port_.write(bytes.data(), bytes.size());
}

} // namespace gs::robotd
