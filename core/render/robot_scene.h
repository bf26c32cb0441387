#pragma once
// Turns a recorded frame into the renderer's Scene: boxes coloured per leg, planar shadows,
// contact markers, the support polygon with the projected centre of mass, foot trails and an
// optional translucent ghost (e.g. the measured robot beside the simulated one).
#include "render/robot_recording.h"
#include "render/scene.h"
#include "robot/convex_hull.h"

namespace gs::render {

struct SceneOptions {
    bool shadows = true;
    bool contacts = true;
    bool supportPolygon = true;
    bool centreOfMass = true;
    bool trails = true;
    double trail_s = 1.2; // how far back the foot trails reach
};

/// The colour of a leg (0..5) used everywhere in the studio: 3D view, gait diagram, charts.
Rgba legColour(int leg);

using robot::convexHull;

/// The scene of frame `index` of `rec` seen through `camera`. `ghost` (optional) is drawn
/// translucent at the same time.
Scene buildScene(const Recording& rec, int index, const SceneOptions& options, const Camera& camera,
                 const Recording* ghost = nullptr);

} // namespace gs::render
