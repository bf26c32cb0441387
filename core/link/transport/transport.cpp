#include "link/transport/transport.h"

#include "link/transport/serial_transport.h"
#include "link/transport/tcp_transport.h"
#include "link/transport/transport_url.h"

namespace gs::link {

std::unique_ptr<Transport> createTransport(const QString& url, QObject* parent) {
    const TransportUrl parsed = parseTransportUrl(url);
    if (parsed.kind == TransportUrl::Kind::Serial)
        return std::make_unique<SerialTransport>(parsed.device, parsed.baud, parent);
    return std::make_unique<TcpTransport>(parsed.host, parsed.port, parent);
}

} // namespace gs::link
