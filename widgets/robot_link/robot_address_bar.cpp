#include "widgets/robot_link/robot_address_bar.h"

#include "common/secret_file.h"

#include <QComboBox>
#include <QDir>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPushButton>
#include <QSerialPortInfo>
#include <QToolButton>

namespace gs::widgets {

QString normalizeRobotUrl(const QString& text) {
    const QString t = text.trimmed();
    if (t.startsWith("tcp://") || t.startsWith("serial:"))
        return t;
    if (t.startsWith('/'))
        return "serial:" + t;
    if (t.contains(':'))
        return "tcp://" + t;
    return t;
}

QStringList serialPortUrls() {
    QStringList out;
    for (const QSerialPortInfo& port : QSerialPortInfo::availablePorts())
        out << "serial:" + port.systemLocation();
    for (const QString& name : QDir("/dev").entryList({"rfcomm*"}, QDir::System))
        if (!out.contains("serial:/dev/" + name))
            out << "serial:/dev/" + name;
    return out;
}

RobotAddressBar::RobotAddressBar(QWidget* parent) : QWidget(parent) {
    address_ = new QComboBox;
    address_->setObjectName("robotAddress");
    address_->setEditable(true);
    address_->setInsertPolicy(QComboBox::NoInsert);
    address_->setMinimumContentsLength(24);
    address_->lineEdit()->setPlaceholderText(tr("tcp://HOST:PORT or serial:/dev/rfcomm0"));
    address_->setToolTip(tr("The robot: tcp://HOST:PORT (gaitstudio-robotd, a robot on the "
                            "network) or a serial line (Bluetooth SPP: /dev/rfcomm*)"));
    refresh_ = new QToolButton;
    refresh_->setText(tr("\u21bb"));
    refresh_->setToolTip(tr("List the serial ports again"));
    token_ = new QLineEdit;
    token_->setObjectName("robotToken");
    token_->setEchoMode(QLineEdit::Password);
    token_->setPlaceholderText(tr("token"));
    token_->setMaxLength(64);
    token_->setToolTip(tr("HELLO token of a robot that asks for one (kept in memory only; "
                          "GAITSTUDIO_ROBOT_TOKEN_FILE or GAITSTUDIO_ROBOT_TOKEN fill it in)"));
    try {
        token_->setText(QString::fromStdString(resolveToken({}, {})));
    } catch (const std::exception& e) {
        token_->setToolTip(QString::fromUtf8(e.what())); // an unusable token file: said here
    }
    connect_ = new QPushButton(tr("Connect"));
    connect_->setObjectName("robotConnect");
    auto* row = new QHBoxLayout(this);
    row->setContentsMargins(0, 0, 0, 0);
    row->addWidget(address_, 1);
    row->addWidget(refresh_);
    row->addWidget(token_);
    row->addWidget(connect_);
    connect(refresh_, &QToolButton::clicked, this, &RobotAddressBar::refreshPorts);
    connect(connect_, &QPushButton::clicked, this, [this] {
        if (connected_)
            emit disconnectRequested();
        else
            emit connectRequested(url());
    });
    connect(address_->lineEdit(), &QLineEdit::returnPressed, this, [this] {
        if (!connected_ && connect_->isEnabled())
            emit connectRequested(url());
    });
    refreshPorts();
    setUrl("tcp://127.0.0.1:5555");
}

QString RobotAddressBar::url() const {
    return normalizeRobotUrl(address_->currentText());
}

void RobotAddressBar::setUrl(const QString& url) {
    address_->setEditText(url);
}

QByteArray RobotAddressBar::token() const {
    return token_->text().toUtf8();
}

void RobotAddressBar::setToken(const QByteArray& token) {
    token_->setText(QString::fromUtf8(token));
}

void RobotAddressBar::refreshPorts() {
    const QString typed = address_->currentText();
    address_->clear();
    address_->addItem("tcp://127.0.0.1:5555");
    address_->addItems(serialPortUrls());
    address_->setEditText(typed);
}

void RobotAddressBar::setConnectionState(bool connected, bool busy) {
    connected_ = connected;
    connect_->setText(connected ? tr("Disconnect") : busy ? tr("Connecting\u2026") : tr("Connect"));
    connect_->setEnabled(connected || !busy);
    address_->setEnabled(!connected && !busy);
}

} // namespace gs::widgets
