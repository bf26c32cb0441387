#include "pty_port.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

namespace gs::robotd {

namespace {
std::string sysError(const char* what) {
    return std::string(what) + ": " + std::strerror(errno);
}
} // namespace

PtyPort::~PtyPort() {
    if (slave_ >= 0)
        ::close(slave_);
    if (master_ >= 0)
        ::close(master_);
}

bool PtyPort::open(std::string* error) {
    master_ = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master_ < 0) {
        *error = sysError("posix_openpt");
        return false;
    }
    if (::grantpt(master_) != 0 || ::unlockpt(master_) != 0) {
        *error = sysError("grantpt/unlockpt");
        return false;
    }
    const char* name = ::ptsname(master_);
    if (!name) {
        *error = sysError("ptsname");
        return false;
    }
    path_ = name;
    slave_ = ::open(name, O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (slave_ < 0) {
        *error = sysError(("open " + path_).c_str());
        return false;
    }
    termios tio{};
    if (::tcgetattr(slave_, &tio) != 0) {
        *error = sysError("tcgetattr");
        return false;
    }
    ::cfmakeraw(&tio);
    tio.c_cc[VMIN] = 0;
    tio.c_cc[VTIME] = 0;
    if (::tcsetattr(slave_, TCSANOW, &tio) != 0) {
        *error = sysError("tcsetattr");
        return false;
    }
    ::fcntl(master_, F_SETFL, ::fcntl(master_, F_GETFL) | O_NONBLOCK);
    return true;
}

size_t PtyPort::read(uint8_t* data, size_t size) {
    const ssize_t n = ::read(master_, data, size);
    return n > 0 ? static_cast<size_t>(n) : 0;
}

void PtyPort::write(const uint8_t* data, size_t size) {
    size_t done = 0;
    while (done < size) {
        const ssize_t n = ::write(master_, data + done, size - done);
        if (n > 0) {
            done += static_cast<size_t>(n);
            continue;
        }
        if (n < 0 && errno == EINTR)
            continue;
        dropped_ += size - done; // full (nobody reading) or gone
        return;
    }
}

} // namespace gs::robotd
