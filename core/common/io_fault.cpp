#include "common/io_fault.h"

#include <atomic>
#include <cerrno>
#include <unistd.h>

namespace gs::io {

namespace {

std::atomic<int> armedAt{0}; // fail the call with this 1-based number; 0 = disarmed
std::atomic<int> armedErr{0};
std::atomic<int> armedOp{0};
std::atomic<int> calls{0};
std::atomic<bool> sticky{false};

/// True (with errno set) when this call is the armed one.
bool injected(Op op) {
    if (armedAt.load() <= 0)
        return false;
    const Op want = static_cast<Op>(armedOp.load());
    if (want != Op::Any && want != op)
        return false;
    const int call = calls.fetch_add(1) + 1;
    if (call != armedAt.load() && !(sticky.load() && call > armedAt.load()))
        return false;
    errno = armedErr.load();
    return true;
}

} // namespace

void failNthCall(int n, int err, Op op, bool andAfter) {
    armedAt = 0;
    calls = 0;
    sticky = andAfter;
    armedErr = err;
    armedOp = static_cast<int>(op);
    armedAt = n > 0 ? n : 0;
}

void clearFailure() {
    armedAt = 0;
    calls = 0;
}

int callsSinceArmed() {
    return calls.load();
}

ssize_t write(int fd, const void* data, size_t size) {
    if (injected(Op::Write))
        return -1;
    return ::write(fd, data, size);
}

int fsync(int fd) {
    if (injected(Op::Sync))
        return -1;
    return ::fsync(fd);
}

int fdatasync(int fd) {
    if (injected(Op::Sync))
        return -1;
    return ::fdatasync(fd);
}

int close(int fd) {
    if (injected(Op::Close)) {
        const int e = errno;
        ::close(fd); // the descriptor is gone either way, as with a real failing close(2)
        errno = e;
        return -1;
    }
    return ::close(fd);
}

bool writeAll(int fd, const char* data, size_t size) {
    while (size > 0) {
        const ssize_t n = write(fd, data, size);
        if (n < 0) {
            if (errno == EINTR)
                continue;
            return false;
        }
        if (n == 0) {
            errno = EIO;
            return false;
        }
        data += n;
        size -= static_cast<size_t>(n);
    }
    return true;
}

} // namespace gs::io
