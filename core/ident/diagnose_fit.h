#pragma once
// The fitting machinery of a diagnosis (diagnose*.cpp): the error measure a candidate is fitted
// and judged in, a short fit (start grid + Levenberg-Marquardt with Broyden updates), the
// experiment lists and the cross-validation. What each effect needs (its setups, channels,
// start grid) comes from the effect library (sim/effects/registry.h). Internal to gs_ident.
#include "ident/objective.h"
#include "ident/profile_check.h"
#include "ident/residual_stats.h"
#include "sim/effects/registry.h"

#include <memory>
#include <string>
#include <vector>

namespace gs::ident::diagnosis {

using ExperimentList = std::vector<const Experiment*>;

/// How a candidate's (or the base model's) error is measured.
struct Measure {
    ErrorMeasure kind = ErrorMeasure::Scored;
    NoiseLevels noise;
};

struct Fit {
    sim::SimModel model;
    double error = 0;
    std::vector<double> residuals; // at the fitted point, in the fit's measure
    /// searchParameters only: whether the data pin each parameter down (profile_check.h)
    std::vector<ParameterProfile> profile;
};

/// Start points of a fit: values of its first parameters (the rest stay where they are).
using Grid = std::vector<std::vector<double>>;

/// One start point per value of the first parameter.
Grid grid1(const std::vector<double>& values);

/// Paper eq. 7 summed over `list` (weighted: eq. 8).
double sumError(const sim::SimModel& m, const Dataset& data, const ExperimentList& list,
                int threads, bool weighted);

std::unique_ptr<Objective> objectiveFor(const sim::SimModel& m, const Dataset& data,
                                        const std::vector<std::string>& names,
                                        const ExperimentList& list, int threads,
                                        const Measure& measure);

/// The held-out error in a measure: eq. 7 unweighted (the verification gaits have weight 0)
/// or the all-channel one.
double heldoutError(const sim::SimModel& m, const Dataset& data, const ExperimentList& held,
                    int threads, const Measure& measure);

/// Fits `names` on `list` from `start`: an optional coarse grid over the first parameters,
/// then Levenberg-Marquardt (Ceres) with Broyden's Jacobian updates: a diagnosis screens nine
/// candidates and needs each one's fit quickly, not its covariance.
Fit fitParameters(const sim::SimModel& start, const Dataset& data,
                  const std::vector<std::string>& names, const ExperimentList& list, int threads,
                  int iterations, const Grid& grid, const Measure& measure = {});

/// A fit on a rough error (floor experiments): the grid, then a compass search of at most
/// `maxEvaluations` errors (optimizers.h), for parameters Levenberg-Marquardt's probes cannot
/// see through; then each parameter's profile (at most 6 more errors per parameter).
Fit searchParameters(const sim::SimModel& start, const Dataset& data,
                     const std::vector<std::string>& names, const ExperimentList& list, int threads,
                     int maxEvaluations, const Grid& grid, const Measure& measure);

/// The effect of that name (throws InputError naming the candidate if unknown).
const sim::Effect& effectOf(const std::string& name);

/// The start grid of an effect's parameters in a measure.
Grid gridFor(const std::string& effect, ErrorMeasure measure);

/// The experiment lists of a data set the diagnosis works with.
struct Lists {
    ExperimentList fit, held, stand, floor, foldA, foldB;
};
Lists listsOf(const Dataset& data);
/// The fit experiments of the setups that see an effect.
const ExperimentList& listFor(const Lists& l, sim::Setups setups);

/// Cross-validation of a servo fit between the two sides' stand experiments.
double crossValidate(const sim::SimModel& m, const std::vector<std::string>& names,
                     const Dataset& data, const Lists& l, int threads, int refineIterations);

/// Sum over `list` of one channel's mean square residual.
double channelError(const sim::SimModel& m, const Dataset& data, const ExperimentList& list,
                    int threads, const std::string& channel);

std::vector<std::string> ids(const ExperimentList& list);
/// "42 %"
std::string percent(double share);

/// The base model's trunk mass on the floor: a start grid in the all-channel measure, whose
/// error surface over the mass is too rough for a local fit from one start.
Grid trunkMassGrid(ErrorMeasure measure);

} // namespace gs::ident::diagnosis
