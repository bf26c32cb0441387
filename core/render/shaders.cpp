#include "render/shaders.h"

namespace gs::render::shaders {

const char* const kLitVertex = R"(#version 330 core
in vec3 a_position;
in vec3 a_normal;
uniform mat4 u_viewProj;
uniform mat4 u_model;
uniform mat3 u_normalMatrix;
out vec3 v_normal;
out vec3 v_world;
void main() {
    vec4 world = u_model * vec4(a_position, 1.0);
    v_world = world.xyz;
    v_normal = u_normalMatrix * a_normal;
    gl_Position = u_viewProj * world;
}
)";

const char* const kLitFragment = R"(#version 330 core
in vec3 v_normal;
in vec3 v_world;
uniform vec4 u_colour;
uniform vec3 u_toLight;
uniform vec3 u_eye;
uniform float u_ambient;
uniform float u_diffuse;
out vec4 o_colour;
void main() {
    vec3 n = normalize(v_normal);
    float key = max(dot(n, u_toLight), 0.0);
    float head = max(dot(n, normalize(u_eye - v_world)), 0.0);
    vec3 c = u_colour.rgb * (u_ambient + u_diffuse * key + 0.15 * head);
    o_colour = vec4(min(c, vec3(1.0)), u_colour.a);
}
)";

const char* const kFlatVertex = R"(#version 330 core
in vec3 a_position;
uniform mat4 u_mvp;
void main() {
    gl_Position = u_mvp * vec4(a_position, 1.0);
}
)";

const char* const kFlatFragment = R"(#version 330 core
uniform vec4 u_colour;
out vec4 o_colour;
void main() {
    o_colour = u_colour;
}
)";

// Lines and markers lie on the floor or on boxes; each vertex is pulled towards the eye by its
// own screen radius (in world units at its depth), so the whole ribbon or disc stays in front
// of the surface it sits on whatever that surface's slope.
const char* const kLineVertex = R"(#version 330 core
in vec3 a_position;
in vec3 a_other;
in float a_offset;
in vec4 a_colour;
uniform mat4 u_view;
uniform mat4 u_proj;
uniform vec2 u_viewport;
out vec4 v_colour;
void main() {
    vec4 pv = u_view * vec4(a_position, 1.0);
    vec4 p = u_proj * pv;
    vec4 q = u_proj * (u_view * vec4(a_other, 1.0));
    vec2 d = (q.xy / q.w - p.xy / p.w) * u_viewport;
    float len = length(d);
    d = len > 1e-6 ? d / len : vec2(1.0, 0.0);
    float worldPerPx = 2.0 * max(-pv.z, 1e-4) / (u_viewport.y * u_proj[1][1]);
    pv.xyz -= normalize(pv.xyz) * abs(a_offset) * worldPerPx;
    p = u_proj * pv;
    p.xy += vec2(-d.y, d.x) * a_offset * 2.0 / u_viewport * p.w;
    gl_Position = p;
    v_colour = a_colour;
}
)";

const char* const kLineFragment = R"(#version 330 core
in vec4 v_colour;
out vec4 o_colour;
void main() {
    o_colour = v_colour;
}
)";

const char* const kMarkerVertex = R"(#version 330 core
in vec3 a_position;
in vec2 a_corner;
in vec2 a_size;
in vec4 a_colour;
uniform mat4 u_view;
uniform mat4 u_proj;
uniform vec2 u_viewport;
out vec2 v_uv;
out float v_rimStart;
out vec4 v_colour;
void main() {
    vec4 pv = u_view * vec4(a_position, 1.0);
    float worldPerPx = 2.0 * max(-pv.z, 1e-4) / (u_viewport.y * u_proj[1][1]);
    pv.xyz -= normalize(pv.xyz) * 0.5 * a_size.x * worldPerPx;
    vec4 p = u_proj * pv;
    p.xy += a_corner * a_size.x / u_viewport * p.w;
    gl_Position = p;
    v_uv = a_corner;
    v_rimStart = 1.0 - 2.0 * a_size.y / max(a_size.x, 1.0);
    v_colour = a_colour;
}
)";

const char* const kMarkerFragment = R"(#version 330 core
in vec2 v_uv;
in float v_rimStart;
in vec4 v_colour;
out vec4 o_colour;
void main() {
    float r = length(v_uv);
    if (r > 1.0)
        discard;
    o_colour = r > v_rimStart ? vec4(v_colour.rgb * 0.35, v_colour.a) : v_colour;
}
)";

} // namespace gs::render::shaders
