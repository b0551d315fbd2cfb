// `vinesim render` (SPEC "CLI"): replays a scene and renders PNG frames
// off-screen at chosen times (--at) or at a frame rate (--fps), from a named
// scene camera or a built-in one (auto, overview, tip), optionally encoding
// them to video through ffmpeg. Rendering reads the captured state only.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace vine::cli {

struct RenderCommandOptions {
  std::string scene;
  std::string teleop;               // --teleop FILE ("" = the scene's)
  std::vector<double> at_s;         // --at T (repeatable)
  double fps = 0.0;                 // --fps F (0 = off)
  std::string camera = "overview";  // --camera NAME
  std::string size = "1280x720";    // --size WxH
  std::string out;                  // --out PATH: a .png for one frame, else a directory
  std::string video;                // --video FILE.mp4
  std::vector<std::string> sets;    // --set PATH=VALUE
  std::optional<double> duration_s;  // --duration [s] (none: the scene's, or the last --at)
  std::string backend = "osmesa";   // --gl osmesa|egl
  bool overlay = false;             // --overlay
  bool quiet = false;
};

int renderScene(const RenderCommandOptions& options);

}  // namespace vine::cli
