#include "player/view/shaders.hpp"

namespace np::view::shaders {

// Shared lighting: ambient + Lambert + Blinn-Phong, one directional light, world frame.
#define NP_LIGHTING                                                                 \
  "uniform vec3 u_light_dir;\n"                                                     \
  "uniform vec3 u_eye;\n"                                                           \
  "vec3 shade(vec3 albedo, vec3 n, vec3 p, float spec_weight, float shininess) {\n" \
  "  vec3 l = normalize(u_light_dir);\n"                                            \
  "  vec3 v = normalize(u_eye - p);\n"                                              \
  "  if (dot(n, v) < 0.0) n = -n;\n"                                                \
  "  float diff = max(dot(n, l), 0.0);\n"                                           \
  "  float spec = pow(max(dot(n, normalize(l + v)), 0.0), shininess);\n"            \
  "  return albedo * (0.32 + 0.68 * diff) + vec3(spec_weight * spec);\n"            \
  "}\n"

const char* const kFoodVertex = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in float a_height;
uniform mat4 u_model;
uniform mat4 u_view_proj;
uniform mat3 u_normal_matrix;
out vec3 v_world;
out vec3 v_normal;
out vec2 v_uv;
out float v_height;
void main() {
  // Lift the surface a hair above the floor so bare floor and thin food never z-fight.
  vec4 w = u_model * vec4(a_pos + vec3(0.0, 0.0, 0.0004), 1.0);
  v_world = w.xyz;
  v_normal = u_normal_matrix * a_normal;
  v_uv = a_uv;
  v_height = a_height;
  gl_Position = u_view_proj * w;
}
)";

const char* const kFoodFragment = "#version 330 core\n" NP_LIGHTING R"(
uniform sampler2DArray u_color;
uniform sampler2DArray u_normal_map;
uniform int u_has_atlas;
uniform float u_layer0;
uniform float u_layer1;
uniform float u_blend;
uniform vec3 u_base;
uniform vec3 u_floor;
uniform vec3 u_pan_x;
uniform vec2 u_coverage;
in vec3 v_world;
in vec3 v_normal;
in vec2 v_uv;
in float v_height;
out vec4 o_color;
void main() {
  vec3 n = normalize(v_normal);
  vec3 albedo = u_base;
  float spec_weight = 0.05;
  if (u_has_atlas != 0) {
    // Atlas rows run top-down with image up = +y on the floor, so t = 1 - v.
    vec2 st = vec2(v_uv.x, 1.0 - v_uv.y);
    vec4 c = mix(texture(u_color, vec3(st, u_layer0)), texture(u_color, vec3(st, u_layer1)), u_blend);
    vec3 m = mix(texture(u_normal_map, vec3(st, u_layer0)).xyz, texture(u_normal_map, vec3(st, u_layer1)).xyz, u_blend);
    m = m * 2.0 - 1.0;
    // The normal map is relative to a flat floor (+z up); bend it onto the heightfield's normal.
    vec3 t = normalize(u_pan_x - n * dot(n, u_pan_x));
    vec3 b = cross(n, t);
    vec3 nm = normalize(t * m.x + b * m.y + n * max(m.z, 0.05));
    n = normalize(mix(n, nm, c.a));
    albedo = mix(u_base, c.rgb, c.a);
    spec_weight = mix(0.05, 0.35, c.a);
  }
  float coverage = smoothstep(u_coverage.x, u_coverage.y, v_height);
  vec3 lit_food = shade(albedo, n, v_world, spec_weight, 40.0);
  vec3 lit_floor = shade(u_floor, normalize(v_normal), v_world, 0.25, 60.0);
  o_color = vec4(mix(lit_floor, lit_food, coverage), 1.0);
}
)";

const char* const kSolidVertex = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_model;
uniform mat4 u_view_proj;
uniform mat3 u_normal_matrix;
out vec3 v_world;
out vec3 v_normal;
void main() {
  vec4 w = u_model * vec4(a_pos, 1.0);
  v_world = w.xyz;
  v_normal = u_normal_matrix * a_normal;
  gl_Position = u_view_proj * w;
}
)";

const char* const kSolidFragment = "#version 330 core\n" NP_LIGHTING R"(
uniform vec3 u_albedo;
in vec3 v_world;
in vec3 v_normal;
out vec4 o_color;
void main() { o_color = vec4(shade(u_albedo, normalize(v_normal), v_world, 0.3, 30.0), 1.0); }
)";

const char* const kPointVertex = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
uniform mat4 u_model;
uniform mat4 u_view;
uniform mat4 u_proj;
uniform float u_size_px_at_1m;
void main() {
  vec4 v = u_view * u_model * vec4(a_pos, 1.0);
  gl_Position = u_proj * v;
  gl_PointSize = max(1.0, u_size_px_at_1m / max(-v.z, 0.01));
}
)";

const char* const kPointFragment = R"(#version 330 core
uniform vec3 u_albedo;
out vec4 o_color;
void main() {
  vec2 d = gl_PointCoord * 2.0 - 1.0;
  float r2 = dot(d, d);
  if (r2 > 1.0) discard;
  o_color = vec4(u_albedo * (0.75 + 0.25 * sqrt(1.0 - r2)), 1.0);
}
)";

// A screen-space rectangle from gl_VertexID (no vertex buffer), textured with the notice text.
const char* const kOverlayVertex = R"(#version 330 core
uniform vec4 u_rect;  // x0, y0, x1, y1 in NDC
out vec2 v_uv;
void main() {
  vec2 corner = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1));
  v_uv = vec2(corner.x, 1.0 - corner.y);
  gl_Position = vec4(mix(u_rect.xy, u_rect.zw, corner), 0.0, 1.0);
}
)";

const char* const kOverlayFragment = R"(#version 330 core
uniform sampler2D u_text;
in vec2 v_uv;
out vec4 o_color;
void main() { o_color = texture(u_text, v_uv); }
)";

#undef NP_LIGHTING

}  // namespace np::view::shaders
