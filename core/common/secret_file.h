#pragma once
// Secrets (the robot link's HELLO token) from a file or the environment instead of the command
// line, where every user of the machine sees them in `ps`.
#include <string>

namespace gs {

/// The environment variable robotd, the CLI and the studio read the token from.
constexpr const char* kRobotTokenEnv = "GAITSTUDIO_ROBOT_TOKEN";
/// ... and the one naming a token file.
constexpr const char* kRobotTokenFileEnv = "GAITSTUDIO_ROBOT_TOKEN_FILE";

/// Reads a token file: its first line, without the line end. Refuses (gs::InputError naming
/// `option`, the file and its mode) a file that its group or others can read or write, one
/// that is not a regular file, an empty token and one longer than `maxBytes`.
std::string readTokenFile(const std::string& path, const std::string& option, size_t maxBytes = 64);

/// The token to use: `fromFile` (read with readTokenFile) if given, else `given` if not empty,
/// else the file named by GAITSTUDIO_ROBOT_TOKEN_FILE, else GAITSTUDIO_ROBOT_TOKEN, else "".
/// Giving both a file and a token is an InputError.
std::string resolveToken(const std::string& given, const std::string& fromFile,
                         const std::string& fileOption = "--token-file");

} // namespace gs
