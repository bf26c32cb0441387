#pragma once
// CRC-32/ISO-HDLC (the zlib/PNG CRC: reflected poly 0xEDB88320, init and final xor
// 0xFFFFFFFF): the whole-gait checksum of UPLOAD_BEGIN / UPLOAD_END.
// Check value: "123456789" -> 0xCBF43926.
#include <cstddef>
#include <cstdint>

namespace gs::link {

/// Continues a CRC-32 over `size` more bytes; start with 0 (the xors are applied inside, so
/// crc32(a + b) == crc32Update(crc32Update(0, a), b)).
uint32_t crc32Update(uint32_t crc, const uint8_t* data, size_t size);

inline uint32_t crc32(const uint8_t* data, size_t size) {
    return crc32Update(0, data, size);
}

} // namespace gs::link
