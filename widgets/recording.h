#pragma once
// The studio's playback recordings are the engine's (core/render/robot_recording.h), shared
// with gaitstudio-cli render; these names keep the widgets' spelling.
#include "render/robot_recording.h"

namespace gs::widgets {

using render::captureFrame;
using render::kSupportHeight_m;
using render::PlaybackFrame;
using render::recordGait;
using render::Recording;
using render::RecordingPtr;

} // namespace gs::widgets
