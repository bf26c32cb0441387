#include "link/transport/tcp_transport.h"

#include "link/transport/transport_url.h"

namespace gs::link {

TcpTransport::TcpTransport(QString host, quint16 port, QObject* parent)
    : Transport(parent), host_(std::move(host)), port_(port), socket_(this) {
    connect(&socket_, &QTcpSocket::connected, this, [this] {
        open_ = true;
        socket_.setSocketOption(QAbstractSocket::LowDelayOption, 1);
        Q_EMIT opened();
    });
    connect(&socket_, &QTcpSocket::readyRead, this,
            [this] { Q_EMIT bytesReceived(socket_.readAll()); });
    connect(&socket_, &QTcpSocket::errorOccurred, this, [this](QAbstractSocket::SocketError) {
        Q_EMIT errorOccurred(description() + ": " + socket_.errorString());
        if (socket_.state() == QAbstractSocket::UnconnectedState && !open_)
            Q_EMIT closed(); // the connection attempt failed
    });
    connect(&socket_, &QTcpSocket::disconnected, this, [this] {
        if (!open_)
            return;
        open_ = false;
        Q_EMIT closed();
    });
}

void TcpTransport::open() {
    open_ = false;
    socket_.abort();
    socket_.connectToHost(host_, port_);
}

void TcpTransport::close() {
    if (socket_.state() == QAbstractSocket::UnconnectedState)
        return;
    socket_.flush();
    socket_.disconnectFromHost();
    if (socket_.state() != QAbstractSocket::UnconnectedState)
        socket_.abort();
}

bool TcpTransport::isOpen() const {
    return open_ && socket_.state() == QAbstractSocket::ConnectedState;
}

bool TcpTransport::write(const QByteArray& bytes) {
    if (!isOpen())
        return false;
    return socket_.write(bytes) == bytes.size();
}

QString TcpTransport::description() const {
    TransportUrl url;
    url.host = host_;
    url.port = port_;
    return url.toString();
}

} // namespace gs::link
