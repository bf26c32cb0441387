#pragma once
// Renders an animation headlessly and times it: each frame is drawn and finished (glFinish),
// none is read back, so the figure is the renderer's own frame rate.
#include "render/headless.h"

#include <string>
#include <vector>

namespace gs::render {

struct FrameBenchResult {
    int frames = 0;
    int width = 0, height = 0;
    double seconds = 0.0;
    double fps = 0.0;
    std::string backend;
    std::string glRenderer; ///< GL_VERSION (GL_RENDERER)
};

/// Draws `frames` frames cycling through `scenes` after two warm-up frames. False with *error
/// set if the context or renderer cannot be made or a frame fails.
bool benchmarkAnimation(const std::vector<Scene>& scenes, int width_px, int height_px,
                        Backend backend, int frames, FrameBenchResult* result, std::string* error);

} // namespace gs::render
