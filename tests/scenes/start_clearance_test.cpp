// The start-clearance check (scenes/start_clearance.h) judges a mesh by its
// triangles and a box as a solid: outside a box, the two are the same
// distance, so a cube given as a mesh and as a box must get the same verdict
// and the same measured clearance wherever it stands. This holds the mesh
// path, which passes over far triangles unmeasured, to the solid one.
#include <gtest/gtest.h>

#include <string>

#include "scenes/scene_loader.h"
#include "test_util.h"

namespace vine::scenes {
namespace {

using test::formatAll;
using test::TempDir;

// A scene with the competition robot (stub 0.1 m along +x from the base at
// (0, 0, 0.5) m, radius 0.025 m) and one obstacle.
std::string sceneWithCube(const std::string& cube_obstacle) {
  return "kind: scene\nname: clearance\nduration_s: 1\nphysics_step_ms: 1\n"
         "ground: {material: default}\n"
         "robot:\n  preset: competition\n  base: {position_m: [0, 0, 0.5]}\n"
         "obstacles:\n  - " +
         cube_obstacle + "\n";
}

std::string vec(double x, double y, double z) {
  return "[" + std::to_string(x) + ", " + std::to_string(y) + ", " + std::to_string(z) + "]";
}

// The verdict on the cube as a diagnostic's message, without its file mark.
std::string verdict(const TempDir& dir, const std::string& name, const std::string& obstacle) {
  const LoadResult<Scene> r = loadScene(dir.write(name, sceneWithCube(obstacle)));
  if (r.ok()) return "ok";
  const std::string all = formatAll(r.diagnostics);
  return all.substr(all.find("error: "));
}

TEST(StartClearance, CubeAsMeshAndAsBoxAgree) {
  TempDir dir;
  dir.write("assets/cube.obj", test::cubeObj());  // the unit cube [0, 1]^3
  // Centres: beside the stub (a face 1 cm and 3 cm from its axis), an
  // edge along it (8 mm off in y and in z), a face 5 mm and 2 cm beyond its
  // tip, a corner off its tip (6, 4 and 4 mm off).
  const double c = 0.1;  // half the cube
  const struct {
    double x, y, z;
  } centres[] = {{0.05, c + 0.01, 0.5},         {0.05, c + 0.03, 0.5},         {0.05, c + 0.008, 0.5 + c + 0.008},
                 {0.1 + c + 0.005, c - 0.01, 0.5}, {0.1 + c + 0.02, 0.0, 0.5},
                 {0.1 + c + 0.006, c + 0.004, 0.5 + c + 0.004}};
  int refused = 0;
  for (const auto& p : centres) {
    SCOPED_TRACE(vec(p.x, p.y, p.z));
    const std::string box = verdict(dir, "box.yaml", "{name: cube, kind: box, size_m: [0.2, 0.2, 0.2], pose: {position_m: " +
                                                         vec(p.x, p.y, p.z) + "}}");
    const std::string mesh = verdict(dir, "mesh.yaml", "{name: cube, kind: mesh, file: assets/cube.obj, scale: 0.2, pose: "
                                                       "{position_m: " + vec(p.x - c, p.y - c, p.z - c) + "}}");
    EXPECT_EQ(mesh, box);
    if (box == "ok") continue;
    EXPECT_EQ(box.rfind("error: obstacle 'cube' overlaps the robot's start", 0), 0u) << box;
    ++refused;
  }
  EXPECT_EQ(refused, 4);  // all but the 3 cm side and the 2 cm tip are within r/2 = 1.25 cm
}

}  // namespace
}  // namespace vine::scenes
