#pragma once
// CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection, no final xor): the frame
// check of the link protocol. Check value: "123456789" -> 0x29B1.
#include <cstddef>
#include <cstdint>

namespace gs::link {

constexpr uint16_t kCrc16Init = 0xFFFF;

/// Continues a CRC over `size` more bytes; start with kCrc16Init.
uint16_t crc16Update(uint16_t crc, const uint8_t* data, size_t size);

inline uint16_t crc16CcittFalse(const uint8_t* data, size_t size) {
    return crc16Update(kCrc16Init, data, size);
}

} // namespace gs::link
