// StagePage and SettingsPage: what to evolve and how long.
#include "evo/stages.h"
#include "sim/engine.h"
#include "widgets/evolution/cross_engine_text.h"
#include "widgets/evolution/experiment_wizard.h"
#include "widgets/evolution/wizard_pages.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QSpinBox>
#include <QThread>
#include <QVBoxLayout>

namespace gs::widgets {

namespace {
QString rulesSentence(const gait::GaitRules& r) {
    QStringList parts;
    if (r.periodic)
        parts << QObject::tr("periodic: the gait repeats its first L steps");
    if (r.contralateral)
        parts << QObject::tr("contralateral: legs 4-6 are legs 1-3 half a cycle later");
    if (r.ipsilateral)
        parts << QObject::tr("ipsilateral: neighbouring legs on a side alternate");
    return parts.isEmpty() ? QObject::tr("no rule: every leg and step is a gene")
                           : parts.join("; ");
}
} // namespace

StagePage::StagePage(ExperimentWizard* wizard) : QWizardPage(wizard), wizard_(wizard) {
    setTitle(tr("Stage"));
    setSubTitle(tr("The paper's learning stages add insect rules one by one (section 4.3)."));
    list_ = new QListWidget(this);
    list_->setObjectName("stageList");
    for (const evo::StagePreset& p : evo::stagePresets())
        list_->addItem(tr("Stage %1 \u2014 %2")
                           .arg(QString::fromStdString(p.name), QString::fromStdString(p.title)));
    description_ = new QLabel(this);
    description_->setWordWrap(true);
    paper_ = new QLabel(this);
    paper_->setWordWrap(true);
    paper_->setObjectName("paperResult");
    auto* side = new QVBoxLayout;
    side->addWidget(description_);
    side->addWidget(paper_);
    side->addStretch(1);
    auto* layout = new QHBoxLayout(this);
    layout->addWidget(list_, 1);
    layout->addLayout(side, 1);
    connect(list_, &QListWidget::currentRowChanged, this, &StagePage::showStage);
}

void StagePage::initializePage() {
    const auto& presets = evo::stagePresets();
    for (int i = 0; i < int(presets.size()); ++i)
        if (presets[i].name == wizard_->plan().stage)
            list_->setCurrentRow(i);
    if (list_->currentRow() < 0)
        list_->setCurrentRow(0);
}

void StagePage::showStage(int row) {
    if (row < 0)
        return;
    const evo::StagePreset& p = evo::stagePresets()[row];
    description_->setText(QStringLiteral("<b>%1</b><p>%2</p><p><i>%3</i> \u00b7 %4</p>")
                              .arg(QString::fromStdString(p.title).toHtmlEscaped(),
                                   QString::fromStdString(p.description).toHtmlEscaped(),
                                   gait::encodingName(p.encoding), rulesSentence(p.rules)));
    paper_->setText(p.paperSpeed_mps
                        ? tr("Paper's result: %1 m/s").arg(*p.paperSpeed_mps, 0, 'f', 3)
                        : tr("Paper's result: no feasible gait reported"));
}

bool StagePage::validatePage() {
    const int row = list_->currentRow();
    if (row < 0)
        return false;
    wizard_->plan().stage = evo::stagePresets()[row].name;
    return true;
}

SettingsPage::SettingsPage(ExperimentWizard* wizard) : QWizardPage(wizard), wizard_(wizard) {
    setTitle(tr("Settings"));
    setSubTitle(tr("Population, evaluation time and how many runs (one per seed)."));
    auto spin = [this](int lo, int hi, const QString& name, const QString& tip) {
        auto* s = new QSpinBox(this);
        s->setRange(lo, hi);
        s->setObjectName(name);
        s->setToolTip(tip);
        return s;
    };
    mp_ = spin(4, 2000, "maxPopulation", tr("Mp: the population settles near 0.77 Mp"));
    evaluations_ = spin(4, 1000000, "evaluations", tr("Fitness evaluations per run"));
    seed_ = spin(1, 1000000, "firstSeed", tr("Seed of the first run"));
    runs_ = spin(1, 50, "runs", tr("Runs, one per seed, for the mean over seeds"));
    threads_ = spin(1, 64, "threads", tr("Simulation threads per run"));
    ts_ = new QDoubleSpinBox(this);
    ts_->setObjectName("cycleTime");
    ts_->setRange(0.2, 10.0);
    ts_->setSingleStep(0.1);
    ts_->setDecimals(1);
    ts_->setSuffix(" s");
    ts_->setToolTip(tr("Ts: simulated time of each evaluation (n = Ts / Tp steps)"));
    useSeedGaits_ = new QCheckBox(this);
    mujoco_ = new QCheckBox(tr("Evolve on MuJoCo, confirm on ODE"), this);
    mujoco_->setObjectName("mujocoConfirmOde");
    if (sim::engineAvailable(sim::Engine::Mujoco)) {
        mujoco_->setToolTip(tr("The runs evolve on the MuJoCo engine (several times faster); "
                               "each run's best gait is walked again on ODE, the paper's "
                               "engine, and flagged when the speeds differ by more than 15 %"));
    } else {
        mujoco_->setEnabled(false);
        mujoco_->setToolTip(tr("This build has no MuJoCo engine (install libmujoco-dev and "
                               "rebuild)"));
    }
    model_ = new QLabel(this);
    estimate_ = new QLabel(this);
    estimate_->setWordWrap(true);
    auto* form = new QFormLayout(this);
    form->addRow(tr("Max. population Mp"), mp_);
    form->addRow(tr("Cycle time Ts"), ts_);
    form->addRow(tr("Evaluations per run"), evaluations_);
    form->addRow(tr("First seed"), seed_);
    form->addRow(tr("Runs"), runs_);
    form->addRow(tr("Threads"), threads_);
    form->addRow(tr("Model"), model_);
    form->addRow(tr("Seed gaits"), useSeedGaits_);
    form->addRow(tr("Engine"), mujoco_);
    form->addRow(QString(), estimate_);
    auto updateEstimate = [this] {
        // s per simulated second; a MuJoCo evaluation costs about a sixth (README, bench)
        const double perSecond = mujoco_->isChecked() ? 0.01 : 0.06;
        const double seconds = evaluations_->value() * runs_->value() * ts_->value() * perSecond /
                               std::max(1, threads_->value());
        estimate_->setText(tr("About %1 min of simulation on this machine.")
                               .arg(std::max(0.1, seconds / 60.0), 0, 'f', 1));
    };
    for (QSpinBox* s : {evaluations_, runs_, threads_})
        connect(s, &QSpinBox::valueChanged, this, updateEstimate);
    connect(ts_, &QDoubleSpinBox::valueChanged, this, updateEstimate);
    connect(mujoco_, &QCheckBox::toggled, this, updateEstimate);
}

void SettingsPage::initializePage() {
    const ExperimentPlan& p = wizard_->plan();
    mp_->setValue(p.maxPopulation);
    ts_->setValue(p.cycleTime_s);
    evaluations_->setValue(int(p.maxEvaluations));
    seed_->setValue(int(p.firstSeed));
    runs_->setValue(p.runs);
    threads_->setMaximum(std::max(1, QThread::idealThreadCount()));
    threads_->setValue(std::clamp(p.threads, 1, threads_->maximum()));
    model_->setText(tr("%1 (%2, %3 engine)")
                        .arg(QString::fromStdString(p.model.name),
                             QString::fromStdString(p.model.robot.name),
                             engineDisplayName(p.model.engine)));
    mujoco_->setChecked(p.evolveOnMujoco && mujoco_->isEnabled());
    useSeedGaits_->setText(
        p.seedGaits.empty()
            ? tr("none")
            : tr("start from \"%1\"").arg(QString::fromStdString(p.seedGaits.front().name)));
    useSeedGaits_->setChecked(!p.seedGaits.empty());
    useSeedGaits_->setEnabled(!p.seedGaits.empty());
}

bool SettingsPage::validatePage() {
    ExperimentPlan& p = wizard_->plan();
    p.maxPopulation = mp_->value();
    p.cycleTime_s = ts_->value();
    p.maxEvaluations = evaluations_->value();
    p.firstSeed = uint64_t(seed_->value());
    p.runs = runs_->value();
    p.threads = threads_->value();
    p.evolveOnMujoco = mujoco_->isChecked();
    if (!useSeedGaits_->isChecked())
        p.seedGaits.clear();
    return true;
}

} // namespace gs::widgets
