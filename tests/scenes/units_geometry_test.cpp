// Unit suffixes (_cm, _mm, _kpa, _deg, _g, _ms) convert to SI; compound
// obstacles expand into the boxes their parameters describe; poses and
// meshes through assimp (OBJ, STL, PLY, glTF).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "scenes/mesh.h"
#include "scenes/robot.h"
#include "scenes/scene_loader.h"
#include "test_util.h"

namespace vine::scenes {
namespace {

using test::formatAll;
using test::TempDir;

// The robot starts 1.5 m to the side of the obstacles the tests place at the origin.
std::string scene(const std::string& obstacles) {
  return "kind: scene\nname: units\nduration_ms: 2500\nphysics_step_ms: 1\ncontrol_period_ms: 10\n"
         "ground: {height_mm: -5}\n"
         "robot:\n  preset: competition\n  base: {position_cm: [10, -150, 4], yaw_deg: 90}\n"
         "  body: {pressure_max_kpa: 12.5}\n"
         "obstacles:\n" +
         obstacles;
}

TEST(Units, SuffixesConvertToSi) {
  TempDir dir;
  const std::string path = dir.write("s.yaml", scene("  - {name: c, kind: cylinder, radius_mm: 32.5, height_cm: 26, mass_g: 100}\n"));
  const LoadResult<Scene> r = loadScene(path);
  ASSERT_TRUE(r.ok()) << formatAll(r.diagnostics);
  const Scene& s = *r.value;
  EXPECT_DOUBLE_EQ(s.duration_s, 2.5);
  EXPECT_DOUBLE_EQ(s.physics_step_s, 0.001);
  EXPECT_DOUBLE_EQ(s.control_period_s, 0.01);
  EXPECT_DOUBLE_EQ(s.robot.controller.dt_s, 0.01);  // the scene's period is the controller's
  EXPECT_DOUBLE_EQ(s.ground.height_m, -0.005);
  EXPECT_DOUBLE_EQ(s.robot_base.position_m.x(), 0.1);
  EXPECT_DOUBLE_EQ(s.robot.body.pressure_max_pa, 12500.0);
  // yaw 90 deg: base +x points along world +y.
  const Eigen::Vector3d x = s.robot_base.orientation * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(x.y(), 1.0, 1e-15);
  const auto& cyl = std::get<CylinderShape>(s.obstacles[0].bodies[0].shape);
  EXPECT_DOUBLE_EQ(cyl.radius_m, 0.0325);
  EXPECT_DOUBLE_EQ(cyl.height_m, 0.26);
  EXPECT_DOUBLE_EQ(s.obstacles[0].bodies[0].mass_kg, 0.1);
}

TEST(Units, SameQuantityTwiceAndBadPeriods) {
  TempDir dir;
  const std::string path =
      dir.write("s.yaml", scene("  - {name: c, kind: sphere, radius_m: 0.1, radius_cm: 10}\n") + "physics_step_ms: 3\n");
  const LoadResult<Scene> r = loadScene(path);
  // physics_step given twice (ms, ms) is a duplicate key; the sphere's radius twice in two units.
  const std::string all = formatAll(r.diagnostics);
  EXPECT_NE(all.find("duplicate key 'physics_step_ms'"), std::string::npos) << all;
  TempDir dir2;
  const std::string p2 = dir2.write("s.yaml",
                                    "kind: scene\nname: u\nduration_s: 1\nphysics_step_ms: 3\ncontrol_period_ms: 10\n"
                                    "ground: {}\nrobot: {preset: competition, base: {}}\n"
                                    "obstacles:\n  - {name: c, kind: sphere, radius_m: 0.1, radius_cm: 10}\n");
  EXPECT_EQ(formatAll(loadScene(p2).diagnostics),
            p2 + ":5:20: error: scene: control period 0.01 s must be a whole multiple of the physics step 0.003 s\n" +
                p2 + ":9:55: error: obstacle 'c': 'radius' given twice ('radius_m' and 'radius_cm'); keep one\n");
}

TEST(Geometry, StairsAndCylinderField) {
  TempDir dir;
  const std::string path = dir.write(
      "s.yaml", scene("  - {name: st, kind: stairs, steps: 3, rise_cm: 5, run_cm: 30, width_m: 1, landing_m: 0.5}\n"
                      "  - {name: cf, kind: cylinder_field, pose: {position_m: [2, 0, 0]}, rows: 2, columns: 3,"
                      " spacing_x_m: 0.2, spacing_y_m: 0.2, stagger: true, diameter_cm: 6, height_cm: 25, mass_g: 80,"
                      " pass: {}}\n"));
  const LoadResult<Scene> r = loadScene(path);
  ASSERT_TRUE(r.ok()) << formatAll(r.diagnostics);
  // Symmetric stairs, 3 steps, run 0.3, landing 0.5: total length 2*2*0.3 + 0.5 = 1.7 m.
  // Slab 1 spans the whole 1.7 m at z 0..0.05; slab 3 spans 0.6..1.1 at z 0.10..0.15.
  const auto& st = r.value->obstacles[0].bodies;
  ASSERT_EQ(st.size(), 3u);
  EXPECT_NEAR(std::get<BoxShape>(st[0].shape).size_m.x(), 1.7, 1e-12);
  EXPECT_NEAR(std::get<BoxShape>(st[2].shape).size_m.x(), 0.5, 1e-12);
  EXPECT_NEAR(st[2].pose.position_m.x(), 0.85, 1e-12);
  EXPECT_NEAR(st[2].pose.position_m.z(), 0.125, 1e-12);
  // Cylinder field: row 1 shifted by spacing_y/2; columns centred on y = 0.
  const Obstacle& cf = r.value->obstacles[1];
  ASSERT_EQ(cf.bodies.size(), 6u);
  EXPECT_NEAR(cf.bodies[0].pose.position_m.y(), -0.2, 1e-12);
  EXPECT_NEAR(cf.bodies[3].pose.position_m.y(), -0.1, 1e-12);
  EXPECT_NEAR(cf.bodies[3].pose.position_m.x(), 2.2, 1e-12);
  EXPECT_NEAR(cf.bodies[3].pose.position_m.z(), 0.125, 1e-12);  // standing on the floor
  // Default gate: beyond the last row's far side, 2 + 0.2 + 0.03.
  EXPECT_NEAR(cf.pass->gate.point_m.x(), 2.23, 1e-12);
}

TEST(Geometry, OverlappingCylindersAreRefused) {
  TempDir dir;
  const std::string path = dir.write(
      "s.yaml", scene("  - {name: cf, kind: cylinder_field, rows: 2, columns: 2, spacing_x_m: 0.05,"
                      " spacing_y_m: 0.2, diameter_cm: 6, height_cm: 25, mass_g: 80}\n"));
  const std::string all = formatAll(loadScene(path).diagnostics);
  EXPECT_NE(all.find("cylinders of diameter 0.06 m overlap (nearest centres 0.05 m apart)"), std::string::npos) << all;
}

TEST(Meshes, FourFormatsGiveTheSameCube) {
  TempDir dir;
  // The same unit cube (8 vertices, 12 triangles) written in each format.
  const std::string obj = dir.write("assets/c.obj", test::cubeObj());
  std::string stl = "solid c\n";
  const int f[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                        {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  const double v[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  for (const auto& t : f) {
    stl += "facet normal 0 0 0\nouter loop\n";
    for (int k = 0; k < 3; ++k) {
      stl += "vertex " + std::to_string(v[t[k]][0]) + " " + std::to_string(v[t[k]][1]) + " " + std::to_string(v[t[k]][2]) + "\n";
    }
    stl += "endloop\nendfacet\n";
  }
  stl += "endsolid c\n";
  const std::string stl_path = dir.write("assets/c.stl", stl);
  std::string ply = "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
                    "element face 12\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& p : v) ply += std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]) + "\n";
  for (const auto& t : f) ply += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
  const std::string ply_path = dir.write("assets/c.ply", ply);
  // glTF 2.0 with an embedded base64 buffer: 8 float32 vec3 positions (96 bytes)
  // then 36 uint16 indices (72 bytes).
  std::string bytes;
  const auto put = [&](const void* p, std::size_t n) { bytes.append(static_cast<const char*>(p), n); };
  for (const auto& p : v) {
    for (double c : p) {
      const float x = static_cast<float>(c);
      put(&x, 4);
    }
  }
  for (const auto& t : f) {
    for (int k : t) {
      const auto i = static_cast<std::uint16_t>(k);
      put(&i, 2);
    }
  }
  static const char* kB64 = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string b64;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t w = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      w = (w << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    }
    for (std::size_t k = 0; k < 4; ++k) b64 += k <= n ? kB64[(w >> (18 - 6 * k)) & 63u] : '=';
  }
  const std::string gltf =
      R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
      R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],)"
      R"("buffers":[{"byteLength":168,"uri":"data:application/octet-stream;base64,)" + b64 + R"("}],)"
      R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":96},{"buffer":0,"byteOffset":96,"byteLength":72}],)"
      R"("accessors":[{"bufferView":0,"componentType":5126,"count":8,"type":"VEC3","min":[0,0,0],"max":[1,1,1]},)"
      R"({"bufferView":1,"componentType":5123,"count":36,"type":"SCALAR"}]})";
  const std::string gltf_path = dir.write("assets/c.gltf", gltf);

  for (const std::string& p : {obj, stl_path, ply_path, gltf_path}) {
    SCOPED_TRACE(p);
    const MeshLoad m = loadTriangleMesh(p, 0.5);
    ASSERT_TRUE(m.mesh.has_value()) << m.error;
    EXPECT_EQ(m.mesh->triangles.size(), 12u);
    // Scale 0.5: the cube spans [0, 0.5] m on every axis. Enclosed volume by
    // the divergence theorem, sum of (v0 . (v1 x v2)) / 6 = 0.125 m^3 for a
    // closed, consistently wound cube (sign gives the winding: outward +).
    double volume = 0.0;
    Eigen::Vector3d hi = Eigen::Vector3d::Zero();
    for (const auto& t : m.mesh->triangles) {
      const auto& a = m.mesh->vertices_m[t[0]];
      const auto& b = m.mesh->vertices_m[t[1]];
      const auto& c = m.mesh->vertices_m[t[2]];
      volume += a.dot(b.cross(c)) / 6.0;
    }
    for (const auto& x : m.mesh->vertices_m) hi = hi.cwiseMax(x);
    EXPECT_NEAR(volume, 0.125, 1e-6);  // float32 storage in STL/PLY/glTF
    EXPECT_NEAR(hi.maxCoeff(), 0.5, 1e-6);
  }
}

TEST(Meshes, AssetRootsRule) {
  TempDir dir;
  dir.write("project/assets/rock.obj", test::cubeObj());
  dir.write("project/scenes/local/near.obj", test::cubeObj());
  dir.write("elsewhere/far.obj", test::cubeObj());
  const std::string scene_file = dir.write("project/scenes/s.yaml", "");
  const AssetRoots roots = assetRootsFor(scene_file);
  ASSERT_EQ(roots.roots.size(), 2u);  // the scene's directory and project/assets
  EXPECT_TRUE(resolveAssetPath(roots, scene_file, "../assets/rock.obj").error.empty());
  EXPECT_TRUE(resolveAssetPath(roots, scene_file, "local/near.obj").error.empty());
  EXPECT_NE(resolveAssetPath(roots, scene_file, "../../elsewhere/far.obj").error.find("outside the asset roots"),
            std::string::npos);
  // A symbolic link inside the roots pointing outside is judged by its target.
  std::filesystem::create_symlink(dir.path() / "elsewhere/far.obj", dir.path() / "project/scenes/link.obj");
  EXPECT_NE(resolveAssetPath(roots, scene_file, "link.obj").error.find("outside"), std::string::npos);
  EXPECT_NE(resolveAssetPath(roots, scene_file, "/etc/passwd").error.find("outside"), std::string::npos);
  // A dynamic mesh must ask for its convex hull.
  const std::string s = dir.write("project/scenes/d.yaml", scene("  - {name: r, kind: mesh, file: ../assets/rock.obj, mass_kg: 1}\n"));
  EXPECT_NE(formatAll(loadScene(s).diagnostics).find("needs convex_hull: true"), std::string::npos);
  const std::string ok = dir.write("project/scenes/e.yaml",
                                   scene("  - {name: r, kind: mesh, file: ../assets/rock.obj, mass_kg: 1, convex_hull: true}\n"));
  const LoadResult<Scene> r = loadScene(ok);
  ASSERT_TRUE(r.ok()) << formatAll(r.diagnostics);
  EXPECT_TRUE(std::get<MeshShape>(r.value->obstacles[0].bodies[0].shape).convex_hull);
}

TEST(Robot, PresetsAndRangeChecks) {
  const LoadResult<RobotConfig> a = loadRobot("archaeology");
  ASSERT_TRUE(a.ok()) << formatAll(a.diagnostics);
  EXPECT_DOUBLE_EQ(a.value->body.pressure_max_pa, 21e3);  // Table 2
  EXPECT_DOUBLE_EQ(a.value->controller.p_max_body_pa, 21e3);
  TempDir dir;
  const std::string path = dir.write("r.yaml",
                                     "kind: robot\npreset: competition\n"
                                     "body: {wall_thickness_mm: 0.1, radius_cm: -1}\n"   // 3:43
                                     "controller: {p_max_steer_kpa: 15, pwm_bits: 40}\n");  // 4:45
  EXPECT_EQ(formatAll(loadRobot(path).diagnostics),
            path + ":3:43: error: robot body: 'radius_cm' must be > 0 cm, got -1\n" + path +
                ":4:45: error: robot controller: 'pwm_bits' must be in [1, 30], got 40\n");
  // Thicker wall: areal density follows material density x thickness.
  const std::string thick = dir.write("t.yaml", "preset: competition\nbody: {wall_thickness_mm: 0.1}\n");
  const LoadResult<RobotConfig> t = loadRobot(thick);
  ASSERT_TRUE(t.ok()) << formatAll(t.diagnostics);
  EXPECT_DOUBLE_EQ(t.value->body.wall_areal_density_kgpm2, 920.0 * 0.1e-3);  // LDPE 920 kg/m^3
  // Longer links: the per-joint torsion spring and damping follow, so that their values per body length stay
  // the preset's (a joint spans l: per-joint constants scale as 1/l). Preset: 1e-2 N m s/rad at 2.5 cm.
  const std::string longer = dir.write("l.yaml", "preset: competition\ndiscretisation: {link_length_cm: 5}\n");
  const LoadResult<RobotConfig> l = loadRobot(longer);
  ASSERT_TRUE(l.ok()) << formatAll(l.diagnostics);
  const model::RobotDescription p = model::competitionRobot();
  EXPECT_DOUBLE_EQ(model::jointBendingDamping(l.value->body, 0.05), 1e-2 * 0.025 / 0.05);
  EXPECT_NEAR(model::jointTorsionStiffness(l.value->body, 0.05),
              model::jointTorsionStiffness(p, 0.025) * 0.025 / 0.05, 1e-12);
  // Given explicitly, a per-joint value is kept as written for the file's link length.
  const std::string given = dir.write("g.yaml", "preset: competition\n"
                                                "discretisation: {link_length_cm: 5, joint_damping_nms_per_rad: 0.03}\n");
  EXPECT_DOUBLE_EQ(model::jointBendingDamping(loadRobot(given).value->body, 0.05), 0.03);
  // The cap's shell and nose (the collision capsule is built from them); a nose longer than the cap is refused.
  const std::string cap = dir.write("c.yaml", "preset: archaeology\ntip_cap: {wall_thickness_mm: 2, nose_length_cm: 5}\n");
  const LoadResult<RobotConfig> c = loadRobot(cap);
  ASSERT_TRUE(c.ok()) << formatAll(c.diagnostics);
  EXPECT_DOUBLE_EQ(c.value->body.tip_cap.wall_thickness_m, 0.002);
  EXPECT_DOUBLE_EQ(c.value->body.tip_cap.nose_length_m, 0.05);
  EXPECT_DOUBLE_EQ(model::tipCapOuterRadius(c.value->body.tip_cap), 0.054);
  const std::string long_nose = dir.write("n.yaml", "preset: archaeology\ntip_cap: {nose_length_cm: 20}\n");
  EXPECT_EQ(formatAll(loadRobot(long_nose).diagnostics),
            long_nose + ":1:1: error: robot body: tip_cap.nose_length_m must be in (0, tip_cap.length_m]\n");
}

TEST(Robot, BaseStationSectionStaysConsistentWithBodyAndController) {
  TempDir dir;
  const std::string path = dir.write("r.yaml",
                                     "preset: archaeology\n"
                                     "body: {length_max_m: 6}\n"
                                     "base_station:\n"
                                     "  variant: narrow_tubing\n"
                                     "  compressor: {tank_volume_m3: 0.004}\n"
                                     "  motor: {gear_ratio: 60}\n"
                                     "  leak: {diameter_mm: 0}\n");
  const LoadResult<RobotConfig> r = loadRobot(path);
  ASSERT_TRUE(r.ok()) << formatAll(r.diagnostics);
  const auto& st = r.value->station;
  EXPECT_DOUBLE_EQ(st.compressor.tank_volume_m3, 0.004);
  // The station models the same body: the 6 m body is the stored tube and string.
  EXPECT_DOUBLE_EQ(st.robot.body_length_max_m, 6.0);
  EXPECT_DOUBLE_EQ(st.spool.tube_length_m, 6.0);
  // Encoder per spool revolution follows the gear: 12 counts/motor rev x 60 = 720.
  EXPECT_EQ(r.value->controller.encoder_counts_per_rev, 720);
  EXPECT_DOUBLE_EQ(st.leak.sonic_conductance_m3pspa, 0.0);
  EXPECT_NE(st.body_tube.length_m, model::base_station::archaeologyStation().body_tube.length_m);

  const std::string bad = dir.write("b.yaml",
                                    "preset: competition\n"
                                    "base_station: {variant: narrow_tubing}\n");  // 2:25
  EXPECT_EQ(formatAll(loadRobot(bad).diagnostics),
            bad + ":2:25: error: robot base_station: variant narrow_tubing exists for the archaeology preset only\n");
  const std::string bad2 = dir.write("c.yaml", "preset: competition\ncontroller: {encoder_counts_per_rev: 500}\n");
  EXPECT_EQ(formatAll(loadRobot(bad2).diagnostics),
            bad2 + ":2:13: error: robot controller: encoder_counts_per_rev (500) differs from the base station's "
                   "motor counts x gear ratio (600)\n");
}

// A value whose unit conversion overflows double is an error at the value,
// not an infinite pressure.
TEST(Units, ConversionOverflowIsAnError) {
  TempDir dir;
  const std::string path = dir.write("r.yaml", "kind: robot\npreset: competition\nbody: {pressure_max_gpa: 1e300}\n");
  EXPECT_EQ(formatAll(loadRobot(path).diagnostics),
            path + ":3:26: error: robot body: 'pressure_max_gpa' is 1e+300, too large to convert to Pa\n");
}

}  // namespace
}  // namespace vine::scenes
