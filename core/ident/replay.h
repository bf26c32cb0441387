#pragma once
// Replays a measured experiment in the model: the same setup (stand or floor), the same
// references held between control steps, sampled at the same times, with every channel the
// data set measures computed the way the format defines it.
#include "ident/dataset.h"
#include "sim/recorder.h"
#include "sim/simulator.h"

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace gs::ident {

/// What the simulated robot was doing at each sample (for explaining where the model fails).
struct ReplayContext {
    std::vector<robot::JointArray> qdot_deg_s;
    std::vector<robot::JointArray> torque_nm;
    std::vector<std::array<bool, robot::kLegs>> footContact;
};

struct ExperimentReplay {
    std::string id;
    std::vector<double> t_s;
    /// Simulated values under the measured columns' names. Channels of legs that were not
    /// simulated (static legs on the stand) are absent.
    std::map<std::string, std::vector<double>> simulated;
    ReplayContext context;
    bool blewUp = false;
    std::vector<std::string> warnings;
};

struct ReplayOptions {
    /// Simulate legs that neither move nor are scored, too (slower; more evidence).
    bool allLegs = false;
};

/// Replays experiments against one model, reusing the settled floor simulator between floor
/// experiments. One session per thread.
class ReplaySession {
public:
    explicit ReplaySession(const sim::SimModel& model, ReplayOptions options = {});
    ~ReplaySession();
    ExperimentReplay replay(const Experiment& experiment);
    const sim::SimModel& model() const { return model_; }

private:
    sim::SimModel model_;
    ReplayOptions options_;
    std::unique_ptr<sim::Simulator> floor_;
};

/// Throws gs::InputError naming the first experiment whose setup the robot model cannot
/// simulate (the `bench` setup has its own model: ident/bench_compare.h). Called by
/// compareModel, identify and diagnose before any replay.
void requireSimulatedSetups(const Dataset& data);

/// The leg (0-5) of a measured column q<L>_<J> or foot<L>_<axis>; -1 for the others.
int legOfChannel(const std::string& name);

/// Legs an experiment moves (non-constant references) or scores.
sim::LegMask legsNeeded(const Experiment& experiment);

/// Converts a simulation sample into the format's measured columns.
void appendChannels(const sim::TraceSample& sample, sim::Setup setup, const sim::LegMask& legs,
                    std::map<std::string, std::vector<double>>& out);

/// Indices of `experiments`, floor ones first: they cost far more than stand ones, so in a
/// parallel replay they go first and spread over the workers.
std::vector<size_t> floorFirstOrder(const std::vector<const Experiment*>& experiments);

/// Replays every experiment in the model on `threads` workers (0: all cores), one session per
/// worker, floor experiments first. `onReplayed(i, replay)` receives experiment i's replay on
/// the worker that made it (so it may score it there) and returns false to stop the replays
/// not yet started; replayAll then returns false. Results go by index: the outcome does not
/// depend on the number of threads.
bool replayAll(const sim::SimModel& model, const std::vector<const Experiment*>& experiments,
               int threads, const ReplayOptions& options,
               const std::function<bool(size_t, ExperimentReplay&&)>& onReplayed);

} // namespace gs::ident
