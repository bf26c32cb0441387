#pragma once
// A linked GLSL program built through the function table, with its attributes bound by name.
#include "render/gl_functions.h"

#include <string>
#include <utility>
#include <vector>

namespace gs::render {

class GlProgram {
public:
    /// Compiles and links; on failure returns false with the info log in *error.
    bool build(const GlFunctions& gl, const std::string& name, const char* vertexSource,
               const char* fragmentSource,
               const std::vector<std::pair<GLuint, const char*>>& attributes, std::string* error);
    void release(const GlFunctions& gl);

    GLuint id() const { return id_; }
    /// Location of a uniform (-1 if the linker dropped it; glUniform* ignores -1).
    GLint uniform(const GlFunctions& gl, const char* name) const {
        return gl.GetUniformLocation(id_, name);
    }

private:
    GLuint id_ = 0;
};

} // namespace gs::render
