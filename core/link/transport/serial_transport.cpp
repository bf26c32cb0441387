#include "link/transport/serial_transport.h"

#include "link/transport/transport_url.h"

#include <QTimer>

namespace gs::link {

SerialTransport::SerialTransport(QString device, qint32 baud, QObject* parent)
    : Transport(parent), device_(std::move(device)), baud_(baud), port_(this) {
    connect(&port_, &QSerialPort::readyRead, this,
            [this] { Q_EMIT bytesReceived(port_.readAll()); });
    connect(&port_, &QSerialPort::errorOccurred, this, [this](QSerialPort::SerialPortError error) {
        if (error == QSerialPort::NoError || error == QSerialPort::TimeoutError)
            return;
        // A resource error is the device going away (USB unplugged, rfcomm link dropped, the
        // other end of a pty closed): the stream is over.
        if (error == QSerialPort::ResourceError && port_.isOpen()) {
            fail("the device went away (" + port_.errorString() + ")");
            return;
        }
        Q_EMIT errorOccurred(description() + ": " + port_.errorString());
    });
}

void SerialTransport::open() {
    if (port_.isOpen())
        port_.close();
    port_.setPortName(device_);
    // Opening a serial port is synchronous; report the outcome from the event loop as TCP does.
    QTimer::singleShot(0, this, [this] {
        if (!port_.open(QIODevice::ReadWrite)) {
            Q_EMIT errorOccurred(description() + ": cannot open: " + port_.errorString());
            Q_EMIT closed();
            return;
        }
        port_.setBaudRate(baud_);
        port_.setDataBits(QSerialPort::Data8);
        port_.setParity(QSerialPort::NoParity);
        port_.setStopBits(QSerialPort::OneStop);
        port_.setFlowControl(QSerialPort::NoFlowControl);
        port_.clear(); // stale bytes from an earlier session
        Q_EMIT opened();
    });
}

void SerialTransport::fail(const QString& what) {
    Q_EMIT errorOccurred(description() + ": " + what);
    port_.close();
    Q_EMIT closed();
}

void SerialTransport::close() {
    if (!port_.isOpen())
        return;
    port_.flush();
    port_.close();
    Q_EMIT closed();
}

bool SerialTransport::isOpen() const {
    return port_.isOpen();
}

bool SerialTransport::write(const QByteArray& bytes) {
    if (!port_.isOpen())
        return false;
    return port_.write(bytes) == bytes.size();
}

QString SerialTransport::description() const {
    TransportUrl url;
    url.kind = TransportUrl::Kind::Serial;
    url.device = device_;
    url.baud = baud_;
    return url.toString();
}

} // namespace gs::link
