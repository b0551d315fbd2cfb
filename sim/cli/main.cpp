// vinesim: the command-line front end (SPEC "CLI"). Parses arguments with
// CLI11 and dispatches to one function per command. Exit codes follow the
// SPEC: 0 finished, 1 regression miss, 2 bad input, 3 diverged or internal.
#include "scenes/build_info.h"
#include "sim/cli/bench_command.h"
#include "sim/cli/demo_controller.h"
#include "sim/cli/fit_command.h"
#include "sim/cli/regress_command.h"
#include "sim/cli/render_command.h"
#include "sim/cli/run_command.h"
#include "sim/cli/sweep_command.h"
#include "sim/build_info.h"

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <cstdint>
#include <cstdio>
#include <exception>

namespace {

constexpr int kExitBadInput = 2;
constexpr int kExitInternal = 3;

void printVersion() {
  const auto p = vine::sim::physicsBuildInfo();
  const auto s = vine::scenes::sceneBuildInfo();
  fmt::print("vinesim {}\n", VINESIM_VERSION);
  fmt::print("  Bullet {} ({} precision)\n", p.bullet_version,
             p.bullet_double_precision ? "double" : "single");
  fmt::print("  SUNDIALS {}\n", p.sundials_version);
  fmt::print("  Eigen {}\n", p.eigen_version);
  fmt::print("  assimp {}\n", s.assimp_version);
  fmt::print("  yaml-cpp {}\n", s.yaml_cpp_version);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vinesim: a physics simulator and digital twin of the everting vine robot"};
  app.set_version_flag("--version", [] {
    printVersion();
    return std::string{};
  });
  app.require_subcommand(0, 1);

  vine::cli::RunOptions run;
  CLI::App* run_cmd = app.add_subcommand("run", "Simulate a scene headless; writes summary.json and trajectory.csv");
  run_cmd->add_option("scene", run.scene, "Scene file (YAML)")->required();
  run_cmd->add_option("--robot", run.robot, "Robot preset (competition, archaeology) or robot file");
  run_cmd->add_option("--teleop", run.teleop, "Teleop script (YAML) or recorded log (CSV)");
  run_cmd->add_option("--duration", run.duration_s, "Simulated time [s] (default: the scene's)");
  run_cmd->add_option("--out", run.out_dir, "Output directory (default: out/<scene name>)");
  run_cmd->add_option("--set", run.sets, "Override a scalar: PATH=VALUE (repeatable)");
  run_cmd->add_option("--record", run.record, "Write the controller's raw readings as a replayable CSV log");
  run_cmd->add_option("--inputs", run.inputs,
                      "Measured-input log (CSV: t_s, p_body_kpa, [p_act1..3_kpa], [motor_u_v | motor_omega_radps]): "
                      "prescribed pressures and spool drive instead of the regulators and motor (default duration: "
                      "the log's)");
  run_cmd->add_flag("--quiet", run.quiet, "No progress bar and no table");
  run_cmd->add_flag("--render", run.render,
                    "Keep states for figures (DIR/render_states.bin, for `render --run DIR`), draw DIR/overview.png");
  run_cmd->add_option("--render-rate", run.render_rate_hz, "States kept per simulated second with --render (default 10)")
      ->check(CLI::Range(0.01, 1000.0));

  std::vector<std::string> validate_files;
  CLI::App* validate_cmd =
      app.add_subcommand("validate", "Check scene, robot, teleop, case and sweep files without running them");
  validate_cmd->add_option("files", validate_files, "Files to check")->required();

  vine::cli::RegressOptions regress;
  CLI::App* regress_cmd = app.add_subcommand(
      "regress", "Run regression cases and compare their metrics with the golden values (exit 1 on any miss)");
  regress_cmd->add_option("cases", regress.cases, "Case file (YAML, kind: cases)")->required();
  regress_cmd->add_flag("--update", regress.update,
                        "Rewrite the golden values in place (comments and order kept) and store reference tip paths");
  regress_cmd->add_option("--junit", regress.junit, "JUnit XML report (default: <cases>.junit.xml next to the file)");
  regress_cmd->add_option("--jobs", regress.jobs, "Cases run at once (threads)")->check(CLI::Range(1U, 1024U));
  regress_cmd->add_flag("--quiet", regress.quiet, "Print only misses and the last line");

  vine::cli::SweepOptions sweep;
  CLI::App* sweep_cmd =
      app.add_subcommand("sweep", "Run a grid or list of overrides in parallel; per-run summaries and combined tables");
  sweep_cmd->add_option("sweep", sweep.sweep, "Sweep file (YAML, kind: sweep)")->required();
  sweep_cmd->add_option("--out", sweep.out_dir, "Output directory")->required();
  sweep_cmd->add_option("--jobs", sweep.jobs, "Worker threads (default: all hardware threads)")
      ->check(CLI::Range(1U, 1024U));
  sweep_cmd->add_option("--shard", sweep.shard, "Run only slice I of N (0-based I), e.g. $SLURM_ARRAY_TASK_ID/4");
  sweep_cmd->add_option("--sample", sweep.sample, "Run K runs drawn at random (seeded) from the sweep")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1000000}));
  sweep_cmd->add_option("--seed", sweep.seed, "Seed of --sample (default 1)");
  sweep_cmd->add_flag("--quiet", sweep.quiet, "No progress lines");

  vine::cli::RenderCommandOptions render;
  CLI::App* render_cmd = app.add_subcommand("render", "Render PNG figures of a scene's run off-screen (OSMesa)");
  render_cmd->add_option("scene", render.scene, "Scene file (YAML)")->required();
  render_cmd->add_option("--run", render.run_dir,
                         "Draw from the states of `vinesim run --render --out DIR` instead of replaying");
  render_cmd->add_option("--teleop", render.teleop, "Teleop script (YAML) or recorded log (CSV)");
  render_cmd->add_option("--at", render.at,
                         "When: a simulated time [s], 'end', or 'obstacle:NAME[+S]' (its pass, plus S s); repeatable");
  render_cmd->add_option("--every", render.every_s, "Also every S simulated seconds from 0");
  render_cmd->add_option("--fps", render.fps, "Render a frame sequence at this rate [1/s]");
  render_cmd->add_option("--camera", render.cameras,
                         "Camera NAME[@WHEN]: a named view of the scene, auto, overview, tip, or an obstacle's name "
                         "(a close-up); repeatable (default overview)");
  render_cmd->add_option("--size", render.size,
                         "Image size WxH in pixels, a panel's cell with --panel (default 1280x720, at most 8192 a side)");
  render_cmd->add_option("--out", render.out, "A .png file for one image, else a directory for the frames")
      ->required();
  render_cmd->add_flag("--panel", render.panel,
                       "One labelled figure of the views (default: overview, each obstacle at its pass, tip camera)");
  render_cmd->add_option("--columns", render.columns, "Panel cells per row (default: automatic)");
  render_cmd->add_flag("--timelapse", render.timelapse, "One image with the body at every --at / --every time, older fainter");
  render_cmd->add_option("--cutaway", render.cutaway,
                         "See into enclosed scenes: none, roof[:HEIGHT_M], translucent[:OPACITY], "
                         "section[:PX,PY,PZ,NX,NY,NZ] (not the tip camera's)");
  render_cmd->add_option("--lens", render.lens, "rectilinear or fisheye (default: fisheye for the tip camera only)");
  render_cmd->add_option("--video", render.video, "Also encode the frames to this video through ffmpeg");
  render_cmd->add_option("--duration", render.duration_s, "Simulated time [s] (default: the scene's or the last --at)");
  render_cmd->add_option("--set", render.sets, "Override a scalar: PATH=VALUE (repeatable)");
  render_cmd->add_option("--gl", render.backend, "GL backend: osmesa (default) or egl (surfaceless)");
  render_cmd->add_flag("--overlay", render.overlay, "Draw time, length, pressures and obstacle states");
  render_cmd->add_flag("--quiet", render.quiet, "Print nothing but errors");

  vine::cli::BenchOptions bench;
  CLI::App* bench_cmd = app.add_subcommand(
      "bench", "Step rate of a scene and where the time goes; or --compare two JSON reports");
  bench_cmd->add_option("scene", bench.scene, "Scene file (YAML)");
  bench_cmd->add_option("--robot", bench.robot, "Robot preset (competition, archaeology) or robot file");
  bench_cmd->add_option("--teleop", bench.teleop, "Teleop script (YAML) or recorded log (CSV)");
  bench_cmd->add_option("--set", bench.sets, "Override a scalar: PATH=VALUE (repeatable)");
  bench_cmd->add_option("--duration", bench.duration_s, "Simulated time per repeat [s] (default: the scene's)");
  bench_cmd->add_option("--repeat", bench.repeats, "Runs of the scene; rates are given as min / median / max")
      ->check(CLI::Range(1, 1000));
  bench_cmd->add_option("--json", bench.json, "Write the report as JSON (docs/outputs.md)");
  bench_cmd->add_option("--plot", bench.plot, "Cost-over-time plot (default: out/<scene name>/bench_cost.png)");
  bench_cmd->add_flag_function("--no-baseline", [&](std::int64_t) { bench.baseline = false; },
                               "Skip the bare Bullet chain baseline (halves the time on large bodies)");
  bench_cmd->add_option("--compare", bench.compare, "Print the ratios B / A of two JSON reports: A.json B.json")
      ->expected(2);
  bench_cmd->add_flag("--quiet", bench.quiet, "No progress line");

  vine::cli::FitOptions fit;
  CLI::App* fit_cmd = app.add_subcommand(
      "fit", "Fit robot-file parameters to measured logs (Ceres); writes fit.json and a fitted robot file");
  fit_cmd->add_option("fit", fit.fit, "Fit file (YAML, kind: fit)")->required();
  fit_cmd->add_option("--out", fit.out_dir, "Output directory (default: out/fit/<fit name>)");
  fit_cmd->add_option("--jobs", fit.jobs, "Twin runs at once (threads, default 2)")->check(CLI::Range(1U, 1024U));
  fit_cmd->add_flag("--quiet", fit.quiet, "No progress lines and no table");

  vine::cli::DemoOptions demo;
  CLI::App* demo_cmd = app.add_subcommand(
      "demo-controller", "Run the paper's controller in closed loop on the twin (flat floor, scripted operator)");
  demo_cmd->add_option("--robot", demo.robot, "Robot preset: competition or archaeology")
      ->check(CLI::IsMember({"competition", "archaeology"}));
  demo_cmd->add_option("--duration", demo.duration_s, "Simulated time [s]")->check(CLI::Range(0.001, 600.0));
  demo_cmd->add_option("--out", demo.out_csv, "Trajectory CSV to write");
  demo_cmd->add_flag("--quiet", demo.quiet, "Print nothing but errors");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForVersion&) {
    return 0;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    // SPEC: bad usage is bad input, exit code 2, on stderr.
    std::fprintf(stderr, "vinesim: error: %s\n", e.what());
    std::fprintf(stderr, "Run with --help for more information.\n");
    return kExitBadInput;
  }
  try {
    if (*run_cmd) return vine::cli::runScene(run, VINESIM_VERSION);
    if (*validate_cmd) return vine::cli::validateFiles(validate_files);
    if (*regress_cmd) return vine::cli::regressCases(regress, VINESIM_VERSION);
    if (*sweep_cmd) return vine::cli::sweepRuns(sweep, VINESIM_VERSION);
    if (*render_cmd) return vine::cli::renderScene(render);
    if (*demo_cmd) return vine::cli::runControllerDemo(demo);
    if (*fit_cmd) return vine::cli::fitCommand(fit, VINESIM_VERSION);
    if (*bench_cmd) {
      if (bench.compare.empty() == bench.scene.empty()) {
        std::fprintf(stderr, "bench:1:1: error: give either a scene or --compare A.json B.json\n");
        return kExitBadInput;
      }
      if (!bench.compare.empty()) return vine::cli::compareBench(bench.compare[0], bench.compare[1]);
      return vine::cli::benchScene(bench, VINESIM_VERSION, VINESIM_BUILD_TYPE);
    }
    std::fputs(app.help().c_str(), stdout);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vinesim: internal error: %s\n", e.what());
    return kExitInternal;
  }
}
