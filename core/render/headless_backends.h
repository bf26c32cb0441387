#pragma once
// The two HeadlessContext implementations (headless_osmesa.cpp, headless_egl.cpp). Internal.
#include "render/headless.h"

namespace gs::render::detail {

std::unique_ptr<HeadlessContext> createOsMesaContext(int width_px, int height_px, Profile profile,
                                                     std::string* error);
std::unique_ptr<HeadlessContext> createEglContext(int width_px, int height_px, Profile profile,
                                                  std::string* error);

} // namespace gs::render::detail
