#pragma once
// Transport over TCP (the robot daemon, a Wi-Fi bridge). Nagle is switched off: the protocol's
// frames are small and latency matters more than packet count.
#include "link/transport/transport.h"

#include <QTcpSocket>

namespace gs::link {

class TcpTransport : public Transport {
    Q_OBJECT
public:
    TcpTransport(QString host, quint16 port, QObject* parent = nullptr);

    void open() override;
    void close() override;
    bool isOpen() const override;
    bool write(const QByteArray& bytes) override;
    QString description() const override;

private:
    QString host_;
    quint16 port_;
    QTcpSocket socket_;
    bool open_ = false;
};

} // namespace gs::link
