#pragma once
// Checked low-level file I/O with a fault-injection hook for tests. Every write(2), fsync(2),
// fdatasync(2) and close(2) the atomic writer and the data set recorder make goes through
// these functions, so a test can make the n-th of them fail (a full disk, a quota, a network
// file system that reports its error at close) and check that nothing a user made is lost.
// Without an armed failure they are the plain system calls.
#include <cstddef>
#include <sys/types.h>

namespace gs::io {

enum class Op { Any, Write, Sync, Close };

/// Test hook: the n-th (1-based, counted from now) call of kind `op` fails with `err`
/// (Op::Any counts every kind). Later calls succeed again, unless `andAfter` (a disk that
/// stays full): then every later call of that kind fails too. n <= 0 disarms it.
void failNthCall(int n, int err, Op op = Op::Any, bool andAfter = false);
/// Disarms the hook and resets its count.
void clearFailure();
/// How many calls of the armed kind were made since failNthCall.
int callsSinceArmed();

ssize_t write(int fd, const void* data, size_t size);
int fsync(int fd);
int fdatasync(int fd);
int close(int fd);

/// Writes all of `size` bytes (retrying short writes and EINTR); false with errno set on error.
bool writeAll(int fd, const char* data, size_t size);

} // namespace gs::io
