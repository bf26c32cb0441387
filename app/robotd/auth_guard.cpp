#include "auth_guard.h"

#include <algorithm>

namespace gs::robotd {

namespace {
constexpr int kMaxFailuresPerMinute = 5;
constexpr int64_t kMinute_ms = 60'000;
} // namespace

bool AuthGuard::equalInConstantTime(const std::string& a, const std::string& b) {
    // Time depends only on the longer length, never on where the strings differ.
    const size_t n = std::max(a.size(), b.size());
    unsigned diff = a.size() == b.size() ? 0u : 1u;
    for (size_t i = 0; i < n; ++i) {
        const unsigned char x = i < a.size() ? static_cast<unsigned char>(a[i]) : 0;
        const unsigned char y = i < b.size() ? static_cast<unsigned char>(b[i]) : 0;
        diff |= static_cast<unsigned>(x ^ y);
    }
    return diff == 0;
}

AuthGuard::Verdict AuthGuard::check(const std::string& token, int64_t now_ms) {
    if (!required_)
        return Verdict::Accept;
    while (!failures_ms_.empty() && now_ms - failures_ms_.front() >= kMinute_ms)
        failures_ms_.pop_front();
    if (static_cast<int>(failures_ms_.size()) >= kMaxFailuresPerMinute)
        return Verdict::Locked;
    if (equalInConstantTime(token, token_))
        return Verdict::Accept;
    failures_ms_.push_back(now_ms);
    return Verdict::Reject;
}

} // namespace gs::robotd
