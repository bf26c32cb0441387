#pragma once
// The evaluation cache: a phenotype already evaluated under a model is never simulated again.
// Key = (modelKey, gait::phenotypeKey(phenotype)): the expanded phenotype, not the genotype, so
// genotypes differing only in inactive or derived genes share one entry. The model key is the
// same for every entry of one cache and is stored once.
#include "evo/fitness.h"

#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace gs::evo {

class EvaluationCache {
public:
    explicit EvaluationCache(std::string modelKey = {}) : modelKey_(std::move(modelKey)) {}

    const std::string& modelKey() const { return modelKey_; }
    /// The full key of a phenotype: "<modelKey>/<phenotype key>".
    std::string cacheKey(const gait::Gait& phenotype) const;

    /// By phenotype key (gait::phenotypeKey).
    std::optional<FitnessResult> find(const std::string& phenotypeKey) const;
    void insert(const std::string& phenotypeKey, const FitnessResult& result);
    size_t size() const { return entries_.size(); }

    /// All entries sorted by key (for checkpoints: a deterministic file).
    std::vector<std::pair<std::string, FitnessResult>> sortedEntries() const;

private:
    std::string modelKey_;
    std::unordered_map<std::string, FitnessResult> entries_;
};

} // namespace gs::evo
