// GLSL 3.30 sources of the renderer's passes.
#pragma once

namespace flyer::shaders {

// A triangle covering the screen; passes NDC on.
inline const char* kFullscreenVertex = R"(#version 330 core
out vec2 ndc;
void main() {
  vec2 p = vec2((gl_VertexID == 1) ? 3.0 : -1.0, (gl_VertexID == 2) ? 3.0 : -1.0);
  ndc = p;
  gl_Position = vec4(p, 0.0, 1.0);
})";

// Sky: zenith blue to a pale horizon haze, a darker band below the horizon. The view ray is
// linear in screen space, so it is computed at the three vertices only.
inline const char* kSkyVertex = R"(#version 330 core
uniform mat3 camera_to_world;
uniform vec2 half_extent;  // tan(fov / 2) * aspect, tan(fov / 2)
out vec3 ray;
void main() {
  vec2 p = vec2((gl_VertexID == 1) ? 3.0 : -1.0, (gl_VertexID == 2) ? 3.0 : -1.0);
  ray = camera_to_world * vec3(p * half_extent, -1.0);
  gl_Position = vec4(p, 1.0, 1.0);  // at the far plane: drawn only where nothing else is
})";

inline const char* kSkyFragment = R"(#version 330 core
in vec3 ray;
out vec4 color;
void main() {
  float z = ray.z * inversesqrt(dot(ray, ray));
  vec3 zenith = vec3(0.27, 0.47, 0.74), horizon = vec3(0.80, 0.86, 0.92);
  vec3 below = vec3(0.55, 0.60, 0.55);
  float t = sqrt(clamp(z, 0.0, 1.0));
  color = vec4(z >= 0.0 ? mix(horizon, zenith, t) : mix(horizon, below, clamp(-z * 4.0, 0.0, 1.0)), 1.0);
})";

// The ground plane z = 0 with an anti-aliased grid (minor and every tenth line major) fading
// into the horizon haze.
inline const char* kGroundVertex = R"(#version 330 core
layout(location = 0) in vec2 corner;
uniform mat4 view_proj;
uniform vec2 centre;
uniform float extent;
out vec3 world;
void main() {
  world = vec3(centre + corner * extent, 0.0);
  gl_Position = view_proj * vec4(world, 1.0);
})";

inline const char* kGroundFragment = R"(#version 330 core
in vec3 world;
uniform vec3 eye;
uniform float spacing;
uniform float fog_distance;
out vec4 color;
void main() {
  // One derivative serves both grids: the major one is the minor scaled by ten.
  vec2 p = world.xy / spacing;
  vec2 w = max(fwidth(p), vec2(1e-6));
  vec2 gm = abs(fract(p - 0.5) - 0.5) / w;
  vec2 gM = abs(fract(p * 0.1 - 0.5) - 0.5) / (0.1 * w);
  float minor = 1.0 - min(min(gm.x, gm.y), 1.0);
  float major = 1.0 - min(min(gM.x, gM.y), 1.0);
  vec3 c = mix(vec3(0.66, 0.72, 0.60), vec3(0.45, 0.52, 0.42), 0.6 * minor);
  c = mix(c, vec3(0.25, 0.30, 0.24), 0.85 * major);
  float d = length(world - eye);
  float fog = d / (d + fog_distance);  // cheaper than an exponential on llvmpipe
  color = vec4(mix(c, vec3(0.80, 0.86, 0.92), fog), 1.0);
})";

// Capsules: a unit capsule template (direction, which end) placed per instance.
inline const char* kCapsuleVertex = R"(#version 330 core
layout(location = 0) in vec3 dir;
layout(location = 1) in float end;
layout(location = 2) in vec3 a;
layout(location = 3) in vec3 b;
layout(location = 4) in float radius;
layout(location = 5) in vec4 tint;
uniform mat4 view_proj;
uniform vec3 sun;
uniform int flatten;  // 1: the shadow pass, every point projected along the sun onto z = 0
out vec3 normal;
out vec3 world;
out vec4 base;
void main() {
  vec3 axis = b - a;
  float len = length(axis);
  vec3 z = len > 1e-9 ? axis / len : vec3(0.0, 0.0, 1.0);
  vec3 helper = abs(z.z) < 0.9 ? vec3(0.0, 0.0, 1.0) : vec3(1.0, 0.0, 0.0);
  vec3 x = normalize(cross(helper, z));
  vec3 y = cross(z, x);
  normal = dir.x * x + dir.y * y + dir.z * z;
  world = (end > 0.5 ? b : a) + radius * normal;
  if (flatten == 1) world = vec3(world.xy - world.z / max(sun.z, 0.05) * sun.xy, 0.0);
  base = tint;
  gl_Position = view_proj * vec4(world, 1.0);
})";

// Lit surfaces: the sun's soft diffuse term, sky fill, a little specular; two-sided (each face
// of a membrane is lit as seen). In the shadow pass, a flat dark translucent colour.
inline const char* kLitFragment = R"(#version 330 core
in vec3 normal;
in vec3 world;
in vec4 base;
uniform vec3 eye;
uniform vec3 sun;
uniform float shadow_alpha;
out vec4 color;
void main() {
  if (shadow_alpha > 0.0) { color = vec4(0.04, 0.06, 0.04, shadow_alpha); return; }
  vec3 n = normalize(normal);
  vec3 v = normalize(eye - world);
  if (dot(n, v) < 0.0) n = -n;
  float diffuse = max(dot(n, sun), 0.0);
  float sky = 0.5 + 0.5 * n.z;
  float spec = pow(max(dot(reflect(-sun, n), v), 0.0), 24.0);
  vec3 c = base.rgb * (0.30 + 0.25 * sky + 0.65 * diffuse) + 0.18 * spec;
  color = vec4(c, base.a);
})";

// Membranes: flat triangles, per-vertex normal supplied.
inline const char* kTriangleVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 face_normal;
layout(location = 2) in vec4 tint;
uniform mat4 view_proj;
uniform vec3 sun;
uniform int flatten;
out vec3 normal;
out vec3 world;
out vec4 base;
void main() {
  normal = face_normal;
  world = flatten == 1 ? vec3(position.xy - position.z / max(sun.z, 0.05) * sun.xy, 0.0) : position;
  base = tint;
  gl_Position = view_proj * vec4(world, 1.0);
})";

// Lines already expanded to ribbons in clip space; `edge` runs from -1 to 1 across the ribbon
// and `half_width` is the drawn half width in pixels (one more than the line's): the outer
// pixel fades, so lines are anti-aliased without a post-process.
inline const char* kLineVertex = R"(#version 330 core
layout(location = 0) in vec4 clip;
layout(location = 1) in vec4 tint;
layout(location = 2) in vec2 edge_width;
out vec4 base;
out float edge;
out float half_width;
void main() {
  base = tint;
  edge = edge_width.x;
  half_width = edge_width.y;
  gl_Position = clip;
})";

inline const char* kLineFragment = R"(#version 330 core
in vec4 base;
in float edge;
in float half_width;
out vec4 color;
void main() {
  float coverage = clamp((1.0 - abs(edge)) * half_width, 0.0, 1.0);
  color = vec4(base.rgb, base.a * coverage);
})";

inline const char* kFlatFragment = R"(#version 330 core
in vec4 base;
out vec4 color;
void main() { color = base; })";

// Text: glyph quads in pixels; coverage from the atlas.
inline const char* kTextVertex = R"(#version 330 core
layout(location = 0) in vec2 pixel;
layout(location = 1) in vec2 uv;
layout(location = 2) in vec4 tint;
uniform vec2 viewport;
out vec2 st;
out vec4 base;
void main() {
  st = uv;
  base = tint;
  gl_Position = vec4(pixel.x / viewport.x * 2.0 - 1.0, 1.0 - pixel.y / viewport.y * 2.0, 0.0, 1.0);
})";

inline const char* kTextFragment = R"(#version 330 core
in vec2 st;
in vec4 base;
uniform sampler2D atlas;
uniform int solid;
out vec4 color;
void main() {
  float a = solid == 1 ? 1.0 : texture(atlas, st).r;
  color = vec4(base.rgb, base.a * a);
})";

// FXAA (after Lottes' FXAA 3.11 "console" variant): blends along the local edge direction.
// The five neighbourhood samples are unfiltered texel fetches and the filtered ones are taken
// only on edges: on llvmpipe filtered fetches are what a full-screen pass costs.
inline const char* kFxaaFragment = R"(#version 330 core
uniform sampler2D image;  // the box, copied to its corner (0, 0)
uniform vec2 texel;
uniform ivec2 origin;     // the box's lower-left pixel in the image
uniform ivec2 last;       // the box's last texel in `image`
out vec4 color;
float luma(vec3 c) { return dot(c, vec3(0.299, 0.587, 0.114)); }
// A filtered fetch that never reads beyond the copied box (stale texels of another frame).
vec3 inside(vec2 uv) {
  return texture(image, clamp(uv, 0.5 * texel, (vec2(last) + 0.5) * texel)).rgb;
}
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy) - origin;
  ivec2 top = last;
  vec3 m  = texelFetch(image, p, 0).rgb;
  float lnw = luma(texelFetch(image, clamp(p + ivec2(-1, -1), ivec2(0), top), 0).rgb);
  float lne = luma(texelFetch(image, clamp(p + ivec2( 1, -1), ivec2(0), top), 0).rgb);
  float lsw = luma(texelFetch(image, clamp(p + ivec2(-1,  1), ivec2(0), top), 0).rgb);
  float lse = luma(texelFetch(image, clamp(p + ivec2( 1,  1), ivec2(0), top), 0).rgb);
  float lm = luma(m);
  float lmin = min(lm, min(min(lnw, lne), min(lsw, lse)));
  float lmax = max(lm, max(max(lnw, lne), max(lsw, lse)));
  if (lmax - lmin < max(0.0312, lmax * 0.125)) { color = vec4(m, 1.0); return; }
  vec2 uv = (gl_FragCoord.xy - vec2(origin)) * texel;
  vec2 dir = vec2(-((lnw + lne) - (lsw + lse)), (lnw + lsw) - (lne + lse));
  float reduce = max((lnw + lne + lsw + lse) * (0.25 / 8.0), 1.0 / 128.0);
  float rcp = 1.0 / (min(abs(dir.x), abs(dir.y)) + reduce);
  dir = clamp(dir * rcp, vec2(-8.0), vec2(8.0)) * texel;
  vec3 a = 0.5 * (inside(uv + dir * (1.0 / 3.0 - 0.5)) + inside(uv + dir * (2.0 / 3.0 - 0.5)));
  vec3 b = a * 0.5 + 0.25 * (inside(uv - dir * 0.5) + inside(uv + dir * 0.5));
  float lb = luma(b);
  color = vec4((lb < lmin || lb > lmax) ? a : b, 1.0);
})";

// Copies a texture (the no-AA and MSAA paths end in the same readback framebuffer).
inline const char* kCopyFragment = R"(#version 330 core
in vec2 ndc;
uniform sampler2D image;
out vec4 color;
void main() { color = vec4(texture(image, ndc * 0.5 + 0.5).rgb, 1.0); })";

}  // namespace flyer::shaders
