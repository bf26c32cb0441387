#include "widgets/evolution/experiment_wizard.h"

#include "evo/stage_run.h"
#include "evo/stages.h"
#include "gait/phenotype_key.h"
#include "widgets/evolution/wizard_pages.h"

#include <set>

namespace gs::widgets {

ExperimentWizard::ExperimentWizard(EvolutionRunner* runner, ExperimentPlan plan, QWidget* parent)
    : QWizard(parent), runner_(runner), plan_(std::move(plan)) {
    setWindowTitle(tr("New evolution experiment"));
    setWizardStyle(QWizard::ModernStyle);
    setOption(QWizard::NoBackButtonOnLastPage, true);
    setOption(QWizard::HaveCustomButton1, true);
    setPage(StagePageId, new StagePage(this));
    setPage(SettingsPageId, new SettingsPage(this));
    setPage(RunPageId, new RunPage(this));
    setPage(ResultsPageId, new ResultsPage(this));
    setStartId(StagePageId);
    resize(860, 640);
}

void ExperimentWizard::reject() {
    if (runner_->isRunning())
        runner_->cancel();
    QWizard::reject();
}

void ExperimentWizard::accept() {
    if (picked_ && *picked_ < int(outcomes().size()))
        emit gaitPicked(outcomes()[*picked_]);
    QWizard::accept();
}

void ExperimentWizard::setStageBest(const std::string& stage, const RunOutcome& best) {
    RunOutcome kept = best;
    kept.result.finalPopulation.clear(); // the line needs the speeds, not the population
    kept.result.history.clear();
    for (auto& [s, o] : stageBests_)
        if (s == stage) {
            o = std::move(kept);
            return;
        }
    stageBests_.emplace_back(stage, std::move(kept));
}

void ExperimentWizard::continueWithNextStage() {
    plan_.seedGaits.clear();
    if (picked_ && *picked_ < int(outcomes().size())) {
        plan_.seedGaits = {outcomes()[*picked_].result.best};
        emit gaitPicked(outcomes()[*picked_]);
    }
    if (plan_.coach) { // every run's best gaits, the picked one first
        std::set<std::string> seen;
        for (const gait::Gait& g : plan_.seedGaits)
            seen.insert(gait::phenotypeKey(g));
        for (const RunOutcome& o : outcomes())
            if (o.error.isEmpty())
                for (gait::Gait& g : evo::coachPick(o.result))
                    if (seen.insert(gait::phenotypeKey(g)).second)
                        plan_.seedGaits.push_back(std::move(g));
    }
    const auto& presets = evo::stagePresets();
    for (size_t i = 0; i + 1 < presets.size(); ++i)
        if (presets[i].name == plan_.stage) {
            plan_.stage = presets[i + 1].name;
            break;
        }
    picked_.reset();
    restart();
}

} // namespace gs::widgets
