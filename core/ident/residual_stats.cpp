#include "ident/residual_stats.h"

#include <algorithm>
#include <cmath>

namespace gs::ident {

double finiteMean(const std::vector<double>& v) {
    double s = 0;
    int n = 0;
    for (double x : v)
        if (std::isfinite(x)) {
            s += x;
            ++n;
        }
    return n ? s / n : 0;
}

double sumSquares(const std::vector<double>& r) {
    double s = 0;
    for (double v : r)
        s += v * v;
    return s;
}

double crossCorrelation(const std::vector<double>& a, const std::vector<double>& b, int lag) {
    const double ma = finiteMean(a), mb = finiteMean(b);
    double sab = 0, saa = 0, sbb = 0;
    const size_t n = std::min(a.size(), b.size());
    for (size_t t = 0; t < n; ++t) {
        if (std::isfinite(a[t]))
            saa += (a[t] - ma) * (a[t] - ma);
        if (std::isfinite(b[t]))
            sbb += (b[t] - mb) * (b[t] - mb);
        if (t + lag < n && std::isfinite(a[t + lag]) && std::isfinite(b[t]))
            sab += (a[t + lag] - ma) * (b[t] - mb);
    }
    if (saa <= 0 || sbb <= 0)
        return 0;
    return sab / std::sqrt(saa * sbb);
}

double lagOneAutocorrelation(const std::vector<double>& r) {
    return r.size() < 3 ? 0 : crossCorrelation(r, r, 1);
}

} // namespace gs::ident
