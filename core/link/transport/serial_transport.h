#pragma once
// Transport over a serial line: a USB serial adapter, or Bluetooth SPP bound to /dev/rfcomm*
// (`rfcomm bind`), or a pseudo-terminal (the robot daemon's --pty). 8N1, no flow control.
#include "link/transport/transport.h"

#include <QSerialPort>

namespace gs::link {

class SerialTransport : public Transport {
    Q_OBJECT
public:
    SerialTransport(QString device, qint32 baud, QObject* parent = nullptr);

    void open() override;
    void close() override;
    bool isOpen() const override;
    bool write(const QByteArray& bytes) override;
    QString description() const override;

private:
    void fail(const QString& what);

    QString device_;
    qint32 baud_;
    QSerialPort port_;
};

} // namespace gs::link
