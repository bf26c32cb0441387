#pragma once
// The fitness of a gait is supplied from outside the EA (the simulator-based one lives in
// sim_fitness.*). One FitnessFunction instance per worker thread, made by a FitnessFactory.
//
// Contract: `evaluate` is a pure function of the played phenotype (Gait::referencesAt over the
// steps it simulates) and of the model named by the run's modelKey — never of the gait's name,
// of earlier calls or of the thread. The evaluation cache and the 1..N-thread determinism rely
// on it. A simulation that blows up should come back as an unfit result with a `reason`; an
// exception is caught by the worker pool and turned into such a result plus a warning.
#include "gait/gait.h"

#include <functional>
#include <memory>
#include <string>

namespace gs::evo {

struct FitnessResult {
    double fitness = 0;     // higher is better (paper: F = y(Ts)/Ts for a feasible gait)
    double speed_mps = 0;   // forward speed along +y
    double distance_m = 0;  // forward distance covered
    bool feasible = false;  // kept the support and stability constraints
    bool fell = false;      // the trunk touched the floor / tipped over
    int minSupportLegs = 0; // least number of legs in contact during the run
    double maxTorque_nm = 0;
    std::string reason; // why it is infeasible (empty when feasible)

    bool operator==(const FitnessResult&) const = default;
};

class FitnessFunction {
public:
    virtual ~FitnessFunction() = default;
    virtual FitnessResult evaluate(const gait::Gait& phenotype) = 0;
};

/// Called once per worker thread, on the thread that starts the run.
using FitnessFactory = std::function<std::unique_ptr<FitnessFunction>()>;

} // namespace gs::evo
