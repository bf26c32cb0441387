#include "mpi/evo_backend.h"

#include "evo/evo_json.h"
#include "evo/worker_pool.h"
#include "gait/gait_file.h"

#include <memory>
#include <stdexcept>

namespace gs::mpi {

MpiBatchEvaluator::MpiBatchEvaluator(TaskFarm& farm, std::string modelKey)
    : farm_(farm), modelKey_(std::move(modelKey)) {}

std::vector<evo::FitnessResult>
MpiBatchEvaluator::evaluate(const std::vector<gait::Gait>& gaits,
                            std::vector<std::pair<size_t, std::string>>* failures) {
    std::vector<std::string> tasks;
    tasks.reserve(gaits.size());
    for (const gait::Gait& g : gaits)
        tasks.push_back(Json{{"model_key", modelKey_}, {"gait", gait::gaitToJson(g)}}.dump());
    const std::vector<Reply> replies = farm_.run(tasks);
    std::vector<evo::FitnessResult> results(gaits.size());
    for (size_t i = 0; i < replies.size(); ++i) {
        if (replies[i].ok) {
            const Json doc = parseJsonText(replies[i].text, "MPI reply");
            results[i] = evo::fitnessFromJson(JsonReader(doc, "MPI reply"));
            continue;
        }
        results[i] = evo::failedEvaluation(replies[i].text);
        if (failures)
            failures->emplace_back(i, replies[i].text);
    }
    return results;
}

TaskHandler evaluationHandler(std::string modelKey, evo::FitnessFactory factory,
                              gait::JointRanges ranges) {
    auto function = std::make_shared<std::unique_ptr<evo::FitnessFunction>>();
    return [modelKey = std::move(modelKey), factory = std::move(factory), ranges,
            function](const std::string& task) {
        const Json doc = parseJsonText(task, "MPI task");
        const JsonReader reader(doc, "MPI task");
        if (reader.string("model_key") != modelKey)
            throw std::runtime_error("this rank evaluates model " + modelKey + ", not " +
                                     reader.string("model_key") +
                                     " (start every rank with the same arguments)");
        const gait::Gait phenotype = gait::gaitFromJson(doc.at("gait"), "MPI task", ranges);
        if (!*function)
            *function = factory();
        return evo::fitnessToJson((*function)->evaluate(phenotype)).dump();
    };
}

} // namespace gs::mpi
