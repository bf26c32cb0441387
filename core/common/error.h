#pragma once
// Errors that reach the user. An InputError names what was wrong and where: file, key or
// line/column, and the offending value, so a one-line message is enough to fix the input.
#include <stdexcept>
#include <string>

namespace gs {

class InputError : public std::runtime_error {
public:
    explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

/// "FILE: KEY: MESSAGE (value VALUE)", one line: control characters are shown escaped (\n,
/// \x01). Empty parts are left out.
std::string formatInputError(const std::string& file, const std::string& key,
                             const std::string& message, const std::string& value = {});

[[noreturn]] void throwInputError(const std::string& file, const std::string& key,
                                  const std::string& message, const std::string& value = {});

} // namespace gs
