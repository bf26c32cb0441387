#pragma once
#include <string>

namespace gs {

/// The folder of bundled robots, gaits and examples. Looked up in order: the environment
/// variable GAITSTUDIO_RESOURCES, ../share/gaitstudio next to the running executable (an
/// installed package), the source tree's resources/ (a build tree).
std::string resourceDir();

/// resourceDir() + "/" + relative; throws InputError if the file does not exist.
std::string resourcePath(const std::string& relative);

} // namespace gs
