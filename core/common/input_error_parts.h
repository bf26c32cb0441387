#pragma once
// The parts of an InputError, for machine-readable output (gaitstudio-cli --json): what
// throwInputError throws. Catch InputError as usual; dynamic_cast to this for the parts.
#include "common/error.h"

namespace gs {

class InputErrorParts : public InputError {
public:
    InputErrorParts(std::string file, std::string key, const std::string& message,
                    std::string value)
        : InputError(formatInputError(file, key, message, value)), file_(std::move(file)),
          key_(std::move(key)), value_(std::move(value)) {}
    const std::string& file() const { return file_; }
    const std::string& key() const { return key_; }
    const std::string& value() const { return value_; }

private:
    std::string file_, key_, value_;
};

} // namespace gs
