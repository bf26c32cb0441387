#include "render/robot_recording.h"

#include <algorithm>
#include <cmath>

namespace gs::render {

namespace {

double partMass_kg(const sim::BaseParameters& base, const sim::BodyBox& box) {
    if (box.leg < 0)
        return box.part == 3 ? 0.0 : base.trunkMass_kg;
    switch (box.part) {
    case 0:
        return base.coxaMass_kg;
    case 1:
        return base.femurMass_kg;
    default:
        return base.tibiaMass_kg;
    }
}

} // namespace

PlaybackFrame captureFrame(const sim::Simulator& sim) {
    PlaybackFrame frame;
    frame.t_s = sim.time_s();
    frame.boxes = sim.boxes();
    const sim::SimModel& model = sim.model();
    double mass = 0;
    Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
    for (const sim::BodyBox& box : frame.boxes) {
        double m = partMass_kg(model.base, box);
        if (box.leg < 0 && box.part == 3)
            m = box.mass_kg;
        weighted += m * box.position_m;
        mass += m;
        if (box.leg >= 0 && box.part == 2) {
            // The tibia box spans the link along its local x axis; the tip is its +x end.
            const Eigen::Vector3d tip =
                box.position_m + box.orientation * Eigen::Vector3d(0.5 * box.size_m.x(), 0, 0);
            frame.foot_m[box.leg] = tip;
        }
    }
    if (mass > 0)
        frame.centreOfMass_m = weighted / mass;
    const sim::SensorFrame& sensors = sim.sensors();
    for (int leg = 0; leg < robot::kLegs; ++leg)
        frame.support[leg] = sensors.footContact[leg] || frame.foot_m[leg].z() < kSupportHeight_m;
    return frame;
}

Recording recordGait(evaluation::GaitEvaluator& evaluator, const gait::Gait& gait,
                     double duration_s, double framePeriod_s, const ProgressCallback& progress) {
    Recording rec;
    rec.period_s = framePeriod_s;
    sim::Simulator& sim = evaluator.simulator();
    if (duration_s <= 0) { // the settled pose alone (runSchedule refuses a zero duration)
        sim.reset();
        rec.frames.push_back(captureFrame(sim));
        return rec;
    }
    sim::RunOptions options = evaluation::runOptionsFor(gait, duration_s, framePeriod_s);
    const int64_t frames = std::max(1L, std::lround(duration_s / framePeriod_s));
    options.progress = [&](const Progress& run) {
        rec.frames.push_back(captureFrame(sim));
        Progress p;
        p.stage = "recording";
        p.done = static_cast<int64_t>(rec.frames.size());
        p.total = frames;
        p.fraction = run.fraction;
        return reportProgress(progress, p);
    };
    rec.run = sim::runSchedule(sim, evaluation::scheduleFor(gait, evaluator.legStates()), options);
    rec.run.trace.clear(); // the frames carry what playback needs
    if (rec.frames.empty())
        rec.frames.push_back(captureFrame(sim));
    return rec;
}

} // namespace gs::render
