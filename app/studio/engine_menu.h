#pragma once
// The studio's engine selector: Evolution → Physics engine → ODE / MuJoCo sets the project
// model's engine (sim/engine.h), which the gait editor's live simulation, evolution and the
// reality-gap workbench then use. MuJoCo is disabled (with the reason) when not built.
#include <QMenu>

namespace gs::studio {

class ProjectDocument;

QMenu* makeEngineMenu(ProjectDocument* document, QWidget* parent);

} // namespace gs::studio
