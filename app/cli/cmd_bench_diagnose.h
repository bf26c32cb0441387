#pragma once
// gaitstudio-cli diagnose on a data set of bench experiments (ident/bench_diagnose.h).
#include "ident/dataset.h"

#include <string>

namespace gs::cli {

struct BenchDiagnoseArgs {
    std::string modelPath, out, candidates;
    int threads = 0;
    bool json = false;
    bool loop = false; // off: one step (the ranking), on: until `none`
    int candidateEvaluations = 100, refitEvaluations = 400, refineEvaluations = 300;
    std::string holdOut; // empty: the default split (ident/bench_identify.h)
};

int runDiagnoseBench(const BenchDiagnoseArgs& a, const ident::Dataset& data);

} // namespace gs::cli
