#pragma once
#include <string>

namespace gs {

/// Writes `contents` to `path` atomically: a temporary file in the same folder, written, fsynced
/// and closed with every result checked, then renamed over the target and the folder fsynced,
/// so neither a crash nor a late write error (full disk, quota, a network file system failing
/// at close) leaves a short file in place of the good one. The replaced file's permission bits
/// are kept (a new file gets 0644); a symlink is written through to the file it names (the
/// link stays); temporaries left by writers that died are removed. Throws std::runtime_error
/// naming the path and the system's reason; the previous file is then unchanged (except when
/// only the final folder sync failed, which the message says). Tests inject failures through
/// gs::io::failNthCall (common/io_fault.h).
void writeFileAtomically(const std::string& path, const std::string& contents);

/// Reads a whole file; throws InputError naming the path if it cannot be read.
std::string readWholeFile(const std::string& path);

} // namespace gs
