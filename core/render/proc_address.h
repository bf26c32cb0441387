#pragma once
// The callback through which every GL function is resolved: QOpenGLContext::getProcAddress,
// OSMesaGetProcAddress or eglGetProcAddress. Returns nullptr for an unknown name.
#include <functional>

namespace gs::render {

using GetProcAddress = std::function<void*(const char* name)>;

} // namespace gs::render
