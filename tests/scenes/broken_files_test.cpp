// Broken input: each file below is written into a scratch directory and
// must produce exactly the listed `file:line:col: error: message` lines.
// Line and column of each expectation are those of the text deliberately
// broken in that file (1-based, counted in the raw strings below).
#include <gtest/gtest.h>

#include "scenes/robot.h"
#include "scenes/scene_loader.h"
#include "scenes/validate.h"
#include "scenes/yaml_document.h"
#include "test_util.h"

namespace vine::scenes {
namespace {

using test::TempDir;

struct BrokenCase {
  const char* name;
  std::string text;                    // scene.yaml content
  std::vector<std::string> expected;   // formatted diagnostics, "<scene>" replaced by the path
};

// Lines 1-8 of every case; obstacles follow from line 9.
const std::string kHead =
    "kind: scene\n"                                  // 1
    "name: broken\n"                                 // 2
    "duration_s: 10\n"                               // 3
    "physics_step_s: 0.001\n"                        // 4
    "ground: {material: default}\n"                  // 5
    "robot:\n"                                       // 6
    "  preset: competition\n"                        // 7
    "  base: {position_m: [0, 0, 0.05]}\n";          // 8

std::vector<BrokenCase> cases() {
  return {
      {"syntax_error",
       kHead + "obstacles:\n"                        // 9
               "  - name: [block\n"                  // 10: unclosed flow sequence
               "    kind: box\n",
       // yaml-cpp reports where it notices: the ':' of the next line's mapping.
       {"<scene>:11:9: error: YAML syntax: end of sequence flow not found"}},
      {"unknown_key",
       kHead + "obstacles:\n"
               "  - name: block\n"                   // 10
               "    kind: box\n"                     // 11
               "    size_m: [0.1, 0.1, 0.1]\n"       // 12
               "    colour: red\n",                  // 13, key at col 5
       {"<scene>:13:5: error: obstacle 'block': unknown key 'colour'"}},
      {"unknown_key_hint",
       kHead + "obstacles:\n"
               "  - name: block\n"
               "    kind: box\n"
               "    size_m: [0.1, 0.1, 0.1]\n"
               "    materail: default\n",            // 13: misspelt
       {"<scene>:13:5: error: obstacle 'block': unknown key 'materail' (did you mean 'material'?)"}},
      {"unknown_kind",
       kHead + "obstacles:\n"
               "  - name: block\n"
               "    kind: pyramid\n"                 // 11, value at col 11
               "    size_m: [0.1, 0.1, 0.1]\n",      // not judged without a kind
       {"<scene>:11:11: error: obstacle 'block': 'kind' must be one of box, cylinder, sphere, plane, mesh, "
        "aperture_wall, stairs, cylinder_field, terrain_patch, duct, got 'pyramid'"}},
      {"wrong_type",
       "kind: scene\n"
       "name: broken\n"
       "duration_s: fast\n"                          // 3, value at col 13
       "physics_step_s: 0.001\n"
       "ground: {material: default}\n"
       "robot:\n"
       "  preset: competition\n"
       "  base: {position_m: [0, 0, 0.05]}\n",
       {"<scene>:3:13: error: scene: 'duration_s' must be a number, got 'fast'"}},
      {"negative_size",
       kHead + "obstacles:\n"
               "  - name: post\n"
               "    kind: cylinder\n"
               "    radius_cm: -2\n"                 // 12, value at col 16
               "    height_m: 0.3\n",
       {"<scene>:12:16: error: obstacle 'post': 'radius_cm' must be > 0 cm, got -2"}},
      {"missing_mesh",
       kHead + "obstacles:\n"
               "  - name: rock\n"
               "    kind: mesh\n"
               "    file: assets/nope.obj\n",        // 12, value at col 11
       {"<scene>:12:11: error: obstacle 'rock': mesh file not found: 'assets/nope.obj'"}},
      {"mesh_outside_roots",
       kHead + "obstacles:\n"
               "  - name: rock\n"
               "    kind: mesh\n"
               "    file: ../outside/cube.obj\n",    // 12
       {"<scene>:12:11: error: obstacle 'rock': mesh '../outside/cube.obj' is outside the asset roots (<dir>/case, "
        "<dir>/case/assets)"}},
      {"aperture_wider_than_wall",
       kHead + "obstacles:\n"
               "  - name: aperture\n"
               "    kind: aperture_wall\n"
               "    wall_width_m: 0.3\n"
               "    wall_height_m: 0.5\n"
               "    thickness_m: 0.02\n"
               "    side_m: 0.4\n"                   // 15, value at col 13
               "    center_height_m: 0.1\n",         // 16, value at col 22
       {"<scene>:15:13: error: obstacle 'aperture': aperture side 0.4 m is not smaller than the wall width 0.3 m",
        "<scene>:16:22: error: obstacle 'aperture': the hole (centre 0.1 m, side 0.4 m) must lie inside the wall "
        "(height 0.5 m)"}},
      {"pressure_above_max",
       "kind: scene\n"
       "name: broken\n"
       "duration_s: 10\n"
       "physics_step_s: 0.001\n"
       "ground: {material: default}\n"
       "robot:\n"
       "  preset: competition\n"
       "  base: {position_m: [0, 0, 0.05]}\n"
       "  controller:\n"                             // 9, mapping value starts at 10:5
       "    p_max_body_kpa: 20\n",
       {"<scene>:10:5: error: robot controller: p_max_body (20 kPa) is above the body's pressure_max (14 kPa)"}},
      {"several_problems_at_once",
       "kind: scene\n"
       "name: broken\n"
       "duration_s: -1\n"                            // 3:13
       "physics_step_s: 0.001\n"
       "ground: {material: lava}\n"                  // 5:20
       "robot:\n"
       "  preset: competition\n"
       "  base: {position_m: [0, 0, 0.05]}\n"
       "gravity: 9.81\n",                            // 9:1
       {"<scene>:3:13: error: scene: 'duration_s' must be > 0 s, got -1",
        "<scene>:5:20: error: ground: unknown material 'lava' (defined: default)",
        "<scene>:9:1: error: scene: unknown key 'gravity'"}},
      {"empty_file", "", {"<scene>:1:1: error: file is empty"}},
      {"comments_only", "# nothing here\n", {"<scene>:1:1: error: file has no YAML content"}},
      {"binary_garbage", std::string("\x7f" "ELF\x02\x01\x01\0\0\0", 10),
       {"<scene>:1:1: error: file is not UTF-8 text (binary data?)"}},
  };
}

void replaceAll(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) s.replace(p, from.size(), to);
}

TEST(BrokenFiles, EachGivesItsDiagnosticsAndNoScene) {
  for (const BrokenCase& c : cases()) {
    SCOPED_TRACE(c.name);
    TempDir dir;
    dir.write("case/assets/cube.obj", test::cubeObj());
    dir.write("outside/cube.obj", test::cubeObj());
    const std::string path = dir.write("case/scene.yaml", c.text);
    const LoadResult<Scene> r = loadScene(path);
    EXPECT_FALSE(r.value.has_value());
    std::vector<std::string> got;
    for (const Diagnostic& d : r.diagnostics) got.push_back(formatDiagnostic(d));
    std::vector<std::string> want;
    for (std::string e : c.expected) {
      replaceAll(e, "<scene>", path);
      replaceAll(e, "<dir>", std::filesystem::canonical(dir.path()).string());
      want.push_back(e);
    }
    EXPECT_EQ(got, want);
    // validate sees the same problems.
    EXPECT_EQ(validateFile(path).diagnostics.size(), r.diagnostics.size());
  }
}

TEST(BrokenFiles, MissingSceneFile) {
  const LoadResult<Scene> r = loadScene("/nonexistent/scene.yaml");
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(formatDiagnostic(r.diagnostics[0]), "/nonexistent/scene.yaml:1:1: error: cannot open file");
}

TEST(BrokenFiles, MissingReferencedRobotAndTeleop) {
  TempDir dir;
  const std::string path = dir.write("scene.yaml",
                                     "kind: scene\n"
                                     "name: refs\n"
                                     "duration_s: 10\n"
                                     "physics_step_s: 0.001\n"
                                     "ground: {}\n"
                                     "robot:\n"
                                     "  file: robots/none.yaml\n"     // 7:9
                                     "  base: {}\n"
                                     "teleop: teleop/none.yaml\n");   // 9:9
  const LoadResult<Scene> r = loadScene(path);
  ASSERT_EQ(r.diagnostics.size(), 2u) << test::formatAll(r.diagnostics);
  EXPECT_EQ(formatDiagnostic(r.diagnostics[0]), path + ":7:9: error: scene robot: cannot open robot file 'robots/none.yaml'");
  EXPECT_EQ(formatDiagnostic(r.diagnostics[1]), path + ":9:9: error: scene: cannot open teleop file 'teleop/none.yaml'");
}

TEST(BrokenFiles, ErrorsInsideAReferencedRobotFilePointIntoIt) {
  TempDir dir;
  const std::string robot = dir.write("robot.yaml",
                                      "kind: robot\n"
                                      "preset: archaeology\n"
                                      "body:\n"
                                      "  radius_m: 0.01\n");  // actuators (r = 1.85 cm) no longer fit
  const LoadResult<RobotConfig> r = loadRobot(robot);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(formatDiagnostic(r.diagnostics[0]),
            robot + ":1:1: error: robot body: actuator_radius_m must be in (0, body_radius_m)");
}

// Nested aliases expand into copies; a file that would expand past 10^5
// nodes is refused at once (ten levels of ten aliases: 10^10 nodes).
TEST(BrokenFiles, AliasBombIsRefused) {
  std::string text = "l0: &l0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int level = 1; level < 10; ++level) {
    const std::string prev = "*l" + std::to_string(level - 1);
    text += "l" + std::to_string(level) + ": &l" + std::to_string(level) + " [" + prev;
    for (int k = 1; k < 10; ++k) text += ", " + prev;
    text += "]\n";
  }
  const LoadResult<Node> doc = parseYamlText("bomb.yaml", text);
  EXPECT_EQ(test::formatAll(doc.diagnostics),
            "bomb.yaml:1:1: error: file expands to more than 100000 YAML nodes (nested aliases?)\n");
}

}  // namespace
}  // namespace vine::scenes
