#include "evaluation/cross_engine.h"
#include "common/error.h"
#include "evaluation/gait_evaluator.h"
#include "sim/engine.h"

#include <cmath>
#include <sstream>

namespace gs::evaluation {

CrossEngineCheck crossEngineCheck(const sim::SimModel& model, const gait::Gait& gait,
                                  double duration_s, double ownSpeed_mps, double tolerance) {
    CrossEngineCheck c;
    c.engine = otherEngine(model.engine);
    if (!sim::engineAvailable(c.engine)) {
        c.note = "not done: this build has no " + sim::engineName(c.engine) + " engine";
        return c;
    }
    sim::SimModel other = model;
    other.engine = c.engine;
    try {
        GaitEvaluator evaluator(other);
        c.speed_mps = evaluator.evaluate(gait, duration_s).speed_mps;
    } catch (const InputError& e) {
        c.note = std::string("not done: ") + e.what();
        return c;
    }
    c.done = true;
    const double scale = std::max(std::abs(ownSpeed_mps), 1e-3); // a standing gait: 1 mm/s
    c.difference = (c.speed_mps - ownSpeed_mps) / scale;
    c.flagged = !(std::abs(c.difference) <= tolerance);
    std::ostringstream s;
    s.precision(3);
    s << "on " << sim::engineName(c.engine) << " " << c.speed_mps << " m/s ("
      << (c.difference >= 0 ? "+" : "") << 100 * c.difference << " %)";
    if (c.flagged)
        s << ": more than " << 100 * tolerance
          << " % apart, the gait may live on an engine artefact";
    c.note = s.str();
    return c;
}

} // namespace gs::evaluation
