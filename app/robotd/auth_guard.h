#pragma once
// The HELLO token check of docs/robot-protocol.md ("Authentication"): required on a listener
// that is not on a loopback address (or when told so), compared in constant time, at most 5
// wrong HELLOs a minute per client address. The lockout is per address so that a stranger
// guessing tokens locks out only itself, never the owner connecting from elsewhere (or over
// the serial line). Plain C++.
#include <cstdint>
#include <deque>
#include <map>
#include <string>

namespace gs::robotd {

class AuthGuard {
public:
    AuthGuard(std::string token, bool required) : token_(std::move(token)), required_(required) {}

    enum class Verdict { Accept, Reject, Locked };
    /// Checks a HELLO's token from client `address` (an IP address, "pty") at robot time
    /// `now_ms`. Locked: 5 wrong tokens from that address within the last minute, so nothing
    /// from it is accepted until the oldest of them is a minute old. Other addresses are not
    /// affected.
    Verdict check(const std::string& token, const std::string& address, int64_t now_ms);
    bool required() const { return required_; }
    /// Addresses with a wrong token in the last minute (bounded: kMaxAddresses).
    size_t addressesTracked() const { return failures_ms_.size(); }

    static bool equalInConstantTime(const std::string& a, const std::string& b);
    static constexpr size_t kMaxAddresses = 4096;

private:
    void forgetOld(int64_t now_ms);
    std::string token_;
    bool required_;
    std::map<std::string, std::deque<int64_t>> failures_ms_;
};

} // namespace gs::robotd
