#pragma once
// What the fuzz targets share: a failed invariant aborts (libFuzzer keeps the input), and the
// input read as a little-endian byte stream that yields zeros once it is used up.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace gs::fuzz {

inline void check(bool ok, const char* what) {
    if (!ok) {
        std::fprintf(stderr, "fuzz invariant failed: %s\n", what);
        std::abort();
    }
}

struct Reader {
    const uint8_t* p;
    size_t left;
    uint8_t u8() {
        if (!left)
            return 0;
        --left;
        return *p++;
    }
    uint16_t u16() { return uint16_t(u8() | (u8() << 8)); }
    uint32_t u32() { return uint32_t(u16()) | (uint32_t(u16()) << 16); }
    /// Up to `max` bytes, the length read first.
    std::string text(size_t max) {
        std::string s(u8() % (max + 1), '\0');
        for (auto& c : s)
            c = char(u8());
        return s;
    }
};

} // namespace gs::fuzz
