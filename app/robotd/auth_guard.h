#pragma once
// The HELLO token check of docs/robot-protocol.md ("Authentication"): required on a listener
// that is not on a loopback address (or when told so), compared in constant time, at most 5
// wrong HELLOs a minute per listener. Plain C++.
#include <cstdint>
#include <deque>
#include <string>

namespace gs::robotd {

class AuthGuard {
public:
    AuthGuard(std::string token, bool required) : token_(std::move(token)), required_(required) {}

    enum class Verdict { Accept, Reject, Locked };
    /// Checks a HELLO's token at robot time `now_ms`. Locked: 5 wrong tokens within the last
    /// minute, so nothing is accepted until the oldest of them is a minute old.
    Verdict check(const std::string& token, int64_t now_ms);
    bool required() const { return required_; }

    static bool equalInConstantTime(const std::string& a, const std::string& b);

private:
    std::string token_;
    bool required_;
    std::deque<int64_t> failures_ms_;
};

} // namespace gs::robotd
