#include "common/resources.h"
#include "common/error.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace gs {

namespace fs = std::filesystem;

std::string resourceDir() {
    if (const char* env = std::getenv("GAITSTUDIO_RESOURCES"); env && *env)
        return env;
    std::error_code ec;
    fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        fs::path installed = exe.parent_path().parent_path() / "share" / "gaitstudio";
        if (fs::is_directory(installed / "robots", ec))
            return installed.string();
    }
    if (fs::is_directory(fs::path(GS_RESOURCE_DIR_BUILD) / "robots", ec))
        return GS_RESOURCE_DIR_BUILD;
    return GS_RESOURCE_DIR_INSTALL;
}

std::string resourcePath(const std::string& relative) {
    fs::path p = fs::path(resourceDir()) / relative;
    std::error_code ec;
    if (!fs::exists(p, ec))
        throwInputError(p.string(), "", "bundled resource not found (set GAITSTUDIO_RESOURCES)");
    return p.string();
}

} // namespace gs
