#pragma once
// A recorded simulation for playback: the robot's boxes, foot tips, contacts and centre of mass
// sampled at a fixed period. Plain values, made on a worker thread, shared read-only with the
// GUI through std::shared_ptr<const Recording>.
#include "evaluation/gait_evaluator.h"
#include "sim/simulator.h"

#include <Eigen/Core>

#include <array>
#include <functional>
#include <memory>
#include <vector>

namespace gs::render {

struct PlaybackFrame {
    double t_s = 0;
    std::vector<sim::BodyBox> boxes;                    // world frame (ODE's)
    std::array<Eigen::Vector3d, robot::kLegs> foot_m{}; // foot tips, world frame
    std::array<bool, robot::kLegs> support{};           // foot on (or within 4 mm of) floor
    Eigen::Vector3d centreOfMass_m = Eigen::Vector3d::Zero();
};

struct Recording {
    std::vector<PlaybackFrame> frames;
    double period_s = 0.02;
    sim::RunResult run; // the run the frames come from (speed, feasibility)

    bool empty() const { return frames.empty(); }
    double duration_s() const { return frames.empty() ? 0.0 : frames.back().t_s; }
};

using RecordingPtr = std::shared_ptr<const Recording>;

/// Height below which a foot counts as supporting in the drawing.
inline constexpr double kSupportHeight_m = 0.004;

/// Walks `gait` for duration_s in the evaluator's simulator and samples a frame every
/// framePeriod_s. `progress` (optional) is called every frame (done/total: frames); false
/// stops early (rec.run.cancelled).
Recording recordGait(evaluation::GaitEvaluator& evaluator, const gait::Gait& gait,
                     double duration_s, double framePeriod_s = 0.02,
                     const ProgressCallback& progress = {});

/// One frame from the simulator's current state (masses from its model).
PlaybackFrame captureFrame(const sim::Simulator& sim);

} // namespace gs::render
