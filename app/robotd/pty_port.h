#pragma once
// A pseudo-terminal standing in for the robot's serial line (Bluetooth SPP, USB serial): the
// daemon holds the master side; a host opens the slave path (/dev/pts/N) as a serial port.
// Raw mode (no echo, no line editing, 8-bit clean). The daemon also keeps the slave open, so
// the line survives hosts opening and closing it. Non-blocking; output that does not fit
// (nobody reading) is dropped and counted.
#include <cstddef>
#include <cstdint>
#include <string>

namespace gs::robotd {

class PtyPort {
public:
    PtyPort() = default;
    ~PtyPort();
    PtyPort(const PtyPort&) = delete;
    PtyPort& operator=(const PtyPort&) = delete;

    /// Opens a new pseudo-terminal. False with `error` set if that fails.
    bool open(std::string* error);
    const std::string& path() const { return path_; }
    int masterFd() const { return master_; }

    /// Reads what the host wrote, up to `size` bytes; 0 when nothing is waiting.
    size_t read(uint8_t* data, size_t size);
    void write(const uint8_t* data, size_t size);
    uint64_t bytesDropped() const { return dropped_; }

private:
    int master_ = -1;
    int slave_ = -1;
    std::string path_;
    uint64_t dropped_ = 0;
};

} // namespace gs::robotd
