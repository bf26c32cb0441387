#pragma once
// Paints a discrete gait as the paper's diagrams: black circles for support, light grey for
// transfer, the state number inside; a line for each foot's height; slanted hatching behind
// control steps with fewer than three legs in support (Fig. 8); grey behind cells derived by a
// rule; the periodic part bracketed; repeated columns faded; selection and cursor on top.
#include "gait/gait.h"
#include "widgets/gait/gait_diagram_layout.h"

class QPainter;

namespace gs::widgets {

struct GaitDiagramState {
    int selectionFirst = -1; // selected columns, inclusive (-1: none)
    int selectionLast = -1;
    int cursorLeg = 0;
    int cursorColumn = 0;
    bool hasFocus = false;
};

void paintGaitDiagram(QPainter& p, const gait::Gait& gait, const GaitDiagramLayout& layout,
                      const GaitDiagramState& state);

} // namespace gs::widgets
