#include "link/messages.h"

#include "link/wire.h"

#include <cmath>
#include <concepts>
#include <stdexcept>
#include <type_traits>
#include <utility>

namespace gs::link {
namespace {

// One field list per message, shared by wire::Writer (const message) and wire::Reader.
// The order here is the payload layout documented in docs/robot-protocol.md.
template <class M, class T>
concept Is = std::same_as<std::remove_const_t<M>, T>;

template <class Io> void fields(Io& io, Is<Hello> auto& m) {
    io.u16(m.protocolVersion);
    io.u8(m.jointCount);
    io.u32(m.capabilities);
    io.u8(m.feedbackRate_hz);
    io.str(m.name, kMaxNameSize, "HELLO name");
    io.str(m.token, kMaxTokenSize, "HELLO token");
}
template <class Io> void fields(Io& io, Is<HelloReply> auto& m) {
    io.u16(m.protocolVersion);
    io.u8(m.jointCount);
    io.u32(m.capabilities);
    io.u8(m.feedbackRate_hz);
    io.u8(m.gaitSlots);
    io.u16(m.maxChunkSize);
    io.u32(m.maxGaitSize);
    io.str(m.name, kMaxNameSize, "HELLO_REPLY name");
}
template <class Io> void fields(Io& io, Is<Heartbeat> auto& m) {
    io.u32(m.time_ms);
}
template <class Io> void fields(Io& io, Is<Ack> auto& m) {
    io.u16(m.ackedSeq);
    io.e8(m.ackedType);
}
template <class Io> void fields(Io& io, Is<Nack> auto& m) {
    io.u16(m.ackedSeq);
    io.e8(m.ackedType);
    io.e8(m.code);
}
template <class Io> void fields(Io& io, Is<Error> auto& m) {
    io.e8(m.code);
    io.str(m.text, kMaxErrorTextSize, "ERROR text");
}
template <class Io> void fields(Io& io, Is<SetRefs> auto& m) {
    io.i16(m.refs_cdeg);
}
template <class Io> void fields(Io& io, Is<Feedback> auto& m) {
    io.u32(m.robotTime_ms);
    io.u16(m.refSeq);
    io.i16(m.angles_cdeg);
    io.i16(m.acc_cm_s2);
    io.i16(m.gyro_ddeg_s);
    io.u16(m.flags);
}
template <class Io> void fields(Io& io, Is<RefClamped> auto& m) {
    io.u16(m.refSeq);
    io.u32(m.clampedMask);
    io.i16(m.applied_cdeg);
}
template <class Io> void fields(Io& io, Is<Status> auto& m) {
    io.u32(m.robotTime_ms);
    io.e8(m.state);
    io.u16(m.flags);
    io.u16(m.battery_mv);
    io.u16(m.validSlots);
    io.u8(m.playingSlot);
    io.u16(m.cyclesDone);
}
template <class Io> void fields(Io& io, Is<Mocap> auto& m) {
    io.u32(m.robotTime_ms);
    io.i32(m.feet_um);
    io.i32(m.trunk_um);
    io.i32(m.rpy_mdeg);
}
template <class Io> void fields(Io& io, Is<SetSetup> auto& m) {
    io.e8(m.setup);
}
template <class Io> void fields(Io& io, Is<UploadBegin> auto& m) {
    io.u8(m.slot);
    io.u32(m.totalSize);
    io.u16(m.chunkCount);
    io.u32(m.gaitCrc32);
}
template <class Io> void fields(Io& io, Is<UploadChunk> auto& m) {
    io.u16(m.index);
    io.bytes(m.data, kMaxChunkDataSize, "UPLOAD_CHUNK data");
}
template <class Io> void fields(Io& io, Is<UploadEnd> auto& m) {
    io.u8(m.slot);
    io.u32(m.totalSize);
    io.u32(m.gaitCrc32);
}
template <class Io> void fields(Io& io, Is<UploadAbort> auto& m) {
    io.u8(m.slot);
}
template <class Io> void fields(Io& io, Is<UploadAck> auto& m) {
    io.u8(m.slot);
    io.u16(m.chunkIndex);
    io.e8(m.status);
    io.u32(m.bytesReceived);
}
template <class Io> void fields(Io& io, Is<Play> auto& m) {
    io.u8(m.slot);
    io.u16(m.cycles);
}
template <class M>
concept NoPayload = Is<M, StatusRequest> || Is<M, Stop> || Is<M, EStop> || Is<M, ClearEStop>;
template <class Io> void fields(Io&, NoPayload auto&) {}

template <class T> bool decodeAs(const uint8_t* payload, size_t size, Message& out) {
    T message{};
    wire::Reader reader(payload, size);
    fields(reader, message);
    if (reader.failed() || !reader.atEnd())
        return false;
    out = std::move(message);
    return true;
}

using DecodeFn = bool (*)(const uint8_t*, size_t, Message&);

/// Decoder of each type id (nullptr: unknown type), built from the variant's alternatives.
template <size_t... I> constexpr std::array<DecodeFn, 256> makeDecoders(std::index_sequence<I...>) {
    std::array<DecodeFn, 256> table{};
    ((table[static_cast<uint8_t>(std::variant_alternative_t<I, Message>::kType)] =
          &decodeAs<std::variant_alternative_t<I, Message>>),
     ...);
    return table;
}

constexpr std::array<DecodeFn, 256> kDecoders =
    makeDecoders(std::make_index_sequence<std::variant_size_v<Message>>{});

} // namespace

MessageType messageType(const Message& message) {
    return std::visit([](const auto& m) { return std::decay_t<decltype(m)>::kType; }, message);
}

void encodePayload(const Message& message, std::vector<uint8_t>& out) {
    wire::Writer writer(out);
    std::visit([&](const auto& m) { fields(writer, m); }, message);
}

PayloadStatus decodePayload(uint8_t type, const uint8_t* payload, size_t size, Message& out) {
    const DecodeFn decode = kDecoders[type];
    if (decode == nullptr)
        return PayloadStatus::UnknownType;
    return decode(payload, size, out) ? PayloadStatus::Ok : PayloadStatus::BadLayout;
}

int16_t centidegFromDeg(double deg) {
    if (std::isnan(deg))
        throw std::invalid_argument("link: joint angle is NaN");
    const double cdeg = std::round(deg * 100.0);
    if (cdeg >= 32767.0)
        return 32767;
    if (cdeg <= -32768.0)
        return -32768;
    return static_cast<int16_t>(cdeg);
}

} // namespace gs::link
