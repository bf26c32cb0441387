#pragma once
#include <string>

namespace gs {

/// Writes `contents` to `path` atomically: a temporary file in the same folder, flushed and
/// fsynced, then renamed over the target, so a crash never leaves a half-written file.
/// Throws std::runtime_error naming the path on failure.
void writeFileAtomically(const std::string& path, const std::string& contents);

/// Reads a whole file; throws InputError naming the path if it cannot be read.
std::string readWholeFile(const std::string& path);

} // namespace gs
