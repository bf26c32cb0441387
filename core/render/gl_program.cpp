#include "render/gl_program.h"

namespace gs::render {

namespace {

GLuint compile(const GlFunctions& gl, GLenum type, const char* source, std::string* log) {
    const GLuint shader = gl.CreateShader(type);
    gl.ShaderSource(shader, 1, &source, nullptr);
    gl.CompileShader(shader);
    GLint ok = GL_FALSE;
    gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok == GL_TRUE)
        return shader;
    char buffer[2048] = {};
    gl.GetShaderInfoLog(shader, sizeof buffer, nullptr, buffer);
    *log = buffer;
    gl.DeleteShader(shader);
    return 0;
}

} // namespace

bool GlProgram::build(const GlFunctions& gl, const std::string& name, const char* vertexSource,
                      const char* fragmentSource,
                      const std::vector<std::pair<GLuint, const char*>>& attributes,
                      std::string* error) {
    release(gl);
    std::string log;
    const GLuint vs = compile(gl, GL_VERTEX_SHADER, vertexSource, &log);
    if (vs == 0) {
        *error = name + " vertex shader: " + log;
        return false;
    }
    const GLuint fs = compile(gl, GL_FRAGMENT_SHADER, fragmentSource, &log);
    if (fs == 0) {
        gl.DeleteShader(vs);
        *error = name + " fragment shader: " + log;
        return false;
    }
    const GLuint program = gl.CreateProgram();
    gl.AttachShader(program, vs);
    gl.AttachShader(program, fs);
    for (const auto& [location, attribute] : attributes)
        gl.BindAttribLocation(program, location, attribute);
    gl.LinkProgram(program);
    gl.DeleteShader(vs);
    gl.DeleteShader(fs);
    GLint ok = GL_FALSE;
    gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
        char buffer[2048] = {};
        gl.GetProgramInfoLog(program, sizeof buffer, nullptr, buffer);
        gl.DeleteProgram(program);
        *error = name + " program link: " + buffer;
        return false;
    }
    id_ = program;
    return true;
}

void GlProgram::release(const GlFunctions& gl) {
    if (id_ != 0)
        gl.DeleteProgram(id_);
    id_ = 0;
}

} // namespace gs::render
