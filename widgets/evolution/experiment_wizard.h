#pragma once
// The experiment wizard: pick a stage (each rule explained, with the paper's result), set Mp,
// Ts, evaluations, seeds and runs against the project's model; the pages build an
// ExperimentPlan that the injected EvolutionRunner carries out (the wizard runs nothing
// itself) while a FitnessChart grows; at the end the best gait of every run with its diagram
// and speed, re-simulated on the other engine (the cross-engine check), and the coach picks
// one, which can seed the next stage. "Evolve on MuJoCo, confirm on ODE" (settings page)
// evolves on MuJoCo; the results then show each stage's MuJoCo and ODE speeds and the flag.
#include "widgets/evolution/evolution_runner.h"
#include "widgets/evolution/experiment_plan.h"

#include <QWizard>

#include <optional>

namespace gs::widgets {

class ExperimentWizard : public QWizard {
    Q_OBJECT
public:
    enum PageId { StagePageId, SettingsPageId, RunPageId, ResultsPageId };

    /// `runner` is not owned; `plan` gives the model, seed gaits and defaults.
    ExperimentWizard(EvolutionRunner* runner, ExperimentPlan plan, QWidget* parent = nullptr);

    ExperimentPlan& plan() { return plan_; }
    EvolutionRunner* runner() const { return runner_; }
    /// The outcomes of the finished runs (also when cancelled).
    const std::vector<RunOutcome>& outcomes() const { return runner_->outcomes(); }
    /// The run whose best gait the coach picked (results page), if any.
    std::optional<int> pickedRun() const { return picked_; }
    void setPickedRun(std::optional<int> run) { picked_ = run; }
    /// The best run of each stage shown on the results page so far, in order.
    const std::vector<std::pair<std::string, RunOutcome>>& stageBests() const {
        return stageBests_;
    }
    void setStageBest(const std::string& stage, const RunOutcome& best);
    /// Starts again at the stage page with the next stage chosen, seeded with the picked gait
    /// and, with plan().coach (the default), the best gaits of every run of this stage.
    void continueWithNextStage();

    void reject() override; ///< cancels a running plan first
    void accept() override; ///< emits gaitPicked for the picked run

signals:
    /// The coach picked a run's best gait (on Finish or when continuing with the next stage).
    void gaitPicked(const gs::widgets::RunOutcome& outcome);

private:
    EvolutionRunner* runner_;
    ExperimentPlan plan_;
    std::optional<int> picked_;
    std::vector<std::pair<std::string, RunOutcome>> stageBests_;
};

} // namespace gs::widgets
