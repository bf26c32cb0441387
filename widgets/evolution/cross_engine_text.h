#pragma once
// How the studio words a run's cross-engine check (evaluation/cross_engine.h): the best gait's
// speed on the engine it evolved on, re-simulated on the other, their ratio, and the flag when
// they are more than 15 % apart. Wording only: the check itself runs in EvolutionRunner.
#include "widgets/evolution/evolution_runner.h"

#include <QString>

namespace gs::widgets {

QString engineDisplayName(sim::Engine engine); // "ODE", "MuJoCo"

/// other / own speed as "1.05", or "—" when the own speed is below 1 mm/s or not done.
QString crossEngineRatio(const RunOutcome& o);

/// "stage 6, seed 1: 0.084 m/s on ODE, 0.088 m/s re-simulated on MuJoCo (ratio 1.05)";
/// "…: 0.084 m/s on ODE; MuJoCo: other engine not available" in a build without it.
QString crossEngineSpeeds(const RunOutcome& o);

/// The flag ("" when not flagged): how far apart and what it means, e.g. "on MuJoCo it walks
/// 23.0 % faster than on ODE (more than 15 %): the gait may live on an engine artefact".
QString crossEngineFlag(const RunOutcome& o);

/// The results table's cell: "ok (+4.8 %)", "+22 %: engine artefact?", or why not done.
QString crossEngineCell(const RunOutcome& o);

} // namespace gs::widgets
