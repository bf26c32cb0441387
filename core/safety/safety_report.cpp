#include "safety/safety_report.h"

#include "gait/validation.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iterator>
#include <sstream>

namespace gs::safety {

const char* severityName(Severity severity) {
    switch (severity) {
    case Severity::Info:
        return "info";
    case Severity::Warning:
        return "warning";
    default:
        return "error";
    }
}

bool SafetyReport::passes() const {
    return !cancelled && errors().empty();
}

namespace {

std::vector<Finding> withSeverity(const std::vector<Finding>& all, Severity severity) {
    std::vector<Finding> out;
    std::copy_if(all.begin(), all.end(), std::back_inserter(out),
                 [severity](const Finding& f) { return f.severity == severity; });
    return out;
}

Json numberOrNull(double v) {
    return std::isfinite(v) ? Json(v) : Json(nullptr);
}

} // namespace

std::vector<Finding> SafetyReport::errors() const {
    return withSeverity(findings, Severity::Error);
}

std::vector<Finding> SafetyReport::warnings() const {
    return withSeverity(findings, Severity::Warning);
}

Json findingToJson(const Finding& f) {
    Json out = {{"severity", severityName(f.severity)},
                {"check", f.check},
                {"leg", f.leg >= 0 ? Json(f.leg + 1) : Json(nullptr)},
                {"joint", f.joint >= 0 ? Json(gait::jointLabel(f.joint)) : Json(nullptr)},
                {"joint_index", f.joint >= 0 ? Json(f.joint) : Json(nullptr)},
                {"step", f.step >= 0 ? Json(f.step) : Json(nullptr)},
                {"time_s", numberOrNull(f.time_s)},
                {"value", numberOrNull(f.value)},
                {"limit", numberOrNull(f.limit)},
                {"unit", f.unit},
                {"message", f.message}};
    return out;
}

Json reportToJson(const SafetyReport& r) {
    Json findings = Json::array();
    for (const Finding& f : r.findings)
        findings.push_back(findingToJson(f));
    return {{"gait", r.gaitName},
            {"model", r.modelName},
            {"passes", r.passes()},
            {"duration_s", r.duration_s},
            {"control_steps", r.controlSteps},
            {"errors", r.errors().size()},
            {"warnings", r.warnings().size()},
            {"min_stability_margin_m", numberOrNull(r.minStabilityMargin_m)},
            {"max_joint_speed_deg_s", r.maxJointSpeed_deg_s},
            {"max_torque_nm", r.maxTorque_nm},
            {"cancelled", r.cancelled},
            {"findings", findings}};
}

std::string findingLine(const Finding& f) {
    std::ostringstream s;
    std::string severity = severityName(f.severity);
    std::transform(severity.begin(), severity.end(), severity.begin(), ::toupper);
    s << severity << " " << f.check;
    if (f.joint >= 0)
        s << " " << gait::jointLabel(f.joint);
    else if (f.leg >= 0)
        s << " leg " << f.leg + 1;
    if (f.step >= 0)
        s << ", step " << f.step;
    s << ": " << f.message;
    return s.str();
}

std::string reportText(const SafetyReport& r) {
    std::ostringstream s;
    const size_t errors = r.errors().size(), warnings = r.warnings().size();
    s << "\"" << r.gaitName << "\" on " << r.modelName << " (" << r.duration_s << " s, "
      << r.controlSteps << " control steps): "
      << (r.cancelled  ? "check cancelled"
          : r.passes() ? "safe"
                       : "NOT safe")
      << ", " << errors << " error(s), " << warnings << " warning(s)\n";
    s.setf(std::ios::fixed);
    s.precision(1);
    s << "  stability margin at least " << r.minStabilityMargin_m * 1000 << " mm, joints up to "
      << r.maxJointSpeed_deg_s << " deg/s, torque up to ";
    s.precision(2);
    s << r.maxTorque_nm << " N m\n";
    std::vector<Finding> ordered = r.findings;
    std::stable_sort(ordered.begin(), ordered.end(), [](const Finding& a, const Finding& b) {
        return static_cast<int>(a.severity) > static_cast<int>(b.severity);
    });
    for (const Finding& f : ordered)
        s << "  - " << findingLine(f) << "\n";
    return s.str();
}

} // namespace gs::safety
