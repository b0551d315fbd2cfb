// The GL implementation of Renderer: one context; programs for lit shading,
// depth-only passes, FXAA and the fisheye remap; a multisampled framebuffer
// resolved into a single-sample one for read-back; depth textures for the
// sun's shadow map and the sky-occlusion map; a cube map for fisheye views.
//
// A frame: shadow map and sky map (depth from the sun and from straight
// above, of the obstacles a cut-away keeps and the robot), then the opaque
// pass (ground, obstacles cut by the clip plane, robot), then the
// translucent pass with depth writes off (time-lapse ghosts oldest first,
// the cap shell's far side then near side, translucent obstacles). A
// fisheye camera draws that into the faces of a cube map around the eye,
// only the parts of faces the image needs, then maps each output pixel's
// direction through the equidistant formula.
#include <GL/glcorearb.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/render/bitmap_font.h"
#include "sim/render/gl_api.h"
#include "sim/render/gl_context.h"
#include "sim/render/renderer.h"
#include "sim/render/scene_mesh.h"

namespace vine::render {

namespace {

constexpr int kMaxLights = 8;
constexpr double kPi = std::numbers::pi;

// Lit shading in linear space, sRGB in and out (pow 2.2 is close enough to
// the sRGB curve for figures; linear(), below, for the uniform colours).
// Two-sided: normals are flipped towards the viewer, so open shells (the
// cap, tunnel meshes) shade from both sides.
constexpr const char* kLitVertex = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_colour;
uniform mat4 u_view_proj;
uniform mat4 u_light_view_proj;
uniform mat4 u_sky_view_proj;
uniform float u_normal_offset;
uniform float u_sky_offset;
out vec3 v_world;
out vec3 v_normal;
out vec4 v_light;
out vec4 v_sky;
// The linear colour, per vertex rather than per fragment (llvmpipe
// evaluates each pow for every pixel); flat, as every triangle has one
// colour (scene_mesh.h).
flat out vec3 v_base;
void main() {
  v_world = a_pos;
  v_normal = a_normal;
  v_base = pow(max(a_colour, vec3(0.0)), vec3(2.2));
  // Normal-offset shadow lookup: moving the sample point off the surface by a
  // texel or two removes shadow acne without a large depth bias.
  v_light = u_light_view_proj * vec4(a_pos + u_normal_offset * a_normal, 1.0);
  v_sky = u_sky_view_proj * vec4(a_pos + u_sky_offset * a_normal, 1.0);
  gl_Position = u_view_proj * vec4(a_pos, 1.0);
}
)";

// The lit fragment shader's body, compiled per number of lights (LIGHTS,
// 0..kMaxLights) and twice for each: with CUT defined for the draws that
// discard fragments or blend (clip plane, one side of a shell, opacity),
// without for the plain opaque draws. A shader that can discard loses
// llvmpipe's early depth test, so the plain draws keep it; and llvmpipe runs
// both sides of every branch and a loop's body at least once for all
// pixels, so what a draw does not need is compiled out rather than skipped.
constexpr const char* kLitFragmentBody = R"(
in vec3 v_world;
in vec3 v_normal;
in vec4 v_light;
in vec4 v_sky;
flat in vec3 v_base;
out vec4 o_colour;
uniform vec3 u_eye;
#ifdef CUT
uniform int u_clip_on;
uniform vec4 u_clip;
uniform float u_alpha;
uniform int u_shell;
uniform int u_face;
#endif
uniform int u_sky_on;
uniform sampler2DShadow u_sky_map;
uniform int u_has_sun;
uniform int u_shadows;
uniform vec3 u_sun_dir;
uniform vec3 u_sun_colour;
uniform sampler2DShadow u_shadow_map;
uniform float u_shadow_texel;
uniform vec4 u_shadow_bounds;
uniform float u_ambient;
uniform vec3 u_sky_linear;
uniform vec3 u_grid_linear;
#if LIGHTS > 0
uniform int u_light_type[LIGHTS];
uniform vec3 u_light_pos[LIGHTS];
uniform vec3 u_light_dir[LIGHTS];
uniform vec3 u_light_colour[LIGHTS];
uniform float u_light_range[LIGHTS];
uniform float u_light_cos[LIGHTS];
uniform float u_light_cos_inner[LIGHTS];
#endif
uniform float u_grid_spacing;

// Four bilinear comparison taps `d` apart around the point's depth-map
// position: a soft edge of about 2d + 1 texels for four fetches. Outside
// `bounds` (x0, y0, x1, y1 in the map's [0, 1]): visible.
float depthTest4(sampler2DShadow map, vec4 clip, float d, vec4 bounds) {
  vec3 p = clip.xyz / clip.w * 0.5 + 0.5;
  if (p.x <= bounds.x || p.x >= bounds.z || p.y <= bounds.y || p.y >= bounds.w || p.z >= 1.0) return 1.0;
  float s = texture(map, vec3(p.xy + vec2(-d, -d), p.z)) + texture(map, vec3(p.xy + vec2(d, -d), p.z)) +
            texture(map, vec3(p.xy + vec2(-d, d), p.z)) + texture(map, vec3(p.xy + vec2(d, d), p.z));
  return 0.25 * s;
}

// The sun's shadow map, taps half a texel apart (a 3x3-texel soft edge),
// within the part of the map that was drawn.
float sunVisibility() {
  return u_shadows == 0 ? 1.0 : depthTest4(u_shadow_map, v_light, 0.5 * u_shadow_texel, u_shadow_bounds);
}

// Share of the sky fill that reaches this point: 1 in the open, low under a
// roof, from the depth of the topmost surfaces seen from straight above.
// One bilinear comparison tap: the fill light varies slowly, a 2x2-texel edge is enough.
float skyVisibility() {
  if (u_sky_on == 0) return 1.0;
  vec3 p = v_sky.xyz / v_sky.w * 0.5 + 0.5;
  if (p.x <= 0.0 || p.x >= 1.0 || p.y <= 0.0 || p.y >= 1.0 || p.z >= 1.0) return 1.0;
  return texture(u_sky_map, p);
}

vec3 shade(vec3 base, vec3 n, vec3 v, vec3 l, vec3 colour) {
  float ndl = max(dot(n, l), 0.0);
  vec3 h = normalize(l + v);
  float spec = ndl > 0.0 ? 0.12 * pow(max(dot(n, h), 0.0), 40.0) : 0.0;
  return (base * ndl + vec3(spec)) * colour;
}

void main() {
#ifdef CUT
  if (u_clip_on != 0 && dot(u_clip.xyz, v_world) > u_clip.w) discard;
#endif
  vec3 n = normalize(v_normal);
  vec3 v = normalize(u_eye - v_world);
  float facing = dot(n, v);
#ifdef CUT
  // Translucent shells are drawn far side first, then near side.
  if (u_face != 0 && facing * float(u_face) < 0.0) discard;
#endif
  if (facing < 0.0) n = -n;
  vec3 base = v_base;
  if (u_grid_spacing > 0.0) {
    vec2 g = v_world.xy / u_grid_spacing;
    vec2 w = max(fwidth(g), vec2(1e-6));
    vec2 d = abs(fract(g - 0.5) - 0.5) / w;
    float line = 1.0 - min(min(d.x, d.y), 1.0);
    // Fade the grid where its cells shrink below a few pixels (no moire).
    line *= clamp(1.0 - (max(w.x, w.y) - 0.15) / 0.25, 0.0, 1.0);
    base = mix(base, u_grid_linear, 0.85 * line);
  }
  // Hemisphere fill: sky colour from above, a darker bounce from below.
  // Under cover (a tunnel roof) a tenth of it remains: light bounced in.
  vec3 fill = u_ambient * mix(0.1, 1.0, skyVisibility()) * mix(vec3(0.30, 0.28, 0.26), u_sky_linear, 0.5 + 0.5 * n.z);
  vec3 c = base * fill;
  if (u_has_sun != 0) c += sunVisibility() * shade(base, n, v, -u_sun_dir, u_sun_colour);
#if LIGHTS > 0
  for (int i = 0; i < LIGHTS; ++i) {
    if (u_light_type[i] == 0) {
      c += shade(base, n, v, -u_light_dir[i], u_light_colour[i]);
      continue;
    }
    vec3 to_light = u_light_pos[i] - v_world;
    float dist = length(to_light);
    vec3 l = to_light / max(dist, 1e-6);
    float q = dist / u_light_range[i];
    float att = 1.0 / (1.0 + q * q);
    if (u_light_type[i] == 2) att *= smoothstep(u_light_cos[i], u_light_cos_inner[i], dot(-l, u_light_dir[i]));
    c += att * shade(base, n, v, l, u_light_colour[i]);
  }
#endif
  // A thin clear shell seen edge-on crosses more material: opacity grows as
  // 1 - (1 - alpha)^(1 / cos(incidence)), so the cap's outline shows.
#ifdef CUT
  float alpha = u_shell != 0 ? 1.0 - pow(1.0 - u_alpha, 1.0 / max(abs(facing), 0.08)) : u_alpha;
#else
  float alpha = 1.0;
#endif
  o_colour = vec4(pow(clamp(c, 0.0, 1.0), vec3(1.0 / 2.2)), alpha);
}
)";

// Full-screen pass for FXAA: one triangle covering the viewport.
constexpr const char* kScreenVertex = R"(#version 330 core
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(2.0 * p - 1.0, 0.0, 1.0);
}
)";

// Fast approximate anti-aliasing, after Lottes' FXAA idea: where the local
// luma contrast is high, blend along the edge direction estimated from the
// diagonal neighbours; reject the wider blend if it leaves the local range.
constexpr const char* kFxaaFragment = R"(#version 330 core
uniform sampler2D u_src;
uniform vec2 u_texel;
out vec4 o_colour;
float luma(vec3 c) { return dot(c, vec3(0.299, 0.587, 0.114)); }
vec3 at(vec2 uv) { return texture(u_src, uv).rgb; }
// Unfiltered neighbour fetches: cheaper than filtered samples on llvmpipe.
float lumaAt(ivec2 p) { return luma(texelFetch(u_src, p, 0).rgb); }
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 hi_p = textureSize(u_src, 0) - 1;
  vec3 m = texelFetch(u_src, p, 0).rgb;
  float lm = luma(m);
  float lnw = lumaAt(clamp(p + ivec2(-1, 1), ivec2(0), hi_p));
  float lne = lumaAt(clamp(p + ivec2(1, 1), ivec2(0), hi_p));
  float lsw = lumaAt(clamp(p + ivec2(-1, -1), ivec2(0), hi_p));
  float lse = lumaAt(clamp(p + ivec2(1, -1), ivec2(0), hi_p));
  float lo = min(lm, min(min(lnw, lne), min(lsw, lse)));
  float hi = max(lm, max(max(lnw, lne), max(lsw, lse)));
  if (hi - lo < max(0.04, 0.12 * hi)) { o_colour = vec4(m, 1.0); return; }
  vec2 uv = gl_FragCoord.xy * u_texel;
  vec2 dir = vec2(-((lnw + lne) - (lsw + lse)), (lnw + lsw) - (lne + lse));
  float reduce = max(0.03125 * (lnw + lne + lsw + lse), 1.0 / 128.0);
  dir = clamp(dir / (min(abs(dir.x), abs(dir.y)) + reduce), vec2(-8.0), vec2(8.0)) * u_texel;
  vec3 near = 0.5 * (at(uv - dir / 6.0) + at(uv + dir / 6.0));
  vec3 wide = 0.5 * near + 0.25 * (at(uv - 0.5 * dir) + at(uv + 0.5 * dir));
  float lw = luma(wide);
  o_colour = vec4((lw < lo || lw > hi) ? near : wide, 1.0);
}
)";

constexpr const char* kDepthVertex = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
uniform mat4 u_light_view_proj;
out vec3 v_world;
void main() {
  v_world = a_pos;
  gl_Position = u_light_view_proj * vec4(a_pos, 1.0);
}
)";

// What a cut-away removes casts no shadow and does not roof the sky (CUT,
// as for the lit shader).
constexpr const char* kDepthFragmentBody = R"(
in vec3 v_world;
uniform int u_clip_on;
uniform vec4 u_clip;
void main() {
#ifdef CUT
  if (u_clip_on != 0 && dot(u_clip.xyz, v_world) > u_clip.w) discard;
#endif
}
)";

constexpr const char* kVersion = "#version 330 core\n";
constexpr const char* kVersionCut = "#version 330 core\n#define CUT 1\n";

// Equidistant fisheye: the output pixel at distance r from the centre looks
// along the direction at theta = r / f from the axis (eye space: x right,
// y up, -z forward), fetched from the cube map around the eye. Vignetting
// scales the linear intensity by cos(theta)^(4 k).
constexpr const char* kFisheyeFragment = R"(#version 330 core
uniform samplerCube u_cube;
uniform vec2 u_centre;
uniform float u_focal;
uniform float u_vignetting;
out vec4 o_colour;
void main() {
  vec2 d = gl_FragCoord.xy - u_centre;
  float r = length(d);
  float theta = r / u_focal;
  if (theta >= 3.14159265) { o_colour = vec4(0.0, 0.0, 0.0, 1.0); return; }
  vec2 u = r > 1e-6 ? d / r : vec2(0.0);
  vec3 c = texture(u_cube, vec3(sin(theta) * u, -cos(theta))).rgb;
  float fall = u_vignetting > 0.0 ? pow(max(cos(min(theta, 1.5707963)), 0.0), 4.0 * u_vignetting) : 1.0;
  o_colour = vec4(c * pow(fall, 1.0 / 2.2), 1.0);
}
)";

// The shaders' sRGB -> linear, for uniform colours.
Rgb linear(const Rgb& c) {
  const auto l = [](double v) { return std::pow(std::max(v, 0.0), 2.2); };
  return {l(c.r), l(c.g), l(c.b)};
}

Eigen::Matrix4d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up) {
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4d perspective(double fov_y, double aspect, double near, double far) {
  const double t = 1.0 / std::tan(0.5 * fov_y);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = t / aspect;
  m(1, 1) = t;
  m(2, 2) = (far + near) / (near - far);
  m(2, 3) = 2.0 * far * near / (near - far);
  m(3, 2) = -1.0;
  return m;
}

Eigen::Matrix4d ortho(double half_w, double half_h, double near, double far) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = 1.0 / half_w;
  m(1, 1) = 1.0 / half_h;
  m(2, 2) = -2.0 / (far - near);
  m(2, 3) = -(far + near) / (far - near);
  return m;
}

std::array<float, 16> toGl(const Eigen::Matrix4d& m) {
  std::array<float, 16> out{};
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) out[static_cast<std::size_t>(4 * c + r)] = static_cast<float>(m(r, c));
  return out;
}

void checkCamera(const Camera& cam) {
  const std::string what = "camera '" + cam.name + "'";
  if (!cam.eye_m.allFinite() || !cam.target_m.allFinite() || !cam.up.allFinite()) {
    throw std::invalid_argument(what + ": eye, target and up must be finite");
  }
  const Eigen::Vector3d f = cam.target_m - cam.eye_m;
  if (f.norm() < 1e-9) throw std::invalid_argument(what + ": eye and target coincide");
  if (cam.up.norm() < 1e-9 || f.normalized().cross(cam.up.normalized()).norm() < 1e-6) {
    throw std::invalid_argument(what + ": up is zero or parallel to the view direction");
  }
  if (cam.lens == Lens::Rectilinear && !(cam.fov_y_rad > 0.0 && cam.fov_y_rad < 3.1)) {
    throw std::invalid_argument(what + ": vertical field of view must be in (0, 3.1) rad");
  }
  if (cam.lens == Lens::Fisheye && !(cam.fisheye_fov_rad > 0.0 && cam.fisheye_fov_rad < 2.0 * kPi)) {
    throw std::invalid_argument(what + ": fisheye field of view must be in (0, 2 pi) rad");
  }
  if (!(cam.vignetting >= 0.0) || !std::isfinite(cam.vignetting)) {
    throw std::invalid_argument(what + ": vignetting must be >= 0");
  }
  if (cam.near_m < 0.0 || cam.far_m < 0.0 || (cam.far_m > 0.0 && cam.far_m <= cam.near_m)) {
    throw std::invalid_argument(what + ": near/far must be >= 0 with far > near");
  }
  if (cam.cutaway.mode == Cutaway::Mode::Translucent && !(cam.cutaway.opacity > 0.0 && cam.cutaway.opacity <= 1.0)) {
    throw std::invalid_argument(what + ": cut-away opacity must be in (0, 1]");
  }
}

// A cube-map face as GL samples it: for a direction d whose largest
// component is along `forward`, s = right.d / forward.d and t = up.d /
// forward.d (GL 4.5 core, table 8.19), in eye space.
struct CubeFace {
  GLenum target;
  Eigen::Vector3d right, up, forward;
};
const std::array<CubeFace, 6>& cubeFaces() {
  static const std::array<CubeFace, 6> faces{{
      {GL_TEXTURE_CUBE_MAP_POSITIVE_X, -Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX()},
      {GL_TEXTURE_CUBE_MAP_NEGATIVE_X, Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitX()},
      {GL_TEXTURE_CUBE_MAP_POSITIVE_Y, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY()},
      {GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitY()},
      {GL_TEXTURE_CUBE_MAP_POSITIVE_Z, Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()},
      {GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, -Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitZ()},
  }};
  return faces;
}

// Pixel rectangle of a cube face that a fisheye image samples.
struct FaceRect {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // inclusive; empty when x1 < x0
  bool empty() const { return x1 < x0; }
};

// Which parts of which faces an equidistant image of w x h pixels with
// focal length f [px/rad] reads. The part of a face inside the image is
// bounded by the image border (as seen through the lens) and by the face's
// own edges, so its bounding box is that of the border's directions on the
// face (every 2 px) and of the face-edge points whose directions are in the
// image; 2 texels more for the bilinear, seamless lookups.
std::array<FaceRect, 6> neededFaceRects(int w, int h, double f, int n) {
  std::array<FaceRect, 6> rects{};
  const auto addTexel = [&](std::size_t face, double s, double t) {
    const int xs = std::clamp(static_cast<int>(std::floor(s)), 0, n - 1);
    const int ys = std::clamp(static_cast<int>(std::floor(t)), 0, n - 1);
    FaceRect& rc = rects[face];
    if (rc.empty()) {
      rc = {xs, ys, xs, ys};
      return;
    }
    rc.x0 = std::min(rc.x0, xs);
    rc.y0 = std::min(rc.y0, ys);
    rc.x1 = std::max(rc.x1, xs);
    rc.y1 = std::max(rc.y1, ys);
  };
  // Output pixel -> eye-space direction (x right, y up, -z forward).
  const auto directionOf = [&](double px, double py) -> Eigen::Vector3d {
    const double dx = px - 0.5 * w, dy = py - 0.5 * h;
    const double r = std::hypot(dx, dy);
    const double theta = std::min(r / f, kPi);
    if (r < 1e-9) return {0.0, 0.0, -1.0};
    return {std::sin(theta) * dx / r, std::sin(theta) * dy / r, -std::cos(theta)};
  };
  const auto inImage = [&](const Eigen::Vector3d& d) {
    const double theta = std::acos(std::clamp(-d.z() / d.norm(), -1.0, 1.0));
    const double r = f * theta, phi = std::atan2(d.y(), d.x());
    const double px = 0.5 * w + r * std::cos(phi), py = 0.5 * h + r * std::sin(phi);
    return theta < kPi && px >= 0.0 && px <= w && py >= 0.0 && py <= h;
  };
  const auto addDirection = [&](const Eigen::Vector3d& d) {
    int axis = 0;
    d.cwiseAbs().maxCoeff(&axis);
    const auto face = static_cast<std::size_t>(2 * axis + (d[axis] < 0.0 ? 1 : 0));
    const CubeFace& cf = cubeFaces()[face];
    const double fw = cf.forward.dot(d);
    addTexel(face, 0.5 * (cf.right.dot(d) / fw + 1.0) * n, 0.5 * (cf.up.dot(d) / fw + 1.0) * n);
  };
  for (int x = 0; x <= w; x += 2) {
    addDirection(directionOf(x, 0.0));
    addDirection(directionOf(x, h));
  }
  for (int y = 0; y <= h; y += 2) {
    addDirection(directionOf(0.0, y));
    addDirection(directionOf(w, y));
  }
  constexpr int kEdgeSamples = 64;
  for (std::size_t face = 0; face < 6; ++face) {
    const CubeFace& cf = cubeFaces()[face];
    if (inImage(cf.forward)) addTexel(face, 0.5 * n, 0.5 * n);
    for (int k = 0; k <= kEdgeSamples; ++k) {
      const double u = -1.0 + 2.0 * k / kEdgeSamples;
      for (const auto& [a, b] : {std::pair{u, -1.0}, std::pair{u, 1.0}, std::pair{-1.0, u}, std::pair{1.0, u}}) {
        if (inImage(cf.forward + a * cf.right + b * cf.up)) addTexel(face, 0.5 * (a + 1.0) * n, 0.5 * (b + 1.0) * n);
      }
    }
  }
  for (auto& rc : rects) {
    if (rc.empty()) continue;
    rc = {std::max(rc.x0 - 2, 0), std::max(rc.y0 - 2, 0), std::min(rc.x1 + 2, n - 1), std::min(rc.y1 + 2, n - 1)};
  }
  return rects;
}

// Texels [x0, x1) x [y0, y1) of a depth map.
struct TexelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// The texels of a side x side depth map seen through `view_proj` (an
// orthographic projection) that the bounds can cover, with 4 texels more
// on each side, within the map.
TexelRect coveredTexels(const Eigen::Matrix4d& view_proj, const Bounds& b, int side) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = Eigen::Vector2d::Constant(-1e300);
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d corner((k & 1) != 0 ? b.max_m.x() : b.min_m.x(), (k & 2) != 0 ? b.max_m.y() : b.min_m.y(),
                                 (k & 4) != 0 ? b.max_m.z() : b.min_m.z());
    const Eigen::Vector4d clip = view_proj * corner.homogeneous();
    const Eigen::Vector2d texel = ((0.5 / clip.w()) * clip.head<2>()).array() + 0.5;
    lo = lo.cwiseMin(side * texel);
    hi = hi.cwiseMax(side * texel);
  }
  const auto at = [side](double v) { return static_cast<int>(std::clamp(v, 0.0, static_cast<double>(side))); };
  return {at(std::floor(lo.x()) - 4.0), at(std::floor(lo.y()) - 4.0), at(std::ceil(hi.x()) + 4.0),
          at(std::ceil(hi.y()) + 4.0)};
}

// Where the shader may sample a map drawn within `r`: four bilinear taps
// half a texel from a point read the texels within 1.5 of it, so 2 texels
// in from the rectangle's edges; where the rectangle reaches the map's
// edge, up to it (beyond, the border reads as lit).
std::array<float, 4> sampledBounds(const TexelRect& r, int side) {
  const auto inner = [side](int edge, int step) {
    return static_cast<float>(edge == 0 || edge == side ? edge : edge + step) / static_cast<float>(side);
  };
  return {inner(r.x0, 2), inner(r.y0, 2), inner(r.x1, -2), inner(r.y1, -2)};
}

// Where a geometry group is in the one vertex and one index buffer: its
// indices count from its own first vertex (base_vertex).
struct Range {
  std::size_t first = 0;  // first index
  std::size_t count = 0;  // number of indices
  GLint base_vertex = 0;
};
struct Ranges {
  Range ground, obstacles, robot, cap_shell;
  std::vector<Range> ghosts;
};

// What stays the same across the views of one frame (the six cube faces
// of a fisheye frame share it).
struct FrameSetup {
  GLuint lit = 0, lit_cut = 0;  // the lit programs for this frame's number of lights
  Ranges ranges;
  std::optional<ClipPlane> clip;
  bool translucent_obstacles = false;
  double obstacle_opacity = 1.0;
  double cap_opacity = 1.0;
  std::vector<double> ghost_opacity;
  double grid_spacing_m = 0.0;
  Rgb grid_colour;
};

// The lit program and its CUT variant for one number of lights.
struct LitPrograms {
  GLuint plain = 0, cut = 0;
};

class GlRenderer final : public Renderer {
 public:
  GlRenderer(std::unique_ptr<GlContext> context, int width, int height, RenderOptions options)
      : context_(std::move(context)), gl_(*context_), width_(width), height_(height), options_(options) {
    context_->makeCurrent();
    description_ = glString(GL_RENDERER) + " / " + glString(GL_VERSION);
    litPrograms(0);
    depth_ = link(kDepthVertex, std::string(kVersion) + kDepthFragmentBody);
    depth_cut_ = link(kDepthVertex, std::string(kVersionCut) + kDepthFragmentBody);
    fxaa_ = link(kScreenVertex, kFxaaFragment);
    fisheye_ = link(kScreenVertex, kFisheyeFragment);
    createBuffers();
    createTargets();
  }

  ~GlRenderer() override {
    // Tear down with the context current; the context itself goes last.
    context_->makeCurrent();
    for (const LitPrograms& l : lit_) {
      if (l.plain != 0) gl_.DeleteProgram(l.plain);
      if (l.cut != 0) gl_.DeleteProgram(l.cut);
    }
    for (const GLuint p : {depth_, depth_cut_, fxaa_, fisheye_}) gl_.DeleteProgram(p);
    gl_.DeleteVertexArrays(1, &screen_vao_);
    gl_.DeleteVertexArrays(1, &vao_);
    const GLuint buffers[] = {vbo_, ebo_};
    gl_.DeleteBuffers(2, buffers);
    const GLuint fbos[] = {scene_fbo_, resolve_fbo_, shadow_fbo_, sky_fbo_, cube_fbo_};
    gl_.DeleteFramebuffers(5, fbos);
    const GLuint rbos[] = {scene_colour_rb_, scene_depth_, resolve_colour_, cube_depth_};
    gl_.DeleteRenderbuffers(4, rbos);
    const GLuint textures[] = {shadow_tex_, scene_colour_tex_, sky_tex_, cube_tex_};
    gl_.DeleteTextures(4, textures);
  }
  GlRenderer(const GlRenderer&) = delete;
  GlRenderer& operator=(const GlRenderer&) = delete;

  int width() const override { return width_; }
  int height() const override { return height_; }
  std::string description() const override { return description_; }

  Image render(const RenderScene& scene, const Camera& camera) override {
    checkCamera(camera);
    if (!(scene.ambient >= 0.0) || !std::isfinite(scene.ambient)) {
      throw std::invalid_argument("scene ambient must be >= 0 and finite");
    }
    buildGeometry(scene, camera.inside_tip_cap, geometry_);
    const SceneGeometry& geo = geometry_;
    FrameSetup fs;
    fs.clip = cutawayPlane(camera.cutaway, scene, camera);
    fs.translucent_obstacles = camera.cutaway.mode == Cutaway::Mode::Translucent;
    fs.obstacle_opacity = camera.cutaway.opacity;
    fs.cap_opacity = scene.robot.tip_cap ? scene.robot.tip_cap->opacity : 1.0;
    for (const auto& g : scene.ghosts) fs.ghost_opacity.push_back(g.opacity);
    fs.grid_spacing_m = scene.ground.grid_spacing_m;
    fs.grid_colour = scene.ground.grid_colour;
    context_->makeCurrent();
    fs.ranges = upload(geo);

    // The sun: the first directional light, else a default one.
    Light sun;
    sun.intensity = 0.95;
    std::vector<const Light*> others;
    bool have_sun = false;
    for (const auto& l : scene.lights) {
      if (l.type == LightType::Directional && !have_sun) {
        sun = l;
        have_sun = true;
      } else {
        others.push_back(&l);
      }
    }
    if (camera.headlight) others.push_back(&*camera.headlight);
    if (sun.direction.norm() < 1e-9 || !sun.direction.allFinite()) {
      throw std::invalid_argument("directional light: direction must be non-zero and finite");
    }
    const Eigen::Vector3d sun_dir = sun.direction.normalized();
    const int light_count = std::min(static_cast<int>(others.size()), kMaxLights);
    const LitPrograms& programs = litPrograms(light_count);
    fs.lit = programs.plain;
    fs.lit_cut = programs.cut;
    const bool draw_sun = scene.lights.empty() || have_sun;

    const Bounds& casters = geo.casters;
    const bool any_caster = !casters.empty() && (geo.robot.triangleCount() > 0 || geo.obstacles.triangleCount() > 0);
    const bool shadows = options_.shadows && draw_sun && any_caster;
    Eigen::Matrix4d light_view_proj = Eigen::Matrix4d::Identity();
    double shadow_texel = 0.0;
    std::array<float, 4> shadow_bounds{0.0f, 0.0f, 1.0f, 1.0f};
    if (shadows) {
      const double r = std::max(casters.radius(), 0.05);
      const Eigen::Vector3d c = casters.centre();
      const Eigen::Vector3d up = std::abs(sun_dir.z()) > 0.9 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
      light_view_proj = ortho(r, r, 0.0, 4.0 * r) * lookAt(c - 2.0 * r * sun_dir, c, up);
      shadow_texel = 1.0 / options_.shadow_map_px;
      // Only the texels the casters can cover are cleared and drawn (a long
      // course covers a strip of its bounding sphere's square); the shader
      // takes the rest as lit, as a cleared texel would read.
      const TexelRect drawn = coveredTexels(light_view_proj, casters, options_.shadow_map_px);
      shadow_bounds = sampledBounds(drawn, options_.shadow_map_px);
      drawDepthMap(shadow_fbo_, options_.shadow_map_px, fs, light_view_proj, &drawn);
    }
    // Sky occlusion: the topmost surfaces seen from straight above.
    const bool sky = any_caster;
    Eigen::Matrix4d sky_view_proj = Eigen::Matrix4d::Identity();
    double sky_texel = 0.0, sky_offset = 0.0;
    if (sky) {
      const Eigen::Vector3d c = casters.centre();
      const Eigen::Vector3d half = 0.5 * (casters.max_m - casters.min_m);
      const double hw = std::max({half.x(), half.y(), 0.05}) + 0.05;
      const double top = casters.max_m.z() + 1.0;
      sky_view_proj = ortho(hw, hw, 0.0, top - casters.min_m.z() + 1.0) *
                      lookAt(Eigen::Vector3d(c.x(), c.y(), top), Eigen::Vector3d(c.x(), c.y(), c.z()),
                             Eigen::Vector3d::UnitY());
      sky_texel = 1.0 / kSkyMapPx;
      sky_offset = 2.0 * 2.0 * hw * sky_texel;
      drawDepthMap(sky_fbo_, kSkyMapPx, fs, sky_view_proj, nullptr);
    }

    // Main camera clip planes from the drawn geometry.
    Bounds all = casters;
    for (std::size_t i = 0; i < geo.ground.vertexCount(); ++i) all.add(geo.ground.position(i));
    const double dist = all.empty() ? 1.0 : (all.centre() - camera.eye_m).norm();
    const double r_all = all.empty() ? 1.0 : all.radius();
    double far = camera.far_m > 0.0 ? camera.far_m : dist + r_all + 1.0;
    double near = camera.near_m;
    if (near <= 0.0) {
      const double gap = casters.empty() ? dist : (casters.centre() - camera.eye_m).norm() - casters.radius();
      near = std::clamp(0.5 * gap, 0.005, 1.0);
    }
    far = std::max(far, 2.0 * near);

    for (const GLuint lit : {fs.lit, fs.lit_cut}) {
      gl_.UseProgram(lit);
      setMatrix(lit, "u_light_view_proj", light_view_proj);
      setMatrix(lit, "u_sky_view_proj", sky_view_proj);
      gl_.Uniform1f(loc(lit, "u_normal_offset"),
                    static_cast<float>(shadows ? 2.0 * std::max(casters.radius(), 0.05) * 2.0 * shadow_texel : 0.0));
      gl_.Uniform1f(loc(lit, "u_sky_offset"), f(sky_offset));
      gl_.Uniform3f(loc(lit, "u_eye"), f(camera.eye_m.x()), f(camera.eye_m.y()), f(camera.eye_m.z()));
      gl_.Uniform1i(loc(lit, "u_has_sun"), draw_sun ? 1 : 0);
      gl_.Uniform1i(loc(lit, "u_shadows"), shadows ? 1 : 0);
      gl_.Uniform1i(loc(lit, "u_sky_on"), sky ? 1 : 0);
      gl_.Uniform3f(loc(lit, "u_sun_dir"), f(sun_dir.x()), f(sun_dir.y()), f(sun_dir.z()));
      gl_.Uniform3f(loc(lit, "u_sun_colour"), f(sun.colour.r * sun.intensity), f(sun.colour.g * sun.intensity),
                    f(sun.colour.b * sun.intensity));
      gl_.Uniform1f(loc(lit, "u_shadow_texel"), f(shadow_texel));
      gl_.Uniform4f(loc(lit, "u_shadow_bounds"), shadow_bounds[0], shadow_bounds[1], shadow_bounds[2],
                    shadow_bounds[3]);
      gl_.Uniform1f(loc(lit, "u_ambient"), f(scene.ambient));
      setColour(lit, "u_sky_linear", linear(scene.background));
      setLights(lit, others, light_count);
      gl_.Uniform1i(loc(lit, "u_shadow_map"), 0);
      gl_.Uniform1i(loc(lit, "u_sky_map"), 1);
      gl_.Uniform1f(loc(lit, "u_alpha"), 1.0f);
      gl_.Uniform1i(loc(lit, "u_shell"), 0);
      gl_.Uniform1i(loc(lit, "u_face"), 0);
      gl_.Uniform1f(loc(lit, "u_grid_spacing"), 0.0f);
      setColour(lit, "u_grid_linear", linear(fs.grid_colour));
    }
    gl_.ActiveTexture(GL_TEXTURE0);
    gl_.BindTexture(GL_TEXTURE_2D, shadow_tex_);
    gl_.ActiveTexture(GL_TEXTURE1);
    gl_.BindTexture(GL_TEXTURE_2D, sky_tex_);
    gl_.ActiveTexture(GL_TEXTURE0);
    const Rgb& bg = scene.background;
    const Eigen::Matrix4d view = lookAt(camera.eye_m, camera.target_m, camera.up);

    if (camera.lens == Lens::Rectilinear) {
      const double aspect = static_cast<double>(width_) / height_;
      gl_.BindFramebuffer(GL_FRAMEBUFFER, scene_fbo_);
      gl_.Viewport(0, 0, width_, height_);
      clear(bg);
      drawView(perspective(camera.fov_y_rad, aspect, near, far) * view, fs);
    } else {
      drawFisheye(camera, view, near, far, fs, bg);
    }

    Image image = readBack();
    if (scene.overlay) drawOverlay(image, overlayLines(*scene.overlay));
    return image;
  }

 private:
  static constexpr int kSkyMapPx = 512;
  static constexpr int kMaxCubeFacePx = 2048;

  static float f(double v) { return static_cast<float>(v); }

  std::string glString(GLenum name) {
    const auto* s = reinterpret_cast<const char*>(gl_.GetString(name));
    return s != nullptr ? std::string(s) : std::string("unknown");
  }

  GLint loc(GLuint program, const char* name) { return gl_.GetUniformLocation(program, name); }

  void setMatrix(GLuint program, const char* name, const Eigen::Matrix4d& m) {
    const auto a = toGl(m);
    gl_.UniformMatrix4fv(loc(program, name), 1, GL_FALSE, a.data());
  }

  void setColour(GLuint program, const char* name, const Rgb& c) {
    gl_.Uniform3f(loc(program, name), f(c.r), f(c.g), f(c.b));
  }

  void setClip(GLuint program, const std::optional<ClipPlane>& clip) {
    gl_.Uniform1i(loc(program, "u_clip_on"), clip ? 1 : 0);
    if (clip) {
      gl_.Uniform4f(loc(program, "u_clip"), f(clip->normal.x()), f(clip->normal.y()), f(clip->normal.z()),
                    f(clip->offset_m));
    }
  }

  void clear(const Rgb& bg) {
    gl_.ClearColor(f(bg.r), f(bg.g), f(bg.b), 1.0f);
    gl_.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }

  // The first n of `lights` (the program was compiled for n).
  void setLights(GLuint lit, const std::vector<const Light*>& lights, int n) {
    std::array<GLint, kMaxLights> type{};
    std::array<float, 3 * kMaxLights> pos{}, dir{}, col{};
    std::array<float, kMaxLights> range{}, cosine{}, cosine_inner{};
    for (int i = 0; i < n; ++i) {
      const Light& l = *lights[static_cast<std::size_t>(i)];
      const auto k = static_cast<std::size_t>(i);
      type[k] = l.type == LightType::Directional ? 0 : (l.type == LightType::Point ? 1 : 2);
      if (l.type != LightType::Point && (l.direction.norm() < 1e-9 || !l.direction.allFinite())) {
        throw std::invalid_argument("light: direction must be non-zero and finite");
      }
      if (l.type != LightType::Directional && !(l.range_m > 0.0)) {
        throw std::invalid_argument("light: point/spot range must be positive");
      }
      const Eigen::Vector3d d = l.type == LightType::Point ? Eigen::Vector3d::UnitZ() : l.direction.normalized();
      for (int c = 0; c < 3; ++c) {
        const auto j = 3 * k + static_cast<std::size_t>(c);
        pos[j] = f(l.position_m[c]);
        dir[j] = f(d[c]);
      }
      col[3 * k] = f(l.colour.r * l.intensity);
      col[3 * k + 1] = f(l.colour.g * l.intensity);
      col[3 * k + 2] = f(l.colour.b * l.intensity);
      range[k] = f(l.range_m);
      // Full intensity inside half the cone angle, fading to zero at its edge.
      cosine[k] = f(std::cos(l.cone_half_angle_rad));
      cosine_inner[k] = f(std::cos(0.5 * l.cone_half_angle_rad));
    }
    if (n == 0) return;
    gl_.Uniform1iv(loc(lit, "u_light_type"), n, type.data());
    gl_.Uniform3fv(loc(lit, "u_light_pos"), n, pos.data());
    gl_.Uniform3fv(loc(lit, "u_light_dir"), n, dir.data());
    gl_.Uniform3fv(loc(lit, "u_light_colour"), n, col.data());
    gl_.Uniform1fv(loc(lit, "u_light_range"), n, range.data());
    gl_.Uniform1fv(loc(lit, "u_light_cos"), n, cosine.data());
    gl_.Uniform1fv(loc(lit, "u_light_cos_inner"), n, cosine_inner.data());
  }

  // The lit programs for n lights, linked on first use.
  const LitPrograms& litPrograms(int n) {
    LitPrograms& l = lit_[static_cast<std::size_t>(n)];
    if (l.plain == 0) {
      const std::string lights = "#define LIGHTS " + std::to_string(n) + "\n";
      l.plain = link(kLitVertex, kVersion + lights + kLitFragmentBody);
      l.cut = link(kLitVertex, kVersionCut + lights + kLitFragmentBody);
    }
    return l;
  }

  GLuint compile(GLenum type, const std::string& text) {
    const GLuint s = gl_.CreateShader(type);
    const char* source = text.c_str();
    gl_.ShaderSource(s, 1, &source, nullptr);
    gl_.CompileShader(s);
    GLint ok = 0;
    gl_.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (ok == 0) {
      std::array<char, 4096> log{};
      gl_.GetShaderInfoLog(s, static_cast<GLsizei>(log.size()), nullptr, log.data());
      gl_.DeleteShader(s);
      throw std::runtime_error(std::string("renderer: shader compile failed: ") + log.data());
    }
    return s;
  }

  GLuint link(const std::string& vs, const std::string& fs) {
    const GLuint v = compile(GL_VERTEX_SHADER, vs);
    const GLuint fr = compile(GL_FRAGMENT_SHADER, fs);
    const GLuint p = gl_.CreateProgram();
    gl_.AttachShader(p, v);
    gl_.AttachShader(p, fr);
    gl_.LinkProgram(p);
    gl_.DeleteShader(v);
    gl_.DeleteShader(fr);
    GLint ok = 0;
    gl_.GetProgramiv(p, GL_LINK_STATUS, &ok);
    if (ok == 0) {
      std::array<char, 4096> log{};
      gl_.GetProgramInfoLog(p, static_cast<GLsizei>(log.size()), nullptr, log.data());
      gl_.DeleteProgram(p);
      throw std::runtime_error(std::string("renderer: program link failed: ") + log.data());
    }
    return p;
  }

  void createBuffers() {
    gl_.GenVertexArrays(1, &vao_);
    gl_.GenBuffers(1, &vbo_);
    gl_.GenBuffers(1, &ebo_);
    gl_.BindVertexArray(vao_);
    gl_.BindBuffer(GL_ARRAY_BUFFER, vbo_);
    gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
    const auto stride = static_cast<GLsizei>(MeshBuffer::kFloatsPerVertex * sizeof(float));
    for (GLuint a = 0; a < 3; ++a) {
      gl_.EnableVertexAttribArray(a);
      gl_.VertexAttribPointer(a, 3, GL_FLOAT, GL_FALSE, stride,
                              reinterpret_cast<const void*>(static_cast<std::uintptr_t>(3 * a * sizeof(float))));
    }
    gl_.BindVertexArray(0);
    gl_.GenVertexArrays(1, &screen_vao_);
  }

  // A depth texture with comparison sampling, and a framebuffer drawing into it.
  void createDepthMap(int side, GLuint& tex, GLuint& fbo, const char* what) {
    gl_.GenTextures(1, &tex);
    gl_.BindTexture(GL_TEXTURE_2D, tex);
    gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, side, side, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT,
                   nullptr);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    const float border[] = {1.0f, 1.0f, 1.0f, 1.0f};
    gl_.TexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    gl_.GenFramebuffers(1, &fbo);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, tex, 0);
    gl_.DrawBuffer(GL_NONE);
    gl_.ReadBuffer(GL_NONE);
    requireComplete(what);
  }

  void createTargets() {
    GLint max_samples = 1;
    gl_.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
    const double pixels = static_cast<double>(width_) * height_;
    aa_ = options_.antialiasing;
    // Colour + depth samples are 8 bytes each; keep 4x MSAA within 512 MiB.
    if (aa_ == Antialiasing::Msaa4 && (max_samples < 4 || 4.0 * 8.0 * pixels > 536870912.0)) aa_ = Antialiasing::Fxaa;

    // The scene target: multisampled renderbuffers (resolved by a blit), or
    // a colour texture that the FXAA pass samples, or a plain renderbuffer.
    gl_.GenFramebuffers(1, &scene_fbo_);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, scene_fbo_);
    const GLsizei samples = aa_ == Antialiasing::Msaa4 ? 4 : 0;
    if (aa_ == Antialiasing::Fxaa) {
      gl_.GenTextures(1, &scene_colour_tex_);
      gl_.BindTexture(GL_TEXTURE_2D, scene_colour_tex_);
      gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width_, height_, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
      gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
      gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, scene_colour_tex_, 0);
    } else {
      gl_.GenRenderbuffers(1, &scene_colour_rb_);
      gl_.BindRenderbuffer(GL_RENDERBUFFER, scene_colour_rb_);
      gl_.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width_, height_);
      gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, scene_colour_rb_);
    }
    gl_.GenRenderbuffers(1, &scene_depth_);
    gl_.BindRenderbuffer(GL_RENDERBUFFER, scene_depth_);
    gl_.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width_, height_);
    gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, scene_depth_);
    requireComplete("scene");

    gl_.GenFramebuffers(1, &resolve_fbo_);
    gl_.GenRenderbuffers(1, &resolve_colour_);
    gl_.BindRenderbuffer(GL_RENDERBUFFER, resolve_colour_);
    gl_.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width_, height_);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
    gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_colour_);
    requireComplete("resolve");

    if (options_.shadow_map_px < 16 || options_.shadow_map_px > 8192) {
      throw std::invalid_argument("render options: shadow map size must be in 16..8192");
    }
    createDepthMap(options_.shadow_map_px, shadow_tex_, shadow_fbo_, "shadow map");
    createDepthMap(kSkyMapPx, sky_tex_, sky_fbo_, "sky map");
    gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  }

  // The cube map of a fisheye view, n x n per face (re)made when n changes.
  void ensureCube(int n) {
    if (n == cube_px_) return;
    if (cube_fbo_ != 0) {
      gl_.DeleteFramebuffers(1, &cube_fbo_);
      gl_.DeleteRenderbuffers(1, &cube_depth_);
      gl_.DeleteTextures(1, &cube_tex_);
    }
    gl_.GenTextures(1, &cube_tex_);
    gl_.BindTexture(GL_TEXTURE_CUBE_MAP, cube_tex_);
    for (const CubeFace& face : cubeFaces()) {
      gl_.TexImage2D(face.target, 0, GL_RGBA8, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    }
    gl_.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl_.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    for (const GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R}) {
      gl_.TexParameteri(GL_TEXTURE_CUBE_MAP, wrap, GL_CLAMP_TO_EDGE);
    }
    gl_.GenRenderbuffers(1, &cube_depth_);
    gl_.BindRenderbuffer(GL_RENDERBUFFER, cube_depth_);
    gl_.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, n, n);
    gl_.GenFramebuffers(1, &cube_fbo_);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, cube_fbo_);
    gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, cube_depth_);
    gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, cubeFaces()[0].target, cube_tex_, 0);
    requireComplete("fisheye cube face");
    cube_px_ = n;
  }

  void requireComplete(const char* what) {
    const GLenum status = gl_.CheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      throw std::runtime_error(std::string("renderer: ") + what + " framebuffer incomplete (status " +
                               std::to_string(status) + ") at " + std::to_string(width_) + "x" +
                               std::to_string(height_));
    }
  }

  // Every group into one vertex and one index buffer, each copied once, as
  // tessellated (drawn with its base vertex). The buffers keep their storage
  // across frames and grow by half again when too small: a frame sequence's
  // growing robot neither re-allocates them every frame nor gets a
  // concatenated copy of its geometry.
  Ranges upload(const SceneGeometry& geo) {
    std::vector<const MeshBuffer*> groups = {&geo.ground, &geo.obstacles, &geo.robot, &geo.cap_shell};
    for (const auto& g : geo.ghosts) groups.push_back(&g);
    std::size_t vertex_bytes = 0, index_bytes = 0;
    for (const MeshBuffer* m : groups) {
      vertex_bytes += m->vertices.size() * sizeof(float);
      index_bytes += m->indices.size() * sizeof(std::uint32_t);
    }
    gl_.BindVertexArray(vao_);
    gl_.BindBuffer(GL_ARRAY_BUFFER, vbo_);
    reserve(GL_ARRAY_BUFFER, vertex_bytes, vbo_bytes_);
    reserve(GL_ELEMENT_ARRAY_BUFFER, index_bytes, ebo_bytes_);
    std::vector<Range> ranges;
    std::size_t vertex_at = 0, index_at = 0;  // [bytes]
    for (const MeshBuffer* m : groups) {
      constexpr std::size_t kVertexBytes = MeshBuffer::kFloatsPerVertex * sizeof(float);
      ranges.push_back(
          {index_at / sizeof(std::uint32_t), m->indices.size(), static_cast<GLint>(vertex_at / kVertexBytes)});
      const std::size_t vb = m->vertices.size() * sizeof(float), ib = m->indices.size() * sizeof(std::uint32_t);
      if (vb > 0) {
        gl_.BufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(vertex_at), static_cast<GLsizeiptr>(vb),
                          m->vertices.data());
      }
      if (ib > 0) {
        gl_.BufferSubData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLintptr>(index_at), static_cast<GLsizeiptr>(ib),
                          m->indices.data());
      }
      vertex_at += vb;
      index_at += ib;
    }
    Ranges r;
    r.ground = ranges[0];
    r.obstacles = ranges[1];
    r.robot = ranges[2];
    r.cap_shell = ranges[3];
    r.ghosts.assign(ranges.begin() + 4, ranges.end());
    return r;
  }

  void reserve(GLenum target, std::size_t bytes, std::size_t& capacity) {
    if (bytes <= capacity) return;
    capacity = std::max(bytes, capacity + capacity / 2);
    gl_.BufferData(target, static_cast<GLsizeiptr>(capacity), nullptr, GL_DYNAMIC_DRAW);
  }

  void draw(const Range& r) {
    if (r.count == 0) return;
    const auto offset = static_cast<std::uintptr_t>(r.first * sizeof(std::uint32_t));
    gl_.DrawElementsBaseVertex(GL_TRIANGLES, static_cast<GLsizei>(r.count), GL_UNSIGNED_INT,
                               reinterpret_cast<const void*>(offset), r.base_vertex);
  }

  // Depth of what casts shadows and roofs the sky: the robot, and the
  // obstacles unless they are drawn translucent, cut by the clip plane.
  // Within `only` (the whole map when null).
  void drawDepthMap(GLuint fbo, int side, const FrameSetup& fs, const Eigen::Matrix4d& view_proj,
                    const TexelRect* only) {
    gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    gl_.Viewport(0, 0, side, side);
    if (only != nullptr) {
      gl_.Enable(GL_SCISSOR_TEST);
      gl_.Scissor(only->x0, only->y0, only->x1 - only->x0, only->y1 - only->y0);
    } else {
      gl_.Disable(GL_SCISSOR_TEST);
    }
    gl_.DepthMask(GL_TRUE);
    gl_.Clear(GL_DEPTH_BUFFER_BIT);
    gl_.Enable(GL_DEPTH_TEST);
    gl_.DepthFunc(GL_LESS);
    gl_.Disable(GL_CULL_FACE);
    gl_.Enable(GL_POLYGON_OFFSET_FILL);
    gl_.PolygonOffset(1.5f, 2.0f);
    gl_.BindVertexArray(vao_);
    gl_.UseProgram(depth_);
    setMatrix(depth_, "u_light_view_proj", view_proj);
    draw(fs.ranges.robot);
    if (!fs.translucent_obstacles) {
      const GLuint program = fs.clip ? depth_cut_ : depth_;
      gl_.UseProgram(program);
      setMatrix(program, "u_light_view_proj", view_proj);
      if (fs.clip) setClip(program, fs.clip);
      draw(fs.ranges.obstacles);
    }
    gl_.Disable(GL_POLYGON_OFFSET_FILL);
    gl_.Disable(GL_SCISSOR_TEST);
  }

  // One view into the bound framebuffer: the opaque pass, then the
  // translucent one. The lit program's per-frame uniforms are set.
  void drawView(const Eigen::Matrix4d& view_proj, const FrameSetup& fs) {
    gl_.Enable(GL_DEPTH_TEST);
    gl_.DepthFunc(GL_LESS);
    gl_.Disable(GL_CULL_FACE);
    gl_.DepthMask(GL_TRUE);
    gl_.Disable(GL_BLEND);
    gl_.BindVertexArray(vao_);
    for (const GLuint lit : {fs.lit, fs.lit_cut}) {
      gl_.UseProgram(lit);
      setMatrix(lit, "u_view_proj", view_proj);
    }
    gl_.UseProgram(fs.lit);
    if (fs.ranges.ground.count > 0) {
      gl_.Uniform1f(loc(fs.lit, "u_grid_spacing"), f(fs.grid_spacing_m));
      // Slightly behind: a floor laid on the ground (a duct's) hides the grid.
      gl_.Enable(GL_POLYGON_OFFSET_FILL);
      gl_.PolygonOffset(1.0f, 2.0f);
      draw(fs.ranges.ground);
      gl_.Disable(GL_POLYGON_OFFSET_FILL);
      gl_.Uniform1f(loc(fs.lit, "u_grid_spacing"), 0.0f);
      // llvmpipe rasterises a batch of draws once it is flushed: the
      // ground, most of the pixels, is shaded while this thread prepares
      // the robot's many small triangles.
      gl_.Flush();
    }
    draw(fs.ranges.robot);
    if (!fs.translucent_obstacles && !fs.clip) draw(fs.ranges.obstacles);

    gl_.UseProgram(fs.lit_cut);
    if (!fs.translucent_obstacles && fs.clip) {
      setClip(fs.lit_cut, fs.clip);
      draw(fs.ranges.obstacles);
    }
    setClip(fs.lit_cut, std::nullopt);
    const GLint alpha = loc(fs.lit_cut, "u_alpha"), shell = loc(fs.lit_cut, "u_shell");
    const GLint face = loc(fs.lit_cut, "u_face");
    gl_.Enable(GL_BLEND);
    gl_.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    gl_.DepthMask(GL_FALSE);
    // Ghosts sit a little behind the current body where they coincide with
    // it (the proximal body does not move), so the body stays crisp there.
    gl_.Enable(GL_POLYGON_OFFSET_FILL);
    gl_.PolygonOffset(1.0f, 4.0f);
    gl_.Uniform1i(face, 1);
    for (std::size_t i = 0; i < fs.ranges.ghosts.size(); ++i) {
      gl_.Uniform1f(alpha, f(fs.ghost_opacity[i]));
      draw(fs.ranges.ghosts[i]);
    }
    gl_.Disable(GL_POLYGON_OFFSET_FILL);
    const auto shellPass = [&](const Range& r, double opacity, bool thin) {
      gl_.Uniform1f(alpha, f(opacity));
      gl_.Uniform1i(shell, thin ? 1 : 0);
      gl_.Uniform1i(face, -1);
      draw(r);
      gl_.Uniform1i(face, 1);
      draw(r);
    };
    shellPass(fs.ranges.cap_shell, fs.cap_opacity, true);
    if (fs.translucent_obstacles) shellPass(fs.ranges.obstacles, fs.obstacle_opacity, false);
    gl_.Uniform1f(alpha, 1.0f);
    gl_.Uniform1i(shell, 0);
    gl_.Uniform1i(face, 0);
    gl_.DepthMask(GL_TRUE);
    gl_.Disable(GL_BLEND);
  }

  // The cube faces the image needs, scissored to the needed part, then the
  // equidistant remap into the scene target.
  void drawFisheye(const Camera& camera, const Eigen::Matrix4d& view, double near, double far, const FrameSetup& fs,
                   const Rgb& bg) {
    const double focal = 0.5 * width_ / (0.5 * camera.fisheye_fov_rad);  // [px/rad]
    // A face spans 90 degrees: 2 f pixels across match the image's sampling at its centre.
    const int n = std::clamp(static_cast<int>(std::ceil(2.0 * focal)), 16, kMaxCubeFacePx);
    ensureCube(n);
    const auto rects = neededFaceRects(width_, height_, focal, n);
    const Eigen::Matrix4d proj = perspective(0.5 * kPi, 1.0, near, far);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, cube_fbo_);
    gl_.Viewport(0, 0, n, n);
    for (std::size_t i = 0; i < 6; ++i) {
      if (rects[i].empty()) continue;
      const CubeFace& cf = cubeFaces()[i];
      gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, cf.target, cube_tex_, 0);
      const FaceRect& rc = rects[i];
      gl_.Enable(GL_SCISSOR_TEST);
      gl_.Scissor(rc.x0, rc.y0, rc.x1 - rc.x0 + 1, rc.y1 - rc.y0 + 1);
      gl_.DepthMask(GL_TRUE);
      clear(bg);
      Eigen::Matrix4d face = Eigen::Matrix4d::Identity();
      face.block<1, 3>(0, 0) = cf.right.transpose();
      face.block<1, 3>(1, 0) = cf.up.transpose();
      face.block<1, 3>(2, 0) = -cf.forward.transpose();
      drawView(proj * face * view, fs);
    }
    gl_.Disable(GL_SCISSOR_TEST);

    gl_.BindFramebuffer(GL_FRAMEBUFFER, scene_fbo_);
    gl_.Viewport(0, 0, width_, height_);
    gl_.Disable(GL_DEPTH_TEST);
    gl_.Enable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    gl_.UseProgram(fisheye_);
    gl_.ActiveTexture(GL_TEXTURE0);
    gl_.BindTexture(GL_TEXTURE_CUBE_MAP, cube_tex_);
    gl_.Uniform1i(loc(fisheye_, "u_cube"), 0);
    gl_.Uniform2f(loc(fisheye_, "u_centre"), f(0.5 * width_), f(0.5 * height_));
    gl_.Uniform1f(loc(fisheye_, "u_focal"), f(focal));
    gl_.Uniform1f(loc(fisheye_, "u_vignetting"), f(camera.vignetting));
    gl_.BindVertexArray(screen_vao_);
    gl_.DrawArrays(GL_TRIANGLES, 0, 3);
    gl_.BindTexture(GL_TEXTURE_CUBE_MAP, 0);
  }

  // Scene target -> resolve target (blit, or the FXAA pass), then read.
  Image readBack() {
    if (aa_ == Antialiasing::Fxaa) {
      gl_.BindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
      gl_.Viewport(0, 0, width_, height_);
      gl_.Disable(GL_DEPTH_TEST);
      gl_.UseProgram(fxaa_);
      gl_.ActiveTexture(GL_TEXTURE0);
      gl_.BindTexture(GL_TEXTURE_2D, scene_colour_tex_);
      gl_.Uniform1i(loc(fxaa_, "u_src"), 0);
      gl_.Uniform2f(loc(fxaa_, "u_texel"), 1.0f / static_cast<float>(width_), 1.0f / static_cast<float>(height_));
      gl_.BindVertexArray(screen_vao_);
      gl_.DrawArrays(GL_TRIANGLES, 0, 3);
    } else {
      gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, scene_fbo_);
      gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
      gl_.BlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
    // RGBA, the target's own format: Mesa copies it as it is (RGB would be
    // a conversion pass); the alpha is dropped here, with the flip to rows
    // top-down.
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
    gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
    const auto w = static_cast<std::size_t>(width_);
    readback_.resize(w * static_cast<std::size_t>(height_) * 4);
    gl_.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, readback_.data());
    gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
    const GLenum err = gl_.GetError();
    if (err != GL_NO_ERROR) throw std::runtime_error("renderer: GL error " + std::to_string(err) + " in a frame");
    Image image(width_, height_);
    for (int y = 0; y < height_; ++y) {
      const std::uint8_t* src = readback_.data() + static_cast<std::size_t>(height_ - 1 - y) * w * 4;
      std::uint8_t* dst = image.pixel(0, y);
      for (std::size_t x = 0; x < w; ++x) {
        dst[3 * x] = src[4 * x];
        dst[3 * x + 1] = src[4 * x + 1];
        dst[3 * x + 2] = src[4 * x + 2];
      }
    }
    return image;
  }

  std::unique_ptr<GlContext> context_;
  GlApi gl_;
  int width_;
  int height_;
  RenderOptions options_;
  Antialiasing aa_ = Antialiasing::Fxaa;  // as built (Msaa4 may fall back to Fxaa)
  std::string description_;
  std::array<LitPrograms, kMaxLights + 1> lit_{};  // by number of lights
  GLuint depth_ = 0, depth_cut_ = 0, fxaa_ = 0, fisheye_ = 0;
  GLuint vao_ = 0, vbo_ = 0, ebo_ = 0, screen_vao_ = 0;
  std::size_t vbo_bytes_ = 0, ebo_bytes_ = 0;  // storage of vbo_ and ebo_
  std::vector<std::uint8_t> readback_;         // the last frame's RGBA rows, bottom-up
  SceneGeometry geometry_;                     // the last frame's, refilled by the next
  GLuint scene_fbo_ = 0, scene_colour_rb_ = 0, scene_colour_tex_ = 0, scene_depth_ = 0;
  GLuint resolve_fbo_ = 0, resolve_colour_ = 0;
  GLuint shadow_fbo_ = 0, shadow_tex_ = 0;
  GLuint sky_fbo_ = 0, sky_tex_ = 0;
  GLuint cube_fbo_ = 0, cube_tex_ = 0, cube_depth_ = 0;
  int cube_px_ = 0;  // side of the cube map's faces, 0 before the first fisheye frame
};

}  // namespace

Backend parseBackend(std::string_view name) {
  if (name == "osmesa") return Backend::OSMesa;
  if (name == "egl") return Backend::EglSurfaceless;
  throw std::invalid_argument("unknown GL backend '" + std::string(name) + "' (choose osmesa or egl)");
}

const char* backendName(Backend b) { return b == Backend::OSMesa ? "osmesa" : "egl"; }

void checkImageSize(int width_px, int height_px) {
  if (width_px < 1 || height_px < 1 || width_px > kMaxImageSide || height_px > kMaxImageSide) {
    throw std::invalid_argument("image size " + std::to_string(width_px) + "x" + std::to_string(height_px) +
                                " is outside 1.." + std::to_string(kMaxImageSide) + " pixels per side");
  }
}

std::unique_ptr<Renderer> makeRenderer(Backend backend, int width_px, int height_px, RenderOptions options) {
  checkImageSize(width_px, height_px);
  std::unique_ptr<GlContext> context = backend == Backend::OSMesa ? makeOsmesaContext() : makeEglContext();
  return std::make_unique<GlRenderer>(std::move(context), width_px, height_px, options);
}

}  // namespace vine::render
