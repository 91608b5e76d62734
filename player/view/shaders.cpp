#include "player/view/shaders.hpp"

namespace np::view::shaders {

// Shared by the food and the pan: dark seasoned metal (a broad sheen and a sharp highlight, one
// directional light) and the debug switch that turns a frame into a mask of what it shows.
#define NP_COMMON                                                                      \
  "uniform vec3 u_light_dir;\n"                                                        \
  "uniform vec3 u_eye;\n"                                                              \
  "uniform int u_debug;\n"                                                             \
  "vec3 metal(vec3 albedo, vec3 n, vec3 p, float shade) {\n"                           \
  "  vec3 l = normalize(u_light_dir);\n"                                               \
  "  vec3 v = normalize(u_eye - p);\n"                                                 \
  "  if (dot(n, v) < 0.0) n = -n;\n"                                                   \
  "  vec3 h = normalize(l + v);\n"                                                     \
  "  float diff = max(dot(n, l), 0.0);\n"                                              \
  "  float nh = max(dot(n, h), 0.0);\n"                                                \
  "  float f1 = 1.0 - max(dot(n, v), 0.0);\n"                                           \
  "  float fres = f1 * f1 * f1 * f1 * f1;\n"                                           \
  "  float spec = 0.10 * exp2(-17.3 * (1.0 - nh)) + 0.55 * exp2(-260.0 * (1.0 - nh));\n" \
  "  return albedo * (0.30 * (0.4 + 0.6 * shade) + 0.70 * diff * shade) + vec3(spec * shade + 0.08 * fres);\n" \
  "}\n"

const char* const kFoodVertex = R"(#version 330 core
layout(location = 0) in vec2 a_xy;  // pan frame, m: a point of the fixed disc mesh
uniform mat4 u_model;
uniform mat4 u_view_proj;
uniform mat3 u_normal_matrix;
uniform sampler2D u_surface;  // per grid point: height (m), normal x, normal y, 1 (RGBA32F)
uniform sampler2D u_offsets;  // texture-sliding offset T_IJ at quad centres, m (RG32F)
uniform sampler2D u_light;    // light past the pile (1) or its shadow (0), over the grid's square
uniform float u_light_side;   // side of that square, m
uniform vec2 u_grid_origin;
uniform float u_grid_h;
uniform vec2 u_anim_offset;
uniform float u_extent;
uniform vec2 u_coverage;
out vec3 v_world;
out vec3 v_normal;
out vec3 v_normal_pan;
out vec3 v_pan;
out vec2 v_uv;
out float v_height;
out float v_contact;  // darkening of the pan next to and under the food
out float v_sun;      // 1 lit, 0 in the pile's shadow (the light grid is as fine as the mesh)

// Cubic B-spline of the grid from four bilinear fetches: smooth (C2) across cells, so neither
// the surface nor the food's outline shows the grid, and never above the cells' heights.
vec4 surface_at(vec2 xy) {
  vec2 size = vec2(textureSize(u_surface, 0));
  vec2 g = (xy - u_grid_origin) / u_grid_h;
  vec2 i = floor(g);
  vec2 f = g - i;
  vec2 f2 = f * f;
  vec2 f3 = f2 * f;
  vec2 w0 = (1.0 - 3.0 * f + 3.0 * f2 - f3) / 6.0;
  vec2 w1 = (4.0 - 6.0 * f2 + 3.0 * f3) / 6.0;
  vec2 w2 = (1.0 + 3.0 * f + 3.0 * f2 - 3.0 * f3) / 6.0;
  vec2 w3 = f3 / 6.0;
  vec2 s0 = w0 + w1;
  vec2 s1 = w2 + w3;
  vec2 p0 = (i - 1.0 + w1 / s0 + 0.5) / size;
  vec2 p1 = (i + 1.0 + w3 / s1 + 0.5) / size;
  return s0.y * (s0.x * texture(u_surface, p0) + s1.x * texture(u_surface, vec2(p1.x, p0.y))) +
         s1.y * (s0.x * texture(u_surface, vec2(p0.x, p1.y)) + s1.x * texture(u_surface, p1));
}

void main() {
  vec4 s = surface_at(a_xy);
  float z = s.x;
  vec3 n = vec3(s.y, s.z, sqrt(max(0.0, 1.0 - s.y * s.y - s.z * s.z)));
  v_contact = 1.0 - 0.55 * smoothstep(0.0, 2.0 * u_coverage.y, z);
  v_sun = texture(u_light, (a_xy - u_grid_origin) / u_light_side).r;
  // Offsets blended between quads (bilinear at quad centres) keep long strands whole.
  vec2 t = texture(u_offsets, (a_xy - u_grid_origin) / u_grid_h / vec2(textureSize(u_offsets, 0))).rg;
  v_uv = (a_xy - t - u_anim_offset) / u_extent + 0.5;
  // Lift the surface a hair above the floor so bare floor and thin food never z-fight.
  vec4 w = u_model * vec4(a_xy, z + 0.0004, 1.0);
  v_world = w.xyz;
  v_normal = u_normal_matrix * n;
  v_normal_pan = n;
  v_pan = vec3(a_xy, z);
  v_height = z;
  gl_Position = u_view_proj * w;
}
)";

const char* const kFoodFragment = "#version 330 core\n" NP_COMMON R"(
uniform sampler2DArray u_color;       // baked frames: sRGB colour, straight alpha = coverage
uniform sampler2DArray u_height_map;  // pile height above the floor (R) and its local mean (G), normalised 16-bit
uniform sampler2DArray u_deep;        // u_color again, mirrored-repeat: the pile's lower layer
uniform int u_has_atlas;
uniform float u_layer0;
uniform float u_layer1;
uniform float u_blend;
uniform sampler2DArray u_fade_color;  // the clip fading out (a switch between clips), same layout
uniform float u_fade;                 // its weight, 0 = no fade
uniform float u_fade_layer0;
uniform float u_fade_layer1;
uniform float u_fade_blend;
uniform float u_fade_scale;           // this clip's extent over the fading clip's
uniform vec2 u_fade_shift;            // C3 offset difference, in the fading clip's texture units
uniform sampler2DArray u_fade_height; // the fading clip's relief (R: pile height)
uniform float u_fade_height_unit_m;
uniform float u_fade_lift_m;          // how far the incoming clip's pile is raised against the fading one's
uniform float u_height_unit_m;  // metres per normalised height
uniform float u_extent;
uniform float u_relief_m;       // deepest a gap between strands appears
uniform vec3 u_eye_pan;
uniform vec3 u_light_pan;
uniform vec3 u_base;            // food colour without an atlas
uniform vec3 u_floor;
uniform vec3 u_gap;             // the shadowed pan seen through deep gaps in the pile
uniform float u_deep_shade;     // how much darker the lower layer is than the top
uniform float u_relight_ambient;
uniform vec2 u_coverage;
uniform mat3 u_normal_matrix;
in vec3 v_world;
in vec3 v_normal;
in vec3 v_normal_pan;
in vec3 v_pan;
in vec2 v_uv;
in float v_height;
in float v_contact;
in float v_sun;
out vec4 o_color;

float depth_at(vec2 st, float top_m) {
  float h = texture(u_height_map, vec3(st, u_layer0)).r * u_height_unit_m;
  return clamp(top_m - h, 0.0, u_relief_m);
}

// Parallax mapping on the baked pile: one fixed-point iteration of "where does the view ray meet
// the pile", so strands shift less than the gaps beside them and cover them at the camera's angle
// and under a tilt. Iterating (rather than marching in fixed steps) keeps the picture free of the
// layered streaks a few-step march leaves; each further height read cost llvmpipe ~3 ms a frame.
vec2 relief_hit(vec2 st0, vec2 par) {
  vec2 here = texture(u_height_map, vec3(st0, u_layer0)).rg * u_height_unit_m;
  float top_m = here.g + 0.0015;
  float d = clamp(top_m - here.r, 0.0, u_relief_m);
  d = 0.5 * (d + depth_at(st0 + par * d, top_m));
  return st0 + par * d;
}

// The top layer: the clock's two frames blended by its fraction. While clips switch by a fade,
// a dissolve by pile height instead of a see-through blend: each pixel shows the strand of the
// clip that lies higher once the incoming pile is raised by u_fade_lift_m, which sweeps from
// below the fading pile to above it, so the new strands rise through the old ones and no pixel
// shows both piles at half strength (a doubled frame) or neither (a dark one).
vec4 top_color(vec2 st) {
  vec4 c = mix(texture(u_color, vec3(st, u_layer0)), texture(u_color, vec3(st, u_layer1)), u_blend);
  if (u_fade <= 0.0) return c;
  vec2 sf = vec2(0.5) + (st - vec2(0.5)) * u_fade_scale + u_fade_shift;
  vec4 o = mix(texture(u_fade_color, vec3(sf, u_fade_layer0)), texture(u_fade_color, vec3(sf, u_fade_layer1)), u_fade_blend);
  float hc = texture(u_height_map, vec3(st, u_layer0)).r * u_height_unit_m * c.a;  // a gap lies on the floor
  float ho = texture(u_fade_height, vec3(sf, u_fade_layer0)).r * u_fade_height_unit_m * o.a;
  return mix(o, c, smoothstep(-0.0004, 0.0004, hc + u_fade_lift_m - ho));
}

// The lower layer: the same frame turned about the pan's centre, seen deeper through the gaps.
vec2 deep_coords(vec2 st0, vec2 par) {
  const mat2 turn = mat2(-0.7374, 0.6755, -0.6755, -0.7374);
  return vec2(0.5) + turn * (st0 - vec2(0.5)) + par * u_relief_m;
}

// Baked colour relit for the pan's tilt and the surface's slope (1 on a level, flat pile); the
// atlas does not record its light, so this assumes the bake's default render.light_dir.
float relight(vec3 n_pan) {
  vec3 l = normalize(u_light_pan);
  float now = u_relight_ambient + (1.0 - u_relight_ambient) * max(dot(n_pan, l), 0.0);
  float baked = u_relight_ambient + (1.0 - u_relight_ambient) * normalize(vec3(-0.4, -0.5, 1.0)).z;
  return now / baked;
}

void main() {
  vec3 n_world = normalize(v_normal);
  vec3 view_pan = normalize(u_eye_pan - v_pan);
  vec3 n_pan = normalize(v_normal_pan);
  float env = smoothstep(u_coverage.x, u_coverage.y, v_height);
  float sun = v_sun;
  // The pan under and around the food is flat: the heightfield's slope belongs to the food.
  vec3 floor_n = normalize(u_normal_matrix * vec3(0.0, 0.0, 1.0));
  vec3 floor_rgb = metal(u_floor, floor_n, v_world, sun) * mix(1.0, v_contact, 1.0 - env);
  if (env <= 0.0 && u_debug == 0) {
    o_color = vec4(floor_rgb, 1.0);
    return;
  }

  vec3 food = u_base;
  float strands = 1.0;
  if (u_has_atlas != 0) {
    vec2 st0 = vec2(v_uv.x, 1.0 - v_uv.y);  // atlas rows run top-down, image up = +y
    vec2 par = vec2(-view_pan.x, view_pan.y) / max(view_pan.z, 0.3) / u_extent;
    vec2 st = relief_hit(st0, par);
    vec4 top = top_color(st);
    vec4 deep = texture(u_deep, vec3(deep_coords(st0, par), u_layer0));
    // Through a gap: the pan itself where the food is thin, the pile's shadowed depth where thick.
    vec3 hole = mix(floor_rgb, u_gap, smoothstep(u_coverage.y, 4.0 * u_coverage.y, v_height));
    vec3 under = mix(hole, deep.rgb * u_deep_shade, deep.a);
    food = mix(under, top.rgb, top.a) * relight(n_pan);
    strands = top.a + (1.0 - top.a) * deep.a;
  }
  food *= mix(0.6, 1.0, sun);
  // Inside the food every pixel is food; towards its rim only the strands themselves remain, so
  // the edge breaks up into strand ends and gaps over the pan instead of a blurred blob.
  float presence = env >= 1.0 ? 1.0 : smoothstep(1.0 - env, 1.0 - env + 0.25, strands) * step(0.001, env);
  if (u_debug != 0) {
    float is_food = step(0.5, presence);
    o_color = vec4(step(0.001, env), is_food * strands, is_food, 1.0);
    return;
  }
  o_color = vec4(mix(floor_rgb, food, presence), 1.0);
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

const char* const kSolidFragment = "#version 330 core\n" NP_COMMON R"(
uniform vec3 u_albedo;
in vec3 v_world;
in vec3 v_normal;
out vec4 o_color;
void main() {
  if (u_debug != 0) {
    o_color = vec4(0.0, 0.0, 0.0, 1.0);
    return;
  }
  o_color = vec4(metal(u_albedo, normalize(v_normal), v_world, 1.0), 1.0);
}
)";

// Spilled food as short, gently curved pieces of noodle lying flat: one triangle strip of
// kPieceSegments segments per particle (instanced), turned, bent and sized by a hash of its index
// so no two pieces line up.
const char* const kPieceVertex = R"(#version 330 core
layout(location = 0) in vec3 a_center;  // pan frame, m
uniform mat4 u_model;
uniform mat4 u_view_proj;
uniform float u_width_m;
uniform float u_length_m;
uniform int u_segments;
uniform int u_existence;       // the first u_existence instances are existence-probability particles
uniform sampler2D u_surface;   // the food's grid (height in .x)
uniform vec2 u_grid_origin;
uniform float u_grid_h;
uniform float u_hide_above_m;  // existence pieces on food thicker than this are hidden in the pile
out vec2 v_across;
out float v_tone;
float hash(uint x) {
  x ^= x >> 16; x *= 0x7feb352du; x ^= x >> 15; x *= 0x846ca68bu; x ^= x >> 16;
  return float(x & 0xffffu) / 65535.0;
}
void main() {
  uint id = uint(gl_InstanceID);
  float under = texture(u_surface, ((a_center.xy - u_grid_origin) / u_grid_h + 0.5) / vec2(textureSize(u_surface, 0))).x;
  if (gl_InstanceID < u_existence && under > u_hide_above_m) {
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);  // outside the clip volume: not drawn
    v_across = vec2(0.0);
    v_tone = 0.0;
    return;
  }
  float heading = 6.2831853 * hash(id * 3u + 1u);
  float len = u_length_m * (0.5 + hash(id * 3u + 2u));
  float bend = (hash(id * 3u + 3u) - 0.5) * 3.0;  // total turn along the piece, rad
  float s = float(gl_VertexID / 2) / float(u_segments) - 0.5;  // -0.5 .. 0.5 along the piece
  float side = float(gl_VertexID & 1) * 2.0 - 1.0;
  // A circular arc through the centre: heading turns by bend * s, position is its integral.
  float a = heading + bend * s;
  vec2 along = vec2(cos(a), sin(a));
  vec2 mid = abs(bend) < 1e-3 ? along * (len * s)
           : (vec2(sin(a) - sin(heading), cos(heading) - cos(a)) * (len / bend));
  vec2 xy = a_center.xy + mid + vec2(-along.y, along.x) * (0.5 * u_width_m * side);
  v_across = vec2(side, 2.0 * s);
  v_tone = 0.85 + 0.3 * hash(id * 7u + 5u);
  gl_Position = u_view_proj * (u_model * vec4(xy, a_center.z + 0.5 * u_width_m, 1.0));
}
)";

const char* const kPieceFragment = R"(#version 330 core
uniform vec3 u_albedo;
uniform int u_debug;
in vec2 v_across;
in float v_tone;
out vec4 o_color;
void main() {
  // A round noodle seen from above: bright along its top, darker at its flanks and cut ends.
  float across = v_across.x;
  float top = sqrt(max(0.0, 1.0 - across * across));
  float ends = smoothstep(1.0, 0.8, abs(v_across.y));
  if (u_debug != 0) {
    o_color = vec4(0.0, 1.0, 1.0, 1.0);
    return;
  }
  vec3 c = u_albedo * v_tone * (0.35 + 0.65 * top) * mix(0.6, 1.0, ends) + vec3(0.12 * pow(top, 24.0));
  o_color = vec4(c, 1.0);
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

#undef NP_COMMON

}  // namespace np::view::shaders
