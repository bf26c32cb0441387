#pragma once
// A byte stream to the robot, whatever carries it: TCP, or a serial line (a Bluetooth SPP
// link shows up as /dev/rfcomm*). Asynchronous, driven by the Qt event loop: open() returns at
// once and opened() or errorOccurred() follows; received bytes arrive in pieces of any size.
#include <QByteArray>
#include <QObject>
#include <QString>
#include <memory>

namespace gs::link {

class Transport : public QObject {
    Q_OBJECT
public:
    using QObject::QObject;
    ~Transport() override = default;

    /// Starts opening the stream. opened() or errorOccurred() follows from the event loop.
    virtual void open() = 0;
    /// Closes the stream; closed() follows if it was open. Pending output may be lost.
    virtual void close() = 0;
    virtual bool isOpen() const = 0;
    /// Queues bytes for sending. False if the stream is not open (nothing is queued then).
    virtual bool write(const QByteArray& bytes) = 0;
    /// The URL it was made from, e.g. "tcp://127.0.0.1:5555" or "serial:/dev/rfcomm0".
    virtual QString description() const = 0;

Q_SIGNALS:
    void opened();
    void bytesReceived(const QByteArray& bytes);
    /// A failure, for people: names the endpoint and says what went wrong. A failure that ends
    /// the stream is followed by closed().
    void errorOccurred(const QString& message);
    void closed();
};

/// Makes the transport for "tcp://HOST:PORT" or "serial:/dev/PATH[?baud=N]" (not opened
/// yet). Throws gs::InputError naming the URL and what is wrong with it.
std::unique_ptr<Transport> createTransport(const QString& url, QObject* parent = nullptr);

} // namespace gs::link
