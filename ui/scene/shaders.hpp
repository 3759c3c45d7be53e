// GLSL 3.30 core sources of the 3D view's programs: lines of a pixel width (grid, trails, ellipse
// rims), flat shapes (sky, floor overlays, fog, steer arrows), lit solids, and the composite that
// brings the resolved multisampled target into framebuffer 0.
#pragma once

namespace omnicaster::shaders {

// a full-screen triangle from gl_VertexID (no vertex buffer)
inline constexpr const char* kFullScreenVertex = R"(#version 330 core
void main() {
  vec2 p = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
  gl_Position = vec4(p, 0.0, 1.0);
}
)";

// lines: each end clipped at the near plane, then offset sideways on screen by half the width
// plus a pixel of feather, so a line keeps its pixel width at any distance
inline constexpr const char* kLineVertex = R"(#version 330 core
layout(location = 0) in vec3 a_a;
layout(location = 1) in vec3 a_b;
layout(location = 2) in vec3 a_before;
layout(location = 3) in vec3 a_after;
layout(location = 4) in float a_end;
layout(location = 5) in float a_side;
layout(location = 6) in float a_width;
layout(location = 7) in vec4 a_colour;
uniform mat4 u_view_proj;
uniform vec2 u_viewport;
out vec4 v_colour;
out vec2 v_floor;                  // the point on the centre line, world xy
noperspective out float v_across;  // [px] from the line's centre
flat out float v_half_width;       // [px]

// the near plane is z + w = 0 in clip space
float in_front(vec4 p) { return p.z + p.w; }
vec2 to_pixels(vec4 p) { return p.xy / p.w * 0.5 * u_viewport; }
vec2 left_of(vec2 from, vec2 to, vec2 fallback) {
  vec2 d = to - from;
  return length(d) > 1e-6 ? vec2(-d.y, d.x) / length(d) : fallback;
}

void main() {
  vec4 a = u_view_proj * vec4(a_a, 1.0);
  vec4 b = u_view_proj * vec4(a_b, 1.0);
  vec4 before = u_view_proj * vec4(a_before, 1.0);
  vec4 after = u_view_proj * vec4(a_after, 1.0);
  // clip the segment at the near plane; a neighbour behind it counts as none
  float fa = in_front(a), fb = in_front(b);
  if (fa < 0.0 && fb < 0.0) {
    gl_Position = vec4(0.0, 0.0, 2.0, 1.0);  // wholly behind: clipped away
    return;
  }
  // (ta, tb: where the clipped ends lie along a → b, for their floor positions)
  float ta = fa < 0.0 ? fa / (fa - fb) : 0.0;
  float tb = fb < 0.0 ? 1.0 - fb / (fb - fa) : 1.0;
  vec4 clipped_a = mix(a, b, ta);
  b = mix(a, b, tb);
  a = clipped_a;
  if (fa < 0.0 || in_front(before) < 0.0) before = a;
  if (fb < 0.0 || in_front(after) < 0.0) after = b;
  // the left normal on screen, mitred with the neighbour at this end (the same sum, in the same
  // order, as the neighbouring segment computes: the corners coincide exactly)
  vec2 pa = to_pixels(a), pb = to_pixels(b);
  vec2 n = left_of(pa, pb, vec2(0.0, 1.0));
  vec2 mitre = a_end > 0.5 ? n + left_of(pb, to_pixels(after), n)
                           : left_of(to_pixels(before), pa, n) + n;
  float mitre_length = length(mitre);
  vec2 normal = mitre_length > 0.5 ? mitre / mitre_length : n;
  float stretch = mitre_length > 0.5 ? 2.0 / mitre_length : 1.0;  // 1 / cos(half the turn) ≤ 4
  float half_extent = 0.5 * a_width + 1.0;
  vec4 here = a_end > 0.5 ? b : a;
  v_floor = mix(a_a.xy, a_b.xy, a_end > 0.5 ? tb : ta);
  vec2 offset_ndc = normal * a_side * half_extent * stretch * 2.0 / u_viewport;
  gl_Position = vec4(here.xy + offset_ndc * here.w, here.zw);
  v_colour = a_colour;
  v_across = a_side * half_extent;
  v_half_width = 0.5 * a_width;
}
)";

// the line's coverage of each pixel, from its distance to the centre line, faded out with the
// distance from u_fade.xy between u_fade.z and u_fade.w (where lines would crowd; w = 0: none)
inline constexpr const char* kLineFragment = R"(#version 330 core
in vec4 v_colour;
in vec2 v_floor;
noperspective in float v_across;
flat in float v_half_width;
uniform vec4 u_fade;
out vec4 frag;
void main() {
  float coverage = clamp(v_half_width + 0.5 - abs(v_across), 0.0, 1.0);
  if (u_fade.w > 0.0) coverage *= 1.0 - smoothstep(u_fade.z, u_fade.w, distance(v_floor, u_fade.xy));
  frag = vec4(v_colour.rgb, v_colour.a * coverage);
}
)";

// flat translucent triangles (floor overlays)
inline constexpr const char* kFlatVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec4 a_colour;
uniform mat4 u_view_proj;
out vec4 v_colour;
void main() {
  v_colour = a_colour;
  gl_Position = u_view_proj * vec4(a_position, 1.0);
}
)";

inline constexpr const char* kFlatFragment = R"(#version 330 core
in vec4 v_colour;
out vec4 frag;
void main() { frag = v_colour; }
)";

// lit solids: Lambert from one directional light plus a sky/ground hemisphere ambient
inline constexpr const char* kLitVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_colour;
uniform mat4 u_view_proj;
out vec3 v_normal;
out vec3 v_colour;
void main() {
  v_normal = a_normal;
  v_colour = a_colour;
  gl_Position = u_view_proj * vec4(a_position, 1.0);
}
)";

inline constexpr const char* kLitFragment = R"(#version 330 core
in vec3 v_normal;
in vec3 v_colour;
uniform vec3 u_light_direction;
uniform vec3 u_light;
uniform vec3 u_sky_ambient;
uniform vec3 u_ground_ambient;
out vec4 frag;
void main() {
  vec3 n = normalize(v_normal);
  float diffuse = max(dot(n, u_light_direction), 0.0);
  vec3 ambient = mix(u_ground_ambient, u_sky_ambient, 0.5 + 0.5 * n.z);
  frag = vec4(v_colour * (ambient + diffuse * u_light), 1.0);
}
)";

// the resolved multisampled frame drawn into framebuffer 0, texel for pixel, shifted by u_offset
inline constexpr const char* kCompositeFragment = R"(#version 330 core
uniform sampler2D u_frame;
uniform ivec2 u_offset;
out vec4 frag;
void main() { frag = texelFetch(u_frame, ivec2(gl_FragCoord.xy) - u_offset, 0); }
)";

// the supersampled robot target drawn into framebuffer 0: each pixel the mean of its 2×2 texels
// (premultiplied colour: blend it with ONE, ONE_MINUS_SRC_ALPHA)
inline constexpr const char* kDownsampleFragment = R"(#version 330 core
uniform sampler2D u_frame;
uniform ivec2 u_offset;
out vec4 frag;
void main() {
  ivec2 p = 2 * (ivec2(gl_FragCoord.xy) - u_offset);
  frag = 0.25 * (texelFetch(u_frame, p, 0) + texelFetch(u_frame, p + ivec2(1, 0), 0) +
                 texelFetch(u_frame, p + ivec2(0, 1), 0) + texelFetch(u_frame, p + ivec2(1, 1), 0));
}
)";

}  // namespace omnicaster::shaders
