#include "evo/cache.h"
#include "gait/phenotype_key.h"

#include <algorithm>

namespace gs::evo {

std::string EvaluationCache::cacheKey(const gait::Gait& phenotype) const {
    return modelKey_ + "/" + gait::phenotypeKey(phenotype);
}

std::optional<FitnessResult> EvaluationCache::find(const std::string& phenotypeKey) const {
    auto it = entries_.find(phenotypeKey);
    if (it == entries_.end())
        return std::nullopt;
    return it->second;
}

void EvaluationCache::insert(const std::string& phenotypeKey, const FitnessResult& result) {
    entries_.insert_or_assign(phenotypeKey, result);
}

std::vector<std::pair<std::string, FitnessResult>> EvaluationCache::sortedEntries() const {
    std::vector<std::pair<std::string, FitnessResult>> out(entries_.begin(), entries_.end());
    std::sort(out.begin(), out.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    return out;
}

} // namespace gs::evo
