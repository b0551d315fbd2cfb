#include "scenes/scene_loader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <set>

#include "scenes/mesh.h"
#include "scenes/schema.h"
#include "scenes/start_clearance.h"
#include "scenes/teleop_loader.h"
#include "scenes/text_file.h"
#include "scenes/yaml_document.h"

namespace vine::scenes {

namespace fs = std::filesystem;

const char* obstacleKindName(ObstacleKind k) {
  switch (k) {
    case ObstacleKind::Box: return "box";
    case ObstacleKind::Cylinder: return "cylinder";
    case ObstacleKind::Sphere: return "sphere";
    case ObstacleKind::Plane: return "plane";
    case ObstacleKind::Mesh: return "mesh";
    case ObstacleKind::ApertureWall: return "aperture_wall";
    case ObstacleKind::Stairs: return "stairs";
    case ObstacleKind::CylinderField: return "cylinder_field";
    case ObstacleKind::TerrainPatch: return "terrain_patch";
    case ObstacleKind::Duct: return "duct";
  }
  return "?";
}

namespace {

// Defaults for dynamic obstacles' outcome tests [E]: a cylinder tilted past
// 45 degrees cannot stand back up; 1 cm is well above contact jitter.
constexpr double kDefaultKnockedOverTiltRad = std::numbers::pi / 4.0;
constexpr double kDefaultDisplacedM = 0.01;
// Integer-ratio test of control period / physics step (both read from text).
constexpr double kRatioTolerance = 1e-9;

struct Context {
  std::string scene_path;
  AssetRoots roots;
  Diagnostics& diags;
  std::vector<SurfaceMaterial>* materials;
};

Eigen::Quaterniond fromRpy(const Eigen::Vector3d& rpy) {
  // Fixed-axis roll (x), then pitch (y), then yaw (z): R = Rz Ry Rx.
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .normalized();
}

// pose: {position_m, and at most one of rpy_deg|rpy_rad, yaw_deg|yaw_rad, quaternion [w,x,y,z]}
std::optional<Pose> readPose(const Node& n, Diagnostics& diags, const std::string& what) {
  MapReader r(n, diags, what);
  if (!r.valid()) return std::nullopt;
  const std::size_t before = diags.size();
  Pose p;
  if (auto pos = r.vector3("position", &dim::length())) p.position_m = *pos;
  const bool rpy = r.hasQuantity("rpy", dim::angle());
  const bool yaw = r.hasQuantity("yaw", dim::angle());
  const bool quat = r.has("quaternion");
  if (int(rpy) + int(yaw) + int(quat) > 1) {
    diags.error(n.mark, what + ": give the orientation once (rpy, yaw or quaternion)");
  }
  if (auto v = r.vector3("rpy", &dim::angle())) p.orientation = fromRpy(*v);
  if (auto v = r.quantity("yaw", dim::angle())) p.orientation = fromRpy({0.0, 0.0, *v});
  if (auto q = r.numbers("quaternion", 4)) {
    const Eigen::Quaterniond e((*q)[0], (*q)[1], (*q)[2], (*q)[3]);
    if (std::abs(e.norm() - 1.0) > 1e-3) {
      r.error("quaternion", what + ": 'quaternion' [w, x, y, z] must have unit norm, got " + num(e.norm()));
    }
    p.orientation = e.normalized();
  }
  r.finish();
  if (diags.size() != before) return std::nullopt;
  return p;
}

std::optional<Gate> readGate(const Node& n, Diagnostics& diags, const std::string& what) {
  MapReader r(n, diags, what);
  if (!r.valid()) return std::nullopt;
  Gate g;
  const std::optional<Eigen::Vector3d> point = r.vector3("point", &dim::length(), Need::Required);
  const std::optional<Eigen::Vector3d> normal = r.vector3("normal", nullptr, Need::Required);
  r.finish();
  if (!point || !normal) return std::nullopt;
  if (normal->norm() < 1e-9) {
    r.error("normal", what + ": 'normal' must not be zero");
    return std::nullopt;
  }
  g.point_m = *point;
  g.normal = normal->normalized();
  return g;
}

std::optional<std::size_t> materialIndex(MapReader& r, Context& ctx, Need need = Need::Optional) {
  const std::optional<std::string> name = r.string("material", need);
  if (!name) return need == Need::Optional ? std::optional<std::size_t>(0) : std::nullopt;
  for (std::size_t i = 0; i < ctx.materials->size(); ++i) {
    if ((*ctx.materials)[i].name == *name) return i;
  }
  std::string names;
  for (const SurfaceMaterial& m : *ctx.materials) names += (names.empty() ? "" : ", ") + m.name;
  r.error("material", r.what() + ": unknown material '" + *name + "' (defined: " + names + ")");
  return std::nullopt;
}

Body makeBox(const std::string& name, const Pose& frame, const Eigen::Vector3d& center_m,
             const Eigen::Vector3d& size_m, std::size_t material) {
  Body b;
  b.name = name;
  b.shape = BoxShape{size_m};
  b.pose = frame.compose(Pose{center_m, Eigen::Quaterniond::Identity()});
  b.material = material;
  return b;
}

// Box spanning x in [x0, x1] of a frame, centred at (y, z) with lateral size.
Body spanBox(const std::string& name, const Pose& frame, double x0, double x1, double y, double z, double sy,
             double sz, std::size_t material) {
  return makeBox(name, frame, {(x0 + x1) / 2.0, y, z}, {x1 - x0, sy, sz}, material);
}

struct Compiled {
  Obstacle obstacle;
  double far_x_m = 0.0;  // far end along the obstacle's local +x, for the default pass gate
  bool has_extent = true;
};

void compileApertureWall(MapReader& r, const Pose& pose, std::size_t material, Compiled& c) {
  const auto W = r.quantity("wall_width", dim::length(), Need::Required, Range::positive());
  const auto H = r.quantity("wall_height", dim::length(), Need::Required, Range::positive());
  const auto t = r.quantity("thickness", dim::length(), Need::Required, Range::positive());
  const auto s = r.quantity("side", dim::length(), Need::Required, Range::positive());
  const auto ch = r.quantity("center_height", dim::length(), Need::Required, Range::positive());
  if (!W || !H || !t || !s || !ch) return;
  const std::string who = r.what();
  bool ok = true;
  if (!(*s < *W)) {
    r.error(r.keyOf("side", dim::length()),
            who + ": aperture side " + num(*s) + " m is not smaller than the wall width " + num(*W) + " m");
    ok = false;
  }
  if (*ch - *s / 2.0 < 0.0 || *ch + *s / 2.0 >= *H) {
    r.error(r.keyOf("center_height", dim::length()), who + ": the hole (centre " + num(*ch) + " m, side " + num(*s) +
                                   " m) must lie inside the wall (height " + num(*H) + " m)");
    ok = false;
  }
  if (!ok) return;
  Obstacle& o = c.obstacle;
  const double side_w = (*W - *s) / 2.0;
  const double yc = (*s + side_w) / 2.0;
  o.bodies.push_back(makeBox(o.name + "/left", pose, {0, yc, *H / 2}, {*t, side_w, *H}, material));
  o.bodies.push_back(makeBox(o.name + "/right", pose, {0, -yc, *H / 2}, {*t, side_w, *H}, material));
  const double below = *ch - *s / 2.0;
  if (below > 0.0) o.bodies.push_back(makeBox(o.name + "/below", pose, {0, 0, below / 2}, {*t, *s, below}, material));
  const double above = *H - (*ch + *s / 2.0);
  o.bodies.push_back(makeBox(o.name + "/above", pose, {0, 0, *H - above / 2}, {*t, *s, above}, material));
  o.aperture = Aperture{*s, *t, pose.compose(Pose{{0, 0, *ch}, Eigen::Quaterniond::Identity()})};
  c.far_x_m = *t / 2.0;
}

void compileStairs(MapReader& r, const Pose& pose, std::size_t material, Compiled& c) {
  const auto n = r.integer("steps", Need::Required, 1, 100);
  const auto rise = r.quantity("rise", dim::length(), Need::Required, Range::positive());
  const auto run = r.quantity("run", dim::length(), Need::Required, Range::positive());
  const auto width = r.quantity("width", dim::length(), Need::Required, Range::positive());
  const auto landing = r.quantity("landing", dim::length(), Need::Required, Range::positive());
  const bool descending = r.boolean("descending").value_or(true);
  if (!n || !rise || !run || !width || !landing) return;
  // Stacked slabs: slab k (1..n) is the k-th step; with `descending` the
  // flight goes back down symmetrically after the top landing.
  const double top_end = (static_cast<double>(*n) - 1.0) * *run + *landing;
  const double total = descending ? 2.0 * (static_cast<double>(*n) - 1.0) * *run + *landing : top_end;
  for (long k = 1; k <= *n; ++k) {
    const double x0 = static_cast<double>(k - 1) * *run;
    const double x1 = descending ? total - x0 : top_end;
    const double z = (static_cast<double>(k) - 0.5) * *rise;
    c.obstacle.bodies.push_back(
        spanBox(c.obstacle.name + "/step" + std::to_string(k), pose, x0, x1, 0.0, z, *width, *rise, material));
  }
  c.far_x_m = total;
}

void compileCylinderField(MapReader& r, const Pose& pose, std::size_t material, Compiled& c) {
  const auto rows = r.integer("rows", Need::Required, 1, 100);
  const auto cols = r.integer("columns", Need::Required, 1, 100);
  const auto sx = r.quantity("spacing_x", dim::length(), Need::Required, Range::positive());
  const auto sy = r.quantity("spacing_y", dim::length(), Need::Required, Range::positive());
  const bool stagger = r.boolean("stagger").value_or(false);
  const auto d = r.quantity("diameter", dim::length(), Need::Required, Range::positive());
  const auto h = r.quantity("height", dim::length(), Need::Required, Range::positive());
  const auto m = r.quantity("mass", dim::mass(), Need::Required, Range::positive());
  if (!rows || !cols || !sx || !sy || !d || !h || !m) return;
  // Nearest centre distances: within a row sy, between rows sx, or the
  // diagonal when odd rows are shifted by sy/2.
  double nearest = *cols > 1 ? *sy : std::numeric_limits<double>::infinity();
  if (*rows > 1) nearest = std::min(nearest, stagger ? std::hypot(*sx, *sy / 2.0) : *sx);
  if (!(nearest > *d)) {
    r.error(r.keyOf("spacing_x", dim::length()), r.what() + ": cylinders of diameter " + num(*d) + " m overlap (nearest centres " +
                               num(nearest) + " m apart)");
    return;
  }
  int index = 0;
  for (long row = 0; row < *rows; ++row) {
    for (long col = 0; col < *cols; ++col) {
      const double shift = stagger && (row % 2 == 1) ? *sy / 2.0 : 0.0;
      const double y = (static_cast<double>(col) - (static_cast<double>(*cols) - 1.0) / 2.0) * *sy + shift;
      Body b;
      b.name = c.obstacle.name + "/" + std::to_string(index++);
      b.shape = CylinderShape{*d / 2.0, *h};
      b.pose = pose.compose(Pose{{static_cast<double>(row) * *sx, y, *h / 2.0}, Eigen::Quaterniond::Identity()});
      b.material = material;
      b.mass_kg = *m;
      c.obstacle.bodies.push_back(b);
    }
  }
  c.far_x_m = (static_cast<double>(*rows) - 1.0) * *sx + *d / 2.0;
}

void compileTerrainPatch(MapReader& r, const Pose& pose, Context& ctx, Compiled& c) {
  const auto size = r.vector3("size", &dim::length(), Need::Required);
  const auto material = materialIndex(r, ctx, Need::Required);
  if (!size || !material) return;
  if ((*size).minCoeff() <= 0.0) {
    r.error("size_m", r.what() + ": 'size' [length, width, depth] must be > 0 in every component");
    return;
  }
  Body box = makeBox(c.obstacle.name, pose, {0, 0, -size->z() / 2.0}, *size, *material);
  TerrainPatch p;
  p.material = *material;
  p.depth_m = size->z();
  p.min_m = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  p.max_m = -p.min_m;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner((i & 1 ? 0.5 : -0.5) * size->x(), (i & 2 ? 0.5 : -0.5) * size->y(),
                                 i & 4 ? 0.0 : -size->z());
    const Eigen::Vector3d w = pose.apply(corner);
    p.min_m = p.min_m.cwiseMin(w);
    p.max_m = p.max_m.cwiseMax(w);
  }
  c.obstacle.bodies.push_back(box);
  c.obstacle.patch = p;
  c.far_x_m = size->x() / 2.0;
}

// Duct: a chain of straight segments with a square-ish section, each
// starting with a turn (yaw left +, pitch up +) about its start point. Walls
// are boxes; at a bend the wall on the outside extends and the inside wall
// shortens by its offset times tan(bend/2), which is the mitre joint.
void compileDuct(MapReader& r, const Pose& pose, std::size_t material, Compiled& c) {
  const auto w0 = r.quantity("width", dim::length(), Need::Required, Range::positive());
  const auto h0 = r.quantity("height", dim::length(), Need::Required, Range::positive());
  const double t = r.quantity("wall_thickness", dim::length(), Need::Optional, Range::positive()).value_or(0.1);
  const bool closed_end = r.boolean("closed_end").value_or(false);
  const Node* list = r.node("segments", Need::Required);
  if (!w0 || !h0 || list == nullptr) return;
  if (!list->isSequence() || list->items.empty()) {
    r.error("segments", r.what() + ": 'segments' must be a non-empty list");
    return;
  }
  struct Seg {
    double length, width, height, yaw, pitch;
  };
  std::vector<Seg> segs;
  for (std::size_t i = 0; i < list->items.size(); ++i) {
    MapReader s(list->items[i], r.diags(), r.what() + " segment " + std::to_string(i + 1));
    Seg g{};
    s.string("name");
    const auto len = s.quantity("length", dim::length(), Need::Required, Range::positive());
    g.width = s.quantity("width", dim::length(), Need::Optional, Range::positive()).value_or(*w0);
    g.height = s.quantity("height", dim::length(), Need::Optional, Range::positive()).value_or(*h0);
    const auto yaw = s.quantity("yaw", dim::angle(), Need::Optional, Range::closed(-std::numbers::pi / 2, std::numbers::pi / 2));
    const auto pitch = s.quantity("pitch", dim::angle(), Need::Optional, Range::closed(-std::numbers::pi / 2, std::numbers::pi / 2));
    if (yaw && pitch && *yaw != 0.0 && *pitch != 0.0) {
      s.error(s.keyOf("pitch", dim::angle()), s.what() + ": a segment turns by yaw or by pitch, not both");
    }
    s.finish();
    if (!len) return;
    g.length = *len;
    g.yaw = yaw.value_or(0.0);
    g.pitch = pitch.value_or(0.0);
    segs.push_back(g);
  }
  Pose frame = pose;
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const Seg& g = segs[i];
    frame = frame.compose(Pose{Eigen::Vector3d::Zero(),
                               Eigen::Quaterniond(Eigen::AngleAxisd(g.yaw, Eigen::Vector3d::UnitZ()) *
                                                  Eigen::AngleAxisd(-g.pitch, Eigen::Vector3d::UnitY()))});
    const Seg* next = i + 1 < segs.size() ? &segs[i + 1] : nullptr;
    // Extension of a wall at one end for a bend: +offset*tan(|a|/2) outside,
    // -inner_offset*tan(|a|/2) inside, in-plane walls like the outside.
    const auto ext = [&](double yaw, double pitch, int wall) {
      // wall: 0 floor (-z), 1 ceiling (+z), 2 left (+y), 3 right (-y)
      const double a = yaw != 0.0 ? yaw : pitch;
      const double k = std::tan(std::abs(a) / 2.0);
      if (a == 0.0) return 0.0;
      const bool yaw_bend = yaw != 0.0;
      const double half = yaw_bend ? g.width / 2.0 : g.height / 2.0;
      const bool in_plane = yaw_bend ? wall <= 1 : wall >= 2;
      if (in_plane) return (std::max(g.width, g.height) / 2.0 + t) * k;
      const int outside = yaw_bend ? (a > 0 ? 3 : 2) : (a > 0 ? 0 : 1);
      return wall == outside ? (half + t) * k : -half * k;
    };
    const std::string base = c.obstacle.name + "/s" + std::to_string(i + 1);
    const char* names[4] = {"/floor", "/ceiling", "/left", "/right"};
    for (int wall = 0; wall < 4; ++wall) {
      const double x0 = -ext(g.yaw, g.pitch, wall);
      const double x1 = g.length + (next ? ext(next->yaw, next->pitch, wall) : 0.0);
      const double zf = g.height / 2.0 + t / 2.0;
      const double yw = g.width / 2.0 + t / 2.0;
      if (wall == 0) c.obstacle.bodies.push_back(spanBox(base + names[wall], frame, x0, x1, 0, -zf, g.width + 2 * t, t, material));
      if (wall == 1) c.obstacle.bodies.push_back(spanBox(base + names[wall], frame, x0, x1, 0, zf, g.width + 2 * t, t, material));
      if (wall == 2) c.obstacle.bodies.push_back(spanBox(base + names[wall], frame, x0, x1, yw, 0, t, g.height, material));
      if (wall == 3) c.obstacle.bodies.push_back(spanBox(base + names[wall], frame, x0, x1, -yw, 0, t, g.height, material));
    }
    frame = frame.compose(Pose{{g.length, 0, 0}, Eigen::Quaterniond::Identity()});
  }
  if (closed_end) {
    const Seg& g = segs.back();
    c.obstacle.bodies.push_back(makeBox(c.obstacle.name + "/end", frame, {t / 2.0, 0, 0},
                                        {t, g.width + 2 * t, g.height + 2 * t}, material));
  }
  c.has_extent = false;  // a bent duct has no single "far end" along +x
}

void compileMesh(MapReader& r, const Pose& pose, std::size_t material, Context& ctx, double mass, Compiled& c) {
  const auto file = r.string("file", Need::Required);
  const double scale = r.number("scale", Need::Optional, Range::positive()).value_or(1.0);
  const bool hull = r.boolean("convex_hull").value_or(false);
  if (!file) return;
  if (mass > 0.0 && !hull) {
    r.error("convex_hull", r.what() + ": a dynamic mesh (mass > 0) needs convex_hull: true; sim/ moves "
                                      "dynamic meshes as their convex hull");
  }
  if (!isSupportedMeshExtension(*file)) {
    r.error("file", r.what() + ": mesh '" + *file + "' is not OBJ, STL, PLY, glTF or GLB");
    return;
  }
  const ResolvedPath resolved = resolveAssetPath(ctx.roots, ctx.scene_path, *file);
  if (!resolved.error.empty()) {
    r.error("file", r.what() + ": " + resolved.error);
    return;
  }
  MeshLoad load = loadTriangleMesh(resolved.path, scale);
  if (!load.mesh) {
    r.error("file", r.what() + ": " + load.error);
    return;
  }
  double far = 0.0;
  for (const Eigen::Vector3d& v : load.mesh->vertices_m) far = std::max(far, v.x());
  Body b;
  b.name = c.obstacle.name;
  b.shape = MeshShape{resolved.path, scale, hull, std::move(*load.mesh)};
  b.pose = pose;
  b.material = material;
  b.mass_kg = mass;
  c.obstacle.bodies.push_back(std::move(b));
  c.far_x_m = far;
}

std::optional<Obstacle> compileObstacle(const Node& n, std::size_t index, Context& ctx) {
  Diagnostics& diags = ctx.diags;
  const std::size_t before = diags.size();
  std::string label = "obstacle " + std::to_string(index + 1);
  if (const Node* nm = n.find("name"); nm != nullptr && nm->isScalar()) label = "obstacle '" + nm->text + "'";
  MapReader r(n, diags, label);
  if (!r.valid()) return std::nullopt;
  Compiled c;
  c.obstacle.name = r.string("name", Need::Required).value_or("");
  const auto kind = r.choice<ObstacleKind>(
      "kind",
      {{"box", ObstacleKind::Box}, {"cylinder", ObstacleKind::Cylinder}, {"sphere", ObstacleKind::Sphere},
       {"plane", ObstacleKind::Plane}, {"mesh", ObstacleKind::Mesh}, {"aperture_wall", ObstacleKind::ApertureWall},
       {"stairs", ObstacleKind::Stairs}, {"cylinder_field", ObstacleKind::CylinderField},
       {"terrain_patch", ObstacleKind::TerrainPatch}, {"duct", ObstacleKind::Duct}},
      Need::Required);
  Pose pose;
  if (const Node* p = r.node("pose")) {
    if (auto v = readPose(*p, diags, label + " pose")) pose = *v;
  }
  c.obstacle.knocked_over_tilt_rad =
      r.quantity("knocked_over_tilt", dim::angle(), Need::Optional, Range{0.0, std::numbers::pi, true, false})
          .value_or(kDefaultKnockedOverTiltRad);
  c.obstacle.displaced_threshold_m =
      r.quantity("displaced_threshold", dim::length(), Need::Optional, Range::positive()).value_or(kDefaultDisplacedM);
  // Without a valid kind the other keys cannot be judged: no unknown-key noise.
  if (!kind) return std::nullopt;
  c.obstacle.kind = *kind;
  const bool may_be_dynamic = *kind == ObstacleKind::Box || *kind == ObstacleKind::Cylinder ||
                              *kind == ObstacleKind::Sphere || *kind == ObstacleKind::Mesh;
  double mass = 0.0;
  if (may_be_dynamic) mass = r.quantity("mass", dim::mass(), Need::Optional, Range::nonNegative()).value_or(0.0);
  const std::size_t material =
      *kind == ObstacleKind::TerrainPatch ? 0 : materialIndex(r, ctx).value_or(0);

  switch (*kind) {
    case ObstacleKind::Box: {
      const auto size = r.vector3("size", &dim::length(), Need::Required);
      if (size && size->minCoeff() <= 0.0) r.error("size_m", label + ": 'size' must be > 0 in every component");
      else if (size) {
        c.obstacle.bodies.push_back(makeBox(c.obstacle.name, pose, Eigen::Vector3d::Zero(), *size, material));
        c.obstacle.bodies.back().mass_kg = mass;
        c.far_x_m = size->x() / 2.0;
      }
      break;
    }
    case ObstacleKind::Cylinder: {
      const auto radius = r.quantity("radius", dim::length(), Need::Required, Range::positive());
      const auto height = r.quantity("height", dim::length(), Need::Required, Range::positive());
      if (radius && height) {
        c.obstacle.bodies.push_back(Body{c.obstacle.name, CylinderShape{*radius, *height}, pose, material, mass});
        c.far_x_m = *radius;
      }
      break;
    }
    case ObstacleKind::Sphere: {
      const auto radius = r.quantity("radius", dim::length(), Need::Required, Range::positive());
      if (radius) {
        c.obstacle.bodies.push_back(Body{c.obstacle.name, SphereShape{*radius}, pose, material, mass});
        c.far_x_m = *radius;
      }
      break;
    }
    case ObstacleKind::Plane:
      c.obstacle.bodies.push_back(Body{c.obstacle.name, PlaneShape{}, pose, material, 0.0});
      c.has_extent = false;
      break;
    case ObstacleKind::Mesh: compileMesh(r, pose, material, ctx, mass, c); break;
    case ObstacleKind::ApertureWall: compileApertureWall(r, pose, material, c); break;
    case ObstacleKind::Stairs: compileStairs(r, pose, material, c); break;
    case ObstacleKind::CylinderField: compileCylinderField(r, pose, material, c); break;
    case ObstacleKind::TerrainPatch: compileTerrainPatch(r, pose, ctx, c); break;
    case ObstacleKind::Duct: compileDuct(r, pose, material, c); break;
  }

  if (const Node* p = r.node("pass")) {
    MapReader pr(*p, diags, label + " pass");
    PassCriterion pc;
    if (const Node* g = pr.node("gate")) {
      if (auto gate = readGate(*g, diags, label + " pass gate")) pc.gate = *gate;
    } else if (c.has_extent) {
      // Default gate: the plane at the obstacle's far end, facing its +x.
      pc.gate.normal = pose.orientation * Eigen::Vector3d::UnitX();
      pc.gate.point_m = pose.apply({c.far_x_m, 0.0, 0.0});
    } else if (pr.valid()) {
      diags.error(p->mark, label + " pass: a " + std::string(obstacleKindName(*kind)) + " needs an explicit 'gate'");
    }
    if (auto k = pr.integer("max_knocked_over", Need::Optional, 0, 1000000)) pc.max_knocked_over = static_cast<int>(*k);
    pr.finish();
    c.obstacle.pass = pc;
  }
  r.finish();
  if (diags.size() != before) return std::nullopt;
  return c.obstacle;
}

// `cutaway: MODE` or `cutaway: {mode: MODE, ...}` (docs/file-formats.md).
void compileCutaway(const Node& n, CameraCutaway& cut, Diagnostics& diags) {
  using M = CameraCutaway::Mode;
  const std::initializer_list<std::pair<std::string_view, M>> modes{
      {"none", M::None}, {"section", M::Section}, {"roof", M::Roof}, {"translucent", M::Translucent}};
  if (n.isScalar()) {
    for (const auto& [name, mode] : modes) {
      if (n.text == name) {
        cut.mode = mode;
        return;
      }
    }
    diags.error(n.mark, "camera cutaway must be one of none, section, roof, translucent, got '" + n.text + "'");
    return;
  }
  MapReader r(n, diags, "camera cutaway");
  if (!r.valid()) return;
  cut.mode = r.choice<M>("mode", modes, Need::Required).value_or(M::None);
  if (auto v = r.vector3("point", &dim::length())) cut.point_m = *v;
  if (auto v = r.vector3("normal", nullptr)) cut.normal = *v;
  cut.height_m = r.quantity("height", dim::length());
  if (auto o = r.number("opacity", Need::Optional, Range{0.0, 1.0, true, false})) cut.opacity = *o;
  r.finish();
}

std::optional<Camera> compileCamera(const Node& n, Diagnostics& diags) {
  MapReader r(n, diags, "camera");
  if (!r.valid()) return std::nullopt;
  const std::size_t before = diags.size();
  Camera cam;
  cam.name = r.string("name", Need::Required).value_or("");
  cam.attached_to_tip = r.choice<bool>("attach", {{"world", false}, {"tip", true}}).value_or(false);
  if (cam.attached_to_tip) {
    cam.position_m = Eigen::Vector3d::Zero();
    cam.look_at_m = Eigen::Vector3d::UnitX();
  }
  const Need need = cam.attached_to_tip ? Need::Optional : Need::Required;
  if (auto v = r.vector3("position", &dim::length(), need)) cam.position_m = *v;
  if (auto v = r.vector3("look_at", &dim::length(), need)) cam.look_at_m = *v;
  if (auto v = r.vector3("up", nullptr)) cam.up = *v;
  cam.fov_y_rad = r.quantity("fov_y", dim::angle(), Need::Optional, Range{0.0, std::numbers::pi, true, true})
                      .value_or(std::numbers::pi / 3.0);
  cam.lens = r.choice<CameraLens>("lens", {{"rectilinear", CameraLens::Rectilinear}, {"fisheye", CameraLens::Fisheye}})
                 .value_or(CameraLens::Default);
  if (auto fov = r.quantity("fisheye_fov", dim::angle(), Need::Optional, Range{0.0, 2.0 * std::numbers::pi, true, true})) {
    cam.fisheye_fov_rad = *fov;
  }
  if (const Node* cut = r.node("cutaway")) compileCutaway(*cut, cam.cutaway, diags);
  r.finish();
  if (diags.size() != before) return std::nullopt;
  const Eigen::Vector3d view = cam.look_at_m - cam.position_m;
  if (view.norm() < 1e-9 || cam.up.norm() < 1e-9 || view.normalized().cross(cam.up.normalized()).norm() < 1e-6) {
    diags.error(n.mark, "camera '" + cam.name + "': look_at must differ from position and 'up' must not be "
                        "parallel to the view direction");
    return std::nullopt;
  }
  cam.up.normalize();
  return cam;
}

std::optional<Goal> compileGoal(const Node& n, Diagnostics& diags) {
  MapReader r(n, diags, "goal");
  if (!r.valid()) return std::nullopt;
  const std::size_t before = diags.size();
  Goal g;
  g.name = r.string("name", Need::Required).value_or("");
  enum class K { Gate, Length, Height };
  const auto kind = r.choice<K>("kind", {{"tip_past_gate", K::Gate}, {"grown_length", K::Length}, {"tip_height", K::Height}},
                                Need::Required);
  if (kind == K::Gate) {
    if (const Node* gn = r.node("gate", Need::Required)) {
      if (auto gate = readGate(*gn, diags, "goal '" + g.name + "' gate")) g.condition = GoalTipPastGate{*gate};
    }
  } else if (kind == K::Length) {
    g.condition = GoalGrownLength{r.quantity("length", dim::length(), Need::Required, Range::positive()).value_or(0.0)};
  } else if (kind == K::Height) {
    g.condition = GoalTipHeight{r.quantity("height", dim::length(), Need::Required).value_or(0.0)};
  }
  r.finish();
  if (diags.size() != before) return std::nullopt;
  return g;
}

// `listed` holds every obstacle name written in the file, so that an
// obstacle that failed to compile is not reported a second time here.
std::optional<Scoring> compileScoring(const Node& n, const std::vector<Obstacle>& obstacles,
                                      const std::set<std::string>& listed, Diagnostics& diags) {
  MapReader r(n, diags, "scoring");
  if (!r.valid()) return std::nullopt;
  const std::size_t before = diags.size();
  Scoring s;
  s.time_limit_s = r.quantity("time_limit", dim::time(), Need::Required, Range::positive()).value_or(0.0);
  s.partial_pass_fraction = r.number("partial_pass_fraction", Need::Optional, Range::fraction()).value_or(0.5);
  if (const Node* list = r.node("obstacles", Need::Required)) {
    if (!list->isSequence()) diags.error(list->mark, "scoring: 'obstacles' must be a list");
    for (const Node& item : list->items) {
      MapReader o(item, diags, "scoring obstacle");
      ObstacleScoring os;
      os.obstacle = o.string("name", Need::Required).value_or("");
      os.points = o.number("points", Need::Required, Range::nonNegative()).value_or(0.0);
      os.whole_body_rule = o.boolean("whole_body_rule").value_or(false);
      os.size_bonus_points = o.number("size_bonus_points", Need::Optional, Range::nonNegative()).value_or(0.0);
      os.knocked_over_penalty_points =
          o.number("knocked_over_penalty_points", Need::Optional, Range::nonNegative()).value_or(0.0);
      const auto it = std::find_if(obstacles.begin(), obstacles.end(),
                                   [&](const Obstacle& ob) { return ob.name == os.obstacle; });
      // An obstacle listed but not compiled has its own diagnostics already.
      const bool compiled = it != obstacles.end();
      if (o.valid() && !listed.contains(os.obstacle)) {
        o.error("name", "scoring: no obstacle named '" + os.obstacle + "'");
      } else if (compiled && !it->pass) {
        o.error("name", "scoring: obstacle '" + os.obstacle + "' has no 'pass' criterion to score");
      } else if (compiled && os.size_bonus_points > 0.0 && !it->aperture) {
        o.error("size_bonus_points", "scoring: size_bonus_points applies to aperture_wall obstacles only");
      }
      o.finish();
      s.obstacles.push_back(os);
    }
  }
  r.finish();
  if (diags.size() != before) return std::nullopt;
  return s;
}

// Reports list items whose `name` repeats an earlier item's.
void checkUniqueNames(const Node* list, const std::string& what, Diagnostics& diags) {
  if (list == nullptr || !list->isSequence()) return;
  std::set<std::string> seen;
  for (const Node& item : list->items) {
    const Node* name = item.find("name");
    if (name == nullptr || !name->isScalar()) continue;
    if (!seen.insert(name->text).second) diags.error(name->mark, what + " name '" + name->text + "' is used twice");
  }
}

}  // namespace

LoadResult<Scene> loadScene(const std::string& path, const std::vector<Override>& overrides,
                            const SceneLoadOptions& options) {
  LoadResult<std::string> text = readTextFile(path);
  if (!text.ok()) return LoadResult<Scene>::failure(std::move(text.diagnostics));
  return loadSceneText(path, *text.value, overrides, options);
}

LoadResult<Scene> loadSceneText(const std::string& path, const std::string& text,
                                const std::vector<Override>& overrides, const SceneLoadOptions& options) {
  LoadResult<Node> doc = parseYamlText(path, text);
  if (!doc.ok()) return LoadResult<Scene>::failure(std::move(doc.diagnostics));
  Node& root = *doc.value;
  Diagnostics diags;
  if (const Node* kind = root.find("kind"); kind != nullptr && !(kind->isScalar() && kind->text == "scene")) {
    diags.error(kind->mark, "expected a scene file (kind: scene), got kind '" + kind->text + "'");
    return LoadResult<Scene>::failure(diags.take());
  }

  Scene scene;
  scene.source_path = path;
  std::vector<Override> teleop_overrides;
  for (const Override& o : overrides) {
    if (o.path.rfind("teleop.", 0) == 0) {
      Override t = o;
      t.path = o.path.substr(7);
      teleop_overrides.push_back(t);
    } else {
      applyOverride(root, o, diags);
    }
    scene.overrides.push_back(AppliedOverride{
        o.path, o.value, o.origin.file + ":" + std::to_string(o.origin.line) + ":" + std::to_string(o.origin.col)});
  }
  if (!diags.empty()) return LoadResult<Scene>::failure(diags.take());

  MapReader r(root, diags, "scene");
  if (!r.valid()) return LoadResult<Scene>::failure(diags.take());
  r.string("kind");
  scene.name = r.string("name", Need::Required).value_or("");
  r.string("description");
  if (auto g = r.vector3("gravity", &dim::acceleration())) scene.gravity_mps2 = *g;
  scene.duration_s = r.quantity("duration", dim::time(), Need::Required, Range::positive()).value_or(0.0);
  scene.physics_step_s = r.quantity("physics_step", dim::time(), Need::Required, Range::positive()).value_or(0.0);
  const std::optional<double> control = r.quantity("control_period", dim::time(), Need::Optional, Range::positive());
  scene.log_rate_hz = r.quantity("log_rate", dim::frequency(), Need::Optional, Range::positive()).value_or(100.0);

  // Materials first: everything else refers to them by name.
  scene.materials.push_back(SurfaceMaterial{"default", 0.5, 0.0, 0.0});
  const Node* mat_list = r.node("materials");
  if (mat_list != nullptr && !mat_list->isSequence()) diags.error(mat_list->mark, "scene: 'materials' must be a list");
  if (mat_list != nullptr && mat_list->isSequence()) {
    for (const Node& item : mat_list->items) {
      MapReader m(item, diags, "material");
      SurfaceMaterial sm;
      sm.name = m.string("name", Need::Required).value_or("");
      sm.friction = m.number("friction", Need::Required, Range::nonNegative()).value_or(0.0);
      sm.rolling_friction = m.number("rolling_friction", Need::Optional, Range::nonNegative()).value_or(0.0);
      sm.restitution = m.number("restitution", Need::Optional, Range::fraction()).value_or(0.0);
      m.finish();
      if (sm.name == "default") scene.materials.front() = sm;
      else scene.materials.push_back(sm);
    }
    checkUniqueNames(mat_list, "material", diags);
  }
  Context ctx{path, assetRootsFor(path), diags, &scene.materials};

  if (const Node* g = r.node("ground", Need::Required)) {
    MapReader gr(*g, diags, "ground");
    gr.choice<int>("kind", {{"plane", 0}});
    scene.ground.height_m = gr.quantity("height", dim::length()).value_or(0.0);
    scene.ground.material = materialIndex(gr, ctx).value_or(0);
    gr.finish();
  }

  // Robot: preset or file, then the block's own keys merged over it.
  bool robot_ok = false;
  if (const Node* rb = r.node("robot", Need::Required)) {
    MapReader rr(*rb, diags, "scene robot");
    if (const Node* b = rr.node("base", Need::Required)) {
      if (auto p = readPose(*b, diags, "robot base")) scene.robot_base = *p;
    }
    const std::optional<std::string> file = rr.string("file");
    const std::optional<std::string> preset = rr.string("preset");
    if (rr.valid()) {
      Node robot_root;
      std::string source;
      bool have = true;
      if (!options.robot.empty()) {
        // The CLI choice replaces the scene's file/preset.
        const auto& names = robotPresetNames();
        if (std::find(names.begin(), names.end(), options.robot) != names.end()) {
          robot_root.kind = Node::Kind::Map;
          robot_root.entries.push_back(
              MapEntry{"preset", {"--robot", 1, 1}, Node{Node::Kind::Scalar, options.robot, false, {"--robot", 1, 1}, {}, {}}});
          source = "preset:" + options.robot;
        } else {
          LoadResult<Node> rd = parseYamlFile(options.robot);
          if (!rd.ok()) {
            diags.append(rd.diagnostics);
            have = false;
          } else {
            robot_root = std::move(*rd.value);
            source = options.robot;
          }
        }
      } else if (file && preset) {
        rr.error("file", "scene robot: give 'file' or 'preset', not both");
        have = false;
      } else if (file) {
        const std::string resolved = (fs::path(path).parent_path() / *file).lexically_normal().string();
        LoadResult<Node> rd = parseYamlFile(resolved);
        if (!rd.ok()) {
          if (rd.diagnostics.size() == 1 && rd.diagnostics.front().line == 0) {
            rr.error("file", "scene robot: cannot open robot file '" + *file + "'");
          } else {
            diags.append(rd.diagnostics);
          }
          have = false;
        } else {
          robot_root = std::move(*rd.value);
          source = resolved;
        }
      } else if (preset) {
        robot_root.kind = Node::Kind::Map;
        robot_root.entries.push_back(MapEntry{"preset", rr.markOf("preset"), *rb->find("preset")});
        source = "preset:" + *preset;
      } else {
        diags.error(rb->mark, "scene robot: missing 'preset' or 'file'");
        have = false;
      }
      if (have) {
        Node overlay = *rb;
        std::erase_if(overlay.entries, [](const MapEntry& e) {
          return e.key == "base" || e.key == "file" || e.key == "preset";
        });
        mergeInto(robot_root, overlay);
        if (std::optional<RobotConfig> rc = compileRobot(robot_root, source, diags)) {
          scene.robot = *rc;
          robot_ok = true;
        }
      }
      for (const MapEntry& e : rb->entries) rr.allow(e.key);  // the robot compiler judged the rest
    }
    rr.finish();
  }
  if (control) scene.robot.controller.dt_s = *control;
  scene.control_period_s = scene.robot.controller.dt_s;
  if (robot_ok && scene.physics_step_s > 0.0 && scene.control_period_s > 0.0) {
    const double ratio = scene.control_period_s / scene.physics_step_s;
    if (ratio < 1.0 - kRatioTolerance || std::abs(ratio - std::round(ratio)) > kRatioTolerance * ratio) {
      r.error(control ? r.keyOf("control_period", dim::time()) : r.keyOf("physics_step", dim::time()),
              "scene: control period " + num(scene.control_period_s) + " s must be a whole multiple of the physics step " +
                  num(scene.physics_step_s) + " s");
    }
    if (1.0 / scene.log_rate_hz < scene.physics_step_s * (1.0 - kRatioTolerance)) {
      r.error("log_rate_hz", "scene: log period must not be shorter than the physics step");
    }
  }

  // Teleop: the caller's file, else the scene's (relative to the scene).
  std::string teleop_path = options.teleop;
  const std::optional<std::string> scene_teleop = r.string("teleop");
  if (teleop_path.empty() && scene_teleop) {
    teleop_path = (fs::path(path).parent_path() / *scene_teleop).lexically_normal().string();
  }
  if (!teleop_path.empty()) {
    LoadResult<Teleop> t = loadTeleop(teleop_path, teleop_overrides);
    if (t.ok()) {
      scene.teleop = std::move(*t.value);
    } else if (options.teleop.empty() && t.diagnostics.size() == 1 && t.diagnostics.front().line == 0) {
      r.error("teleop", "scene: cannot open teleop file '" + *scene_teleop + "'");
    } else {
      diags.append(t.diagnostics);
    }
  } else if (!teleop_overrides.empty()) {
    diags.error(teleop_overrides.front().origin, "'teleop." + teleop_overrides.front().path +
                                                     "': the scene has no teleop script to override");
  }

  const Node* obstacle_list = r.node("obstacles");
  if (obstacle_list != nullptr && !obstacle_list->isSequence()) {
    diags.error(obstacle_list->mark, "scene: 'obstacles' must be a list");
  } else if (obstacle_list != nullptr) {
    for (std::size_t i = 0; i < obstacle_list->items.size(); ++i) {
      if (auto o = compileObstacle(obstacle_list->items[i], i, ctx)) scene.obstacles.push_back(std::move(*o));
    }
    checkUniqueNames(obstacle_list, "obstacle", diags);
  }
  const Node* camera_list = r.node("cameras");
  if (camera_list != nullptr && camera_list->isSequence()) {
    for (const Node& item : camera_list->items) {
      if (auto c = compileCamera(item, diags)) scene.cameras.push_back(*c);
    }
    checkUniqueNames(camera_list, "camera", diags);
  } else if (camera_list != nullptr) {
    diags.error(camera_list->mark, "scene: 'cameras' must be a list");
  }
  const Node* goal_list = r.node("goals");
  if (goal_list != nullptr && goal_list->isSequence()) {
    for (const Node& item : goal_list->items) {
      if (auto g = compileGoal(item, diags)) scene.goals.push_back(*g);
    }
    checkUniqueNames(goal_list, "goal", diags);
  } else if (goal_list != nullptr) {
    diags.error(goal_list->mark, "scene: 'goals' must be a list");
  }
  std::set<std::string> listed;
  if (obstacle_list != nullptr && obstacle_list->isSequence()) {
    for (const Node& item : obstacle_list->items) {
      if (const Node* nm = item.find("name"); nm != nullptr && nm->isScalar()) listed.insert(nm->text);
    }
  }
  if (const Node* s = r.node("scoring")) scene.scoring = compileScoring(*s, scene.obstacles, listed, diags);
  r.finish();
  // Where the robot starts can be judged only once everything else compiled.
  if (diags.empty()) checkStartClearance(scene, obstacle_list, root.find("robot"), diags);

  if (!diags.empty()) return LoadResult<Scene>::failure(diags.take());
  return LoadResult<Scene>::success(std::move(scene));
}

}  // namespace vine::scenes
