#include "robotd_options.h"

#include "common/error.h"
#include "common/secret_file.h"

namespace gs::robotd {

bool RobotdOptions::tokenRequired() const {
    return requireToken || (!address.isLoopback() && !token.empty());
}

void checkOptions(RobotdOptions& o) {
    o.token = resolveToken(o.token, o.tokenFile);
    const QString listen = QString::fromStdString(o.listen);
    QString host;
    QString portText;
    if (listen.startsWith('[')) {
        const qsizetype close = listen.indexOf(']');
        host = close > 0 ? listen.mid(1, close - 1) : QString();
        portText = close > 0 && listen.mid(close + 1, 1) == ":" ? listen.mid(close + 2) : QString();
    } else {
        const qsizetype colon = listen.lastIndexOf(':');
        host = colon > 0 ? listen.left(colon) : QString();
        portText = colon > 0 ? listen.mid(colon + 1) : QString();
    }
    if (host == "localhost")
        host = "127.0.0.1";
    if (host.isEmpty() || !o.address.setAddress(host))
        throwInputError("", "--listen",
                        "expected ADDRESS:PORT with a numeric address, e.g. 127.0.0.1:5555",
                        o.listen);
    bool ok = false;
    const uint port = portText.toUInt(&ok);
    if (!ok || port > 65535)
        throwInputError("", "--listen", "the port must be a number 0..65535 (0: any free port)",
                        o.listen);
    o.port = static_cast<quint16>(port);
    if (!o.address.isLoopback() && o.token.empty())
        throwInputError("", "--listen",
                        "not a loopback address: give --token so that no stray client on the "
                        "network can drive the robot",
                        o.listen);
    if (o.requireToken && o.token.empty())
        throwInputError("", "--require-token",
                        "needs a token (--token-file, --token or GAITSTUDIO_ROBOT_TOKEN)");
    if (o.token.size() > 64)
        throwInputError("", "--token", "at most 64 bytes",
                        std::to_string(o.token.size()) + " bytes");
    if (o.maxFeedbackRate_hz < 1 || o.maxFeedbackRate_hz > 255)
        throwInputError("", "--rate", "FEEDBACK rate must be 1..255 Hz",
                        std::to_string(o.maxFeedbackRate_hz));
    if (o.gaitSlots < 1 || o.gaitSlots > 16)
        throwInputError("", "--slots", "1..16 gait slots", std::to_string(o.gaitSlots));
    if (!(o.safeSpeed_deg_s > 0))
        throwInputError("", "--safe-speed", "must be positive (deg/s)",
                        std::to_string(o.safeSpeed_deg_s));
    if (o.maxConnections < 1 || o.maxConnections > 1024)
        throwInputError("", "--max-connections", "1..1024", std::to_string(o.maxConnections));
    if (o.helloTimeout_ms < 100 || o.helloTimeout_ms > 600000)
        throwInputError("", "--hello-timeout-ms", "100..600000 ms",
                        std::to_string(o.helloTimeout_ms));
    if (o.maxOutput_kib < 16 || o.maxOutput_kib > 65536)
        throwInputError("", "--max-output-kib", "16..65536 KiB", std::to_string(o.maxOutput_kib));
    if (o.name.size() > 32)
        throwInputError("", "--name", "at most 32 bytes", o.name);
}

} // namespace gs::robotd
