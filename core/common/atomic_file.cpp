#include "common/atomic_file.h"
#include "common/error.h"
#include "common/io_fault.h"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace gs {

namespace {

constexpr const char* kTmpMarker = ".tmp.";

[[noreturn]] void fail(const std::string& path, const std::string& what, int err) {
    throw std::runtime_error(path + ": " + what + " (" + std::strerror(err) + ")");
}

/// The file a write to `path` should replace: `path` itself, or the end of its symlink chain
/// (so saving through a link updates the linked file and keeps the link).
std::string resolveTarget(const std::string& path) {
    fs::path p(path);
    for (int hops = 0; hops < 40; ++hops) {
        std::error_code ec;
        if (!fs::is_symlink(fs::symlink_status(p, ec)))
            return p.string();
        const fs::path next = fs::read_symlink(p, ec);
        if (ec)
            return p.string();
        p = next.is_absolute() ? next : p.parent_path() / next;
    }
    throw std::runtime_error(path + ": cannot write (too many levels of symbolic links)");
}

/// Removes `<name>.tmp.<pid>[.<n>]` files next to `target` left by writers that died (their
/// process no longer exists). Files of a live process are left alone.
void removeStaleTemporaries(const fs::path& target) {
    const std::string prefix = target.filename().string() + kTmpMarker;
    std::error_code ec;
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0)
            continue;
        const std::string rest = name.substr(prefix.size());
        const std::string pidText = rest.substr(0, rest.find('.'));
        if (pidText.empty() || pidText.find_first_not_of("0123456789") != std::string::npos ||
            pidText.size() > 9)
            continue;
        const pid_t pid = static_cast<pid_t>(std::stol(pidText));
        if (pid == ::getpid() || (::kill(pid, 0) != 0 && errno == ESRCH)) {
            std::error_code rm;
            if (pid != ::getpid() || rest.find('.') == std::string::npos)
                fs::remove(it->path(), rm);
        }
    }
}

void syncFolder(const std::string& path, const fs::path& target) {
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd < 0)
        fail(path, "saved, but its folder cannot be opened to sync it", errno);
    if (io::fsync(dfd) != 0) {
        const int e = errno;
        ::close(dfd);
        // EINVAL: the file system does not sync folders (some FUSE and network ones).
        if (e != EINVAL)
            fail(path, "saved, but syncing its folder failed", e);
        return;
    }
    ::close(dfd);
}

} // namespace

void writeFileAtomically(const std::string& path, const std::string& contents) {
    const std::string target = resolveTarget(path);
    removeStaleTemporaries(target);

    // Keep the mode of the file being replaced; a new file gets rw-r--r--.
    mode_t mode = 0644;
    struct stat st {};
    if (::stat(target.c_str(), &st) == 0) {
        if (!S_ISREG(st.st_mode))
            throw std::runtime_error(path + ": cannot write (not a regular file)");
        mode = st.st_mode & 07777;
    }

    static std::atomic<unsigned> counter{0};
    const std::string tmp = target + kTmpMarker + std::to_string(::getpid()) + "." +
                            std::to_string(counter.fetch_add(1));
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
    if (fd < 0)
        fail(path, "cannot write", errno);
    auto abandon = [&](const std::string& what, int err, bool closeFd) {
        if (closeFd)
            ::close(fd);
        ::unlink(tmp.c_str());
        fail(path, what + "; the previous file is unchanged", err);
    };
    if (::fchmod(fd, mode) != 0)
        abandon("cannot set the file's mode", errno, true);
    if (!io::writeAll(fd, contents.data(), contents.size()))
        abandon("write failed", errno, true);
    if (io::fsync(fd) != 0)
        abandon("flushing to disk failed", errno, true);
    if (io::close(fd) != 0)
        abandon("closing failed", errno, false);
    if (std::rename(tmp.c_str(), target.c_str()) != 0) {
        const int e = errno;
        ::unlink(tmp.c_str());
        fail(path, "cannot replace; the previous file is unchanged", e);
    }
    syncFolder(path, fs::path(target));
}

std::string readWholeFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throwInputError(path, "", "cannot open file");
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

} // namespace gs
