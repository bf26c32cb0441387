#include "gait/phenotype_key.h"

#include <cstring>

namespace gs::gait {

namespace {

bool sameColumn(const Gait& g, int a, int b) {
    if (g.encoding == Encoding::Discrete) {
        for (int leg = 0; leg < robot::kLegs; ++leg)
            if (g.stateAt(leg, a) != g.stateAt(leg, b))
                return false;
        return true;
    }
    for (int j = 0; j < robot::kJoints; ++j)
        if (g.refAt_deg(j, a) != g.refAt_deg(j, b))
            return false;
    return true;
}

/// Two independent 64-bit streams (FNV-1a and a splitmix chain) make a 128-bit key.
struct Hasher {
    uint64_t fnv = 0xcbf29ce484222325ULL;
    uint64_t mix = 0x6a09e667f3bcc909ULL;

    void add(uint64_t word) {
        for (int i = 0; i < 8; ++i) {
            fnv ^= (word >> (8 * i)) & 0xffU;
            fnv *= 0x100000001b3ULL;
        }
        uint64_t x = mix ^ word;
        mix = splitmix(x);
    }
    void add(double value) {
        if (value == 0.0)
            value = 0.0; // -0 and +0 play the same
        uint64_t bits = 0;
        std::memcpy(&bits, &value, sizeof bits);
        add(bits);
    }
    static uint64_t splitmix(uint64_t x) {
        uint64_t z = x + 0x9e3779b97f4a7c15ULL;
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }
};

std::string hex(uint64_t v) {
    static const char* digits = "0123456789abcdef";
    std::string s(16, '0');
    for (int i = 15; i >= 0; --i, v >>= 4)
        s[static_cast<size_t>(i)] = digits[v & 0xfU];
    return s;
}

} // namespace

int minimalPeriod(const Gait& gait) {
    const int p = gait.period();
    for (int d = 1; d < p; ++d) {
        if (p % d != 0)
            continue;
        bool repeats = true;
        for (int t = d; t < p && repeats; ++t)
            repeats = sameColumn(gait, t, t - d);
        if (repeats)
            return d;
    }
    return p;
}

std::string phenotypeKey(const Gait& gait) {
    Hasher h;
    const int p = minimalPeriod(gait);
    h.add(static_cast<uint64_t>(gait.encoding == Encoding::Discrete ? 1 : 2));
    h.add(gait.controlPeriod_s);
    h.add(static_cast<uint64_t>(p));
    for (int t = 0; t < p; ++t) {
        if (gait.encoding == Encoding::Discrete) {
            for (int leg = 0; leg < robot::kLegs; ++leg)
                h.add(static_cast<uint64_t>(gait.stateAt(leg, t)));
        } else {
            for (int j = 0; j < robot::kJoints; ++j)
                h.add(gait.refAt_deg(j, t));
        }
    }
    return hex(h.fnv) + hex(h.mix);
}

} // namespace gs::gait
