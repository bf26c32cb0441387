#pragma once
// The explanation of a diagnosis' verdict (diagnose.cpp): the evidence the winning effect names
// (sim::Evidence), its physics sentence, its fitted values and how much of the error it removes.
// Internal to gs_ident.
#include "ident/diagnose.h"

namespace gs::ident::diagnosis {

std::string verdictExplanation(const DiagnoseResult& out, const ComparisonResult& baseCompare,
                               const Dataset& data);

} // namespace gs::ident::diagnosis
