// Renderer: draws a RenderScene through a Camera into an RGB8 Image, off
// screen. This interface and makeRenderer() are all callers see; the GL
// context, shaders and buffers stay inside sim/render/.
//
// What it draws: lit, shaded geometry (sun + sky fill, up to 8 lights, the
// camera's headlight), shadows from the first directional light (a shadow
// map fitted to the objects, 2x2 bilinear PCF), the sky fill shaded under
// roofs (a depth map from straight above), FXAA or 4x MSAA, the ground with
// a grid for scale, the robot as a swept tube (scene_mesh.h) with its clear
// cap, time-lapse ghosts, and the overlay text. Through the camera's lens
// (rectilinear, or equidistant fisheye through a cube map) and cut-away
// (camera.h), which removes or fades obstacles, never the robot.
//
// Units: pixels for sizes. Ownership: a Renderer owns its GL context and GL
// objects; one thread uses it at a time. Invariant: width and height are in
// [1, kMaxImageSide]; render() returns exactly that size, rows top-down.
// Errors: std::invalid_argument for bad sizes or scene/camera values (the CLI
// maps these to exit code 2), std::runtime_error for GL failures.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "sim/render/camera.h"
#include "sim/render/image.h"
#include "sim/render/render_scene.h"

namespace vine::render {

// 8192 px per side: above the 7680 x 4320 of "8K" figures, and with 4x MSAA
// an 8192 x 8192 frame would need 2 GiB of colour + depth samples, so
// Msaa4 falls back to FXAA above 4096 x 4096 (512 MiB of samples).
inline constexpr int kMaxImageSide = 8192;

enum class Backend { OSMesa, EglSurfaceless };
// "osmesa" | "egl"; throws std::invalid_argument naming the choices.
Backend parseBackend(std::string_view name);
const char* backendName(Backend b);

// Anti-aliasing. On llvmpipe 4x MSAA doubles the frame time at 1280x720
// (bench_render), so FXAA (one full-screen pass on the resolved image) is
// the default; Msaa4 gives cleaner thin edges for single figures.
enum class Antialiasing { None, Fxaa, Msaa4 };

struct RenderOptions {
  bool shadows = true;
  Antialiasing antialiasing = Antialiasing::Fxaa;
  int shadow_map_px = 2048;  // side of the square depth map, 16..8192
};

class Renderer {
 public:
  virtual ~Renderer() = default;
  virtual Image render(const RenderScene& scene, const Camera& camera) = 0;
  virtual int width() const = 0;
  virtual int height() const = 0;
  // GL_RENDERER and GL_VERSION, e.g. "llvmpipe (LLVM 15.0.6, 256 bits) / 4.5 (Core Profile) Mesa 22.3.6".
  virtual std::string description() const = 0;
};

// Throws std::invalid_argument "image size WxH is outside 1..8192 per side"
// before creating any context.
void checkImageSize(int width_px, int height_px);
std::unique_ptr<Renderer> makeRenderer(Backend backend, int width_px, int height_px, RenderOptions options = {});

}  // namespace vine::render
