#pragma once
// A small, fast, seedable generator (xoshiro256**, seeded by splitmix64). Every random
// choice in the engine draws from an Rng passed in explicitly: no global generators, so a
// run is reproducible from its seed on any platform (std:: distributions are not portable,
// hence the helpers below).
#include <cstdint>

namespace gs {

class Rng {
public:
    explicit Rng(uint64_t seed = 1) { reseed(seed); }

    void reseed(uint64_t seed) {
        uint64_t x = seed;
        for (auto& word : s_)
            word = splitmix64(x);
    }

    uint64_t next() {
        const uint64_t result = rotl(s_[1] * 5, 7) * 9;
        const uint64_t t = s_[1] << 17;
        s_[2] ^= s_[0];
        s_[3] ^= s_[1];
        s_[1] ^= s_[2];
        s_[0] ^= s_[3];
        s_[2] ^= t;
        s_[3] = rotl(s_[3], 45);
        return result;
    }

    /// Uniform in [0, 1).
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    /// Uniform integer in [0, n), n > 0 (Lemire's method, unbiased).
    uint64_t below(uint64_t n) {
        __uint128_t m = static_cast<__uint128_t>(next()) * n;
        uint64_t l = static_cast<uint64_t>(m);
        if (l < n) {
            uint64_t t = -n % n;
            while (l < t) {
                m = static_cast<__uint128_t>(next()) * n;
                l = static_cast<uint64_t>(m);
            }
        }
        return static_cast<uint64_t>(m >> 64);
    }
    int intIn(int lo, int hiInclusive) {
        return lo + static_cast<int>(below(static_cast<uint64_t>(hiInclusive - lo + 1)));
    }
    bool chance(double p) { return uniform() < p; }
    /// Standard normal (Box-Muller, one value per call, deterministic).
    double normal();

    struct State {
        uint64_t s[4];
    };
    State state() const { return {{s_[0], s_[1], s_[2], s_[3]}}; }
    void setState(const State& st) {
        for (int i = 0; i < 4; ++i)
            s_[i] = st.s[i];
    }

    static uint64_t splitmix64(uint64_t& x) {
        uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }

private:
    static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
    uint64_t s_[4];
};

} // namespace gs
