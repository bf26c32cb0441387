#pragma once
// The candidates of the bench diagnosis (ident/bench_diagnose.h): each a term the bench model
// may lack, how it is added to a model and which parameters it brings to a fit.
#include "sim/bench_model.h"

#include <set>
#include <string>
#include <vector>

namespace gs::ident::bench {

struct Term {
    std::string name;
    std::string physics;
    const sim::Effect* effect = nullptr; // a bench effect, or null for a servo term
};

/// Every term, in ranking-table order: the motor model, the bench effects (registry order:
/// backlash, then the servo friction effects), latency, goal rate limit, dead band, sensor
/// offset.
const std::vector<Term>& allTerms();
const Term* findTerm(const std::string& name);

/// The terms a model already has (the DC motor, enabled effects, non-zero servo terms).
std::set<std::string> presentTerms(const sim::BenchModel& model);
/// Whether the term can be added beside those (the Stribeck-weighted terms need stribeck,
/// backlash the DC motor).
bool addable(const Term& term, const std::set<std::string>& present);
/// Adds the term at its start values.
void addTerm(const Term& term, sim::BenchModel& model);
/// The parameters of the servo law (refitted with every candidate) and of a term.
std::vector<std::string> servoLawParameters(const sim::BenchModel& model);
std::vector<std::string> termParameters(const Term& term);

} // namespace gs::ident::bench
