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

void AuthGuard::forgetOld(int64_t now_ms) {
    for (auto it = failures_ms_.begin(); it != failures_ms_.end();) {
        auto& times = it->second;
        while (!times.empty() && now_ms - times.front() >= kMinute_ms)
            times.pop_front();
        it = times.empty() ? failures_ms_.erase(it) : std::next(it);
    }
}

AuthGuard::Verdict AuthGuard::check(const std::string& token, const std::string& address,
                                    int64_t now_ms) {
    if (!required_)
        return Verdict::Accept;
    forgetOld(now_ms);
    const auto it = failures_ms_.find(address);
    if (it != failures_ms_.end() && static_cast<int>(it->second.size()) >= kMaxFailuresPerMinute)
        return Verdict::Locked;
    if (equalInConstantTime(token, token_))
        return Verdict::Accept;
    // Bounded memory under a flood of addresses: the address whose last failure is oldest goes.
    if (it == failures_ms_.end() && failures_ms_.size() >= kMaxAddresses) {
        auto oldest = std::min_element(
            failures_ms_.begin(), failures_ms_.end(),
            [](const auto& a, const auto& b) { return a.second.back() < b.second.back(); });
        failures_ms_.erase(oldest);
    }
    failures_ms_[address].push_back(now_ms);
    return Verdict::Reject;
}

} // namespace gs::robotd
