// `vinesim render` (SPEC "CLI"): PNG figures of a scene's run, off-screen.
// The states come from one run: either a replay made here (each scene
// simulated once per command, whatever the number of views) or, with
// --run DIR, the states a `vinesim run --render` kept (no replay at all).
//
// What it draws:
//   frames      one PNG per camera and time (--camera NAME[@WHEN], --at WHEN,
//               --every S); WHEN is a time [s], `end`, or `obstacle:NAME[+S]`
//               (the run's own pass time of that obstacle, plus S seconds);
//   --fps F     a frame sequence (and --video FILE.mp4 through ffmpeg);
//   --panel     one labelled multi-view figure: the given views, or by default
//               the overview, a close-up of each named or scored obstacle at
//               its pass, and the tip camera;
//   --timelapse one image with the body at every chosen time, older fainter.
// --cutaway MODE and --lens LENS change every view but the tip camera's
// cut-away (it sits inside the cap). Rendering reads the captured state only.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "scenes/scene.h"
#include "sim/run/render_record.h"

namespace vine::cli {

struct RenderCommandOptions {
  std::string scene;
  std::string teleop;               // --teleop FILE ("" = the scene's)
  std::string run_dir;              // --run DIR: draw from DIR/render_states.bin, no replay
  std::vector<std::string> at;      // --at WHEN (repeatable)
  double every_s = 0.0;             // --every S: also every S seconds from 0 (0 = off)
  double fps = 0.0;                 // --fps F (0 = off)
  std::vector<std::string> cameras; // --camera NAME[@WHEN] (repeatable; default overview)
  std::string size = "1280x720";    // --size WxH (a panel's cell with --panel)
  std::string out;                  // --out PATH: a .png for one image, else a directory
  std::string video;                // --video FILE.mp4
  std::vector<std::string> sets;    // --set PATH=VALUE
  std::optional<double> duration_s;  // --duration [s] (none: the scene's, or the last --at)
  std::string backend = "osmesa";   // --gl osmesa|egl
  std::string cutaway;              // --cutaway none|roof[:H]|translucent[:OPACITY]|section[:PX,PY,PZ,NX,NY,NZ]
  std::string lens;                 // --lens rectilinear|fisheye ("" = each camera's own)
  bool panel = false;               // --panel
  bool timelapse = false;           // --timelapse
  int columns = 0;                  // --columns: panel cells per row (0: automatic)
  bool overlay = false;             // --overlay
  bool quiet = false;
};

int renderScene(const RenderCommandOptions& options);

// What `vinesim run --render` writes after its run into out_dir:
// render_states.bin (the record), footprint.csv (plan-view obstacle
// outlines at their initial poses) and, with draw_overview (not after a
// failed run), overview.png (the overview camera at the end, with the
// overlay). Returns the exit code (0, 2 when a file cannot be written, 3
// when rendering fails).
int writeRunRenderOutputs(const scenes::Scene& scene, const sim::RenderRecord& record, const std::string& out_dir,
                          bool draw_overview, bool quiet);

}  // namespace vine::cli
