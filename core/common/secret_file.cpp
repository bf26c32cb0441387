#include "common/secret_file.h"
#include "common/error.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace gs {

namespace {
std::string octal(unsigned mode) {
    char text[8];
    std::snprintf(text, sizeof text, "%04o", mode & 07777u);
    return text;
}
} // namespace

std::string readTokenFile(const std::string& path, const std::string& option, size_t maxBytes) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
    if (fd < 0)
        throwInputError(path, option,
                        std::string("cannot open the token file (") + std::strerror(errno) + ")");
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        ::close(fd);
        throwInputError(path, option, "the token file is not a regular file");
    }
    if ((st.st_mode & 077) != 0) {
        ::close(fd);
        throwInputError(path, option,
                        "the token file can be read or written by other users: chmod 600 it",
                        "mode " + octal(st.st_mode));
    }
    std::string text;
    char buffer[256];
    for (;;) {
        const ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            break;
        text.append(buffer, static_cast<size_t>(n));
        if (text.size() > 4096)
            break;
    }
    ::close(fd);
    const size_t end = text.find_first_of("\r\n");
    if (end != std::string::npos)
        text.resize(end);
    if (text.empty())
        throwInputError(path, option, "the token file is empty");
    if (text.size() > maxBytes)
        throwInputError(path, option, "the token is at most " + std::to_string(maxBytes) + " bytes",
                        std::to_string(text.size()) + " bytes");
    return text;
}

std::string resolveToken(const std::string& given, const std::string& fromFile,
                         const std::string& fileOption) {
    if (!fromFile.empty() && !given.empty())
        throwInputError("", fileOption, "give either a token or a token file, not both");
    if (!fromFile.empty())
        return readTokenFile(fromFile, fileOption);
    if (!given.empty())
        return given;
    if (const char* file = std::getenv(kRobotTokenFileEnv); file && *file)
        return readTokenFile(file, kRobotTokenFileEnv);
    if (const char* token = std::getenv(kRobotTokenEnv); token && *token)
        return token;
    return {};
}

} // namespace gs
