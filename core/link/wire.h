#pragma once
// Little-endian field readers and writers for payloads (internal to gs_link_protocol).
// Both sides offer the same calls so one field list per message serves encode and decode.
#include <array>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace gs::link::wire {

inline void putU16(uint8_t* p, uint16_t v) {
    p[0] = static_cast<uint8_t>(v);
    p[1] = static_cast<uint8_t>(v >> 8);
}
inline uint16_t getU16(const uint8_t* p) {
    return static_cast<uint16_t>(p[0] | (p[1] << 8));
}

class Writer {
public:
    explicit Writer(std::vector<uint8_t>& out) : out_(out) {}

    void u8(uint8_t v) { out_.push_back(v); }
    void u16(uint16_t v) {
        u8(static_cast<uint8_t>(v));
        u8(static_cast<uint8_t>(v >> 8));
    }
    void u32(uint32_t v) {
        u16(static_cast<uint16_t>(v));
        u16(static_cast<uint16_t>(v >> 16));
    }
    void i16(int16_t v) { u16(static_cast<uint16_t>(v)); }
    template <size_t N> void i16(const std::array<int16_t, N>& values) {
        for (int16_t v : values)
            i16(v);
    }
    void i32(int32_t v) { u32(static_cast<uint32_t>(v)); }
    template <size_t N> void i32(const std::array<int32_t, N>& values) {
        for (int32_t v : values)
            i32(v);
    }
    template <class E> void e8(E v) { u8(static_cast<uint8_t>(v)); }
    /// u8 length + bytes.
    void str(const std::string& s, size_t maxSize, const char* field) {
        checkSize(s.size(), maxSize, field);
        u8(static_cast<uint8_t>(s.size()));
        out_.insert(out_.end(), s.begin(), s.end());
    }
    /// u16 length + bytes.
    void bytes(const std::vector<uint8_t>& b, size_t maxSize, const char* field) {
        checkSize(b.size(), maxSize, field);
        u16(static_cast<uint16_t>(b.size()));
        out_.insert(out_.end(), b.begin(), b.end());
    }

private:
    static void checkSize(size_t size, size_t maxSize, const char* field) {
        if (size > maxSize)
            throw std::invalid_argument(std::string("link: ") + field + " is " +
                                        std::to_string(size) + " bytes, at most " +
                                        std::to_string(maxSize) + " allowed");
    }
    std::vector<uint8_t>& out_;
};

/// Reads fields from a bounded payload. Reading past the end, or a length prefix above its
/// limit, sets failed() and yields zeros; nothing is ever read outside [data, data+size).
class Reader {
public:
    Reader(const uint8_t* data, size_t size) : data_(data), size_(size) {}

    bool failed() const { return failed_; }
    bool atEnd() const { return pos_ == size_; }

    void u8(uint8_t& v) { v = take(1) ? data_[pos_ - 1] : 0; }
    void u16(uint16_t& v) { v = take(2) ? getU16(data_ + pos_ - 2) : 0; }
    void u32(uint32_t& v) {
        uint16_t lo = 0, hi = 0;
        u16(lo);
        u16(hi);
        v = static_cast<uint32_t>(lo) | (static_cast<uint32_t>(hi) << 16);
    }
    void i16(int16_t& v) {
        uint16_t u = 0;
        u16(u);
        v = static_cast<int16_t>(u);
    }
    template <size_t N> void i16(std::array<int16_t, N>& values) {
        for (int16_t& v : values)
            i16(v);
    }
    void i32(int32_t& v) {
        uint32_t u = 0;
        u32(u);
        v = static_cast<int32_t>(u);
    }
    template <size_t N> void i32(std::array<int32_t, N>& values) {
        for (int32_t& v : values)
            i32(v);
    }
    template <class E> void e8(E& v) {
        uint8_t u = 0;
        u8(u);
        v = static_cast<E>(u);
    }
    void str(std::string& s, size_t maxSize, const char*) {
        uint8_t n = 0;
        u8(n);
        s.clear();
        if (n > maxSize)
            failed_ = true;
        else if (take(n))
            s.assign(reinterpret_cast<const char*>(data_ + pos_ - n), n);
    }
    void bytes(std::vector<uint8_t>& b, size_t maxSize, const char*) {
        uint16_t n = 0;
        u16(n);
        b.clear();
        if (n > maxSize)
            failed_ = true;
        else if (take(n))
            b.assign(data_ + pos_ - n, data_ + pos_);
    }

private:
    bool take(size_t n) {
        if (failed_ || size_ - pos_ < n) {
            failed_ = true;
            return false;
        }
        pos_ += n;
        return true;
    }
    const uint8_t* data_;
    size_t size_;
    size_t pos_ = 0;
    bool failed_ = false;
};

} // namespace gs::link::wire
