#include "ident/diagnose_explain.h"
#include "ident/diagnose_fit.h"
#include "sim/parameters.h"

#include <cmath>
#include <sstream>

namespace gs::ident::diagnosis {

namespace {

std::string describeFit(const CandidateResult& c) {
    std::ostringstream s;
    s.precision(3);
    const sim::EffectInfo* info = sim::findEffect(c.effect);
    bool first = true;
    for (const auto& p : info->parameters) {
        auto it = c.values.find(p);
        if (it == c.values.end())
            continue;
        s << (first ? "" : ", ") << p.substr(p.find('.') + 1) << " = " << it->second << " "
          << sim::parameterInfo(p).unit;
        first = false;
    }
    if (!c.joint.empty())
        s << " on " << c.joint;
    return s.str();
}

/// "the measured angle of leg4_coxa reads 4.9 deg off the model's ..." for a sensor offset:
/// the mean residual of that joint's angle in each experiment that measures it.
std::string offsetEvidence(const std::string& joint, const ComparisonResult& base,
                           const Dataset& data) {
    const auto index = sim::parseJointName(joint);
    if (!index)
        return {};
    const std::string column = angleColumnName(*index);
    double lo = 1e9, hi = -1e9;
    int experiments = 0;
    for (size_t i = 0; i < base.replays.size() && i < data.experiments.size(); ++i) {
        double sum = 0;
        int n = 0;
        for (double v : residualSeries(data.experiments[i], base.replays[i], column))
            if (std::isfinite(v)) {
                sum += v;
                ++n;
            }
        if (n == 0)
            continue;
        lo = std::min(lo, sum / n);
        hi = std::max(hi, sum / n);
        ++experiments;
    }
    if (experiments == 0)
        return {};
    std::ostringstream s;
    s.precision(2);
    s << std::fixed << "the measured angle of " << joint << " (" << column
      << ") reads off the model's by a mean of " << lo << " to " << hi << " deg in each of the "
      << experiments << " experiments that measure it, at rest as in motion; ";
    return s.str();
}

} // namespace

std::string verdictExplanation(const DiagnoseResult& out, const ComparisonResult& baseCompare,
                               const Dataset& data) {
    std::ostringstream ex;
    ex.precision(3);
    if (out.verdict == "none") {
        ex << "No candidate effect improves the held-out error significantly";
        if (!out.ranking.empty())
            ex << " (best: " << out.ranking[0].effect << ", score " << out.ranking[0].score << ")";
        int adequate = 0;
        for (const auto& t : baseCompare.residualTests)
            adequate += t.adequate();
        ex << "; " << adequate << " of " << baseCompare.residualTests.size()
           << " residual channels pass the whiteness and cross-correlation tests.";
        return ex.str();
    }
    const CandidateResult& best = out.ranking[0];
    int reversing = 0, saturated = 0;
    for (const auto& w : out.evidence) {
        reversing += !w.reversing.empty();
        saturated += !w.saturated.empty();
    }
    const double shareHeld =
        best.heldoutBefore > 0 ? 1 - best.heldoutAfter / best.heldoutBefore : 0;
    const double shareFit = best.errorBefore > 0 ? 1 - best.errorAfter / best.errorBefore : 0;
    const sim::Evidence evidence = effectOf(best.effect).description().diagnosis.evidence;
    const std::string offset =
        evidence == sim::Evidence::OwnAngle ? offsetEvidence(best.joint, baseCompare, data) : "";
    if (!offset.empty())
        ex << offset;
    else if (evidence == sim::Evidence::Reversals && reversing > 0)
        ex << reversing << " of the " << out.evidence.size()
           << " worst windows fall where a joint reverses its velocity; ";
    else if (saturated > 0 && evidence == sim::Evidence::Saturation)
        ex << saturated << " of the worst windows have a joint at its torque limit; ";
    else if (!out.evidence.empty())
        ex << "the error concentrates in " << out.evidence[0].activity << "; ";
    ex << sim::findEffect(best.effect)->meaning << " (" << describeFit(best) << ") removes "
       << percent(shareFit) << " of the fit error and " << percent(shareHeld)
       << " of the held-out error";
    if (!best.note.empty())
        ex << "; " << best.note;
    ex << ".";
    return ex.str();
}

} // namespace gs::ident::diagnosis
