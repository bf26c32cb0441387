#pragma once
// Where the robot is: a TCP address (tcp://HOST:PORT) or a serial line (the ports Qt finds,
// Bluetooth SPP as /dev/rfcomm*, or any path typed in), the HELLO token (hidden as typed;
// taken from GAITSTUDIO_ROBOT_TOKEN_FILE or GAITSTUDIO_ROBOT_TOKEN when the studio starts;
// kept in memory only, never in the project file or the settings), and the Connect button.
#include <QWidget>

class QComboBox;
class QLineEdit;
class QPushButton;
class QToolButton;

namespace gs::widgets {

/// "host:port" → "tcp://host:port", "/dev/x" → "serial:/dev/x"; URLs are kept as typed.
QString normalizeRobotUrl(const QString& text);
/// serial:... URLs of the serial ports present, Bluetooth /dev/rfcomm* included.
QStringList serialPortUrls();

class RobotAddressBar : public QWidget {
    Q_OBJECT
public:
    explicit RobotAddressBar(QWidget* parent = nullptr);

    QString url() const;
    void setUrl(const QString& url);
    /// The HELLO token ("" = none).
    QByteArray token() const;
    void setToken(const QByteArray& token);
    /// connected: the button disconnects; busy (connecting): the button is disabled.
    void setConnectionState(bool connected, bool busy);
    void refreshPorts();

    QComboBox* addressBox() const { return address_; }
    QPushButton* connectButton() const { return connect_; }

signals:
    void connectRequested(const QString& url);
    void disconnectRequested();

private:
    QComboBox* address_;
    QLineEdit* token_;
    QToolButton* refresh_;
    QPushButton* connect_;
    bool connected_ = false;
};

} // namespace gs::widgets
