#include "render/gl_functions.h"

namespace gs::render {

bool GlFunctions::load(const GetProcAddress& getProcAddress, std::string* error) {
    std::string missing;
    if (!getProcAddress) {
        missing = "(no proc-address callback)";
    } else {
#define GS_GL_RESOLVE(type, name)                                                                  \
    name = reinterpret_cast<type>(getProcAddress("gl" #name));                                     \
    if (name == nullptr)                                                                           \
        missing += (missing.empty() ? "gl" : ", gl") + std::string(#name);
        GS_GL_FUNCTIONS(GS_GL_RESOLVE)
#undef GS_GL_RESOLVE
    }
    if (missing.empty())
        return true;
    if (error)
        *error = "GL functions not resolved: " + missing;
    return false;
}

const char* glErrorName(GLenum code) {
    switch (code) {
    case GL_NO_ERROR:
        return "GL_NO_ERROR";
    case GL_INVALID_ENUM:
        return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
        return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
        return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
        return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY:
        return "GL_OUT_OF_MEMORY";
    default:
        return "unknown GL error";
    }
}

} // namespace gs::render
