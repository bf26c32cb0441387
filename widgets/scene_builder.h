#pragma once
// The studio draws the engine's robot scenes (core/render/robot_scene.h), the same scenes
// gaitstudio-cli render writes; these names keep the widgets' spelling.
#include "recording.h"
#include "render/robot_scene.h"

namespace gs::widgets {

using render::buildScene;
using render::convexHull;
using render::legColour;
using render::SceneOptions;

} // namespace gs::widgets
