#include "link/transport/transport_url.h"

#include "common/error.h"

namespace gs::link {

namespace {

[[noreturn]] void fail(const QString& url, const std::string& message) {
    throwInputError("", "robot URL", message, url.toStdString());
}

constexpr const char* kForms = "expected tcp://HOST:PORT or serial:/dev/PATH";

TransportUrl parseTcp(const QString& url, const QString& rest) {
    TransportUrl out;
    out.kind = TransportUrl::Kind::Tcp;
    QString portText;
    if (rest.startsWith('[')) {
        const qsizetype close = rest.indexOf(']');
        if (close < 0)
            fail(url, "unterminated '[' in the IPv6 address");
        out.host = rest.mid(1, close - 1);
        if (rest.mid(close + 1, 1) != ":")
            fail(url, std::string("missing port: ") + kForms);
        portText = rest.mid(close + 2);
    } else {
        const qsizetype colon = rest.lastIndexOf(':');
        if (colon < 0)
            fail(url, std::string("missing port: ") + kForms);
        out.host = rest.left(colon);
        portText = rest.mid(colon + 1);
    }
    if (portText.endsWith('/'))
        portText.chop(1);
    if (out.host.isEmpty())
        fail(url, "missing host name");
    if (out.host.contains('/') || out.host.contains(' '))
        fail(url, "bad host name");
    bool ok = false;
    const uint port = portText.toUInt(&ok);
    if (!ok || port == 0 || port > 65535)
        fail(url, "port must be a number 1..65535");
    out.port = static_cast<quint16>(port);
    return out;
}

TransportUrl parseSerial(const QString& url, QString rest) {
    TransportUrl out;
    out.kind = TransportUrl::Kind::Serial;
    if (rest.startsWith("//"))
        rest = rest.mid(2); // serial:///dev/ttyUSB0
    const qsizetype query = rest.indexOf('?');
    out.device = query < 0 ? rest : rest.left(query);
    if (!out.device.startsWith('/'))
        fail(url, "the serial device must be an absolute path, e.g. serial:/dev/rfcomm0");
    if (query >= 0) {
        const QString option = rest.mid(query + 1);
        if (!option.startsWith("baud="))
            fail(url, "the only serial option is baud=N");
        bool ok = false;
        out.baud = option.mid(5).toInt(&ok);
        if (!ok || out.baud <= 0)
            fail(url, "baud must be a positive number");
    }
    return out;
}

} // namespace

QString TransportUrl::toString() const {
    if (kind == Kind::Serial)
        return "serial:" + device + (baud != 115200 ? "?baud=" + QString::number(baud) : "");
    const QString h = host.contains(':') ? "[" + host + "]" : host;
    return "tcp://" + h + ":" + QString::number(port);
}

TransportUrl parseTransportUrl(const QString& url) {
    const QString text = url.trimmed();
    if (text.startsWith("tcp://", Qt::CaseInsensitive))
        return parseTcp(text, text.mid(6));
    if (text.startsWith("serial:", Qt::CaseInsensitive))
        return parseSerial(text, text.mid(7));
    if (text.isEmpty())
        fail(url, std::string("empty: ") + kForms);
    fail(url, std::string("unknown scheme: ") + kForms);
}

} // namespace gs::link
