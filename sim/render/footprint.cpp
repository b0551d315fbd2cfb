#include "sim/render/footprint.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <stdexcept>

#include <fmt/format.h>

#include "sim/render/scene_mesh.h"

namespace vine::render {

namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

Outline outlineOf(const std::string& name, const MeshBuffer& m) {
  std::vector<Eigen::Vector2d> pts;
  pts.reserve(m.vertexCount());
  for (std::size_t i = 0; i < m.vertexCount(); ++i) pts.push_back(m.position(i).head<2>());
  return {name, convexHull(std::move(pts))};
}

}  // namespace

std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  std::vector<Eigen::Vector2d> hull(2 * p.size());
  std::size_t k = 0;
  for (const auto& q : p) {  // lower hull
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], q) <= 0.0) --k;
    hull[k++] = q;
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {  // upper hull
    while (k >= lower && cross(hull[k - 2], hull[k - 1], p[i]) <= 0.0) --k;
    hull[k++] = p[i];
  }
  hull.resize(k - 1);  // the last point is the first
  return hull;
}

std::vector<Outline> planOutlines(const RenderScene& scene) {
  std::vector<Outline> out;
  // A terrain patch is drawn twice (its surface and its body): one outline.
  const auto keep = [&](Outline o) {
    if (o.points_m.size() < 3) return;
    const bool repeat = std::any_of(out.begin(), out.end(), [&](const Outline& e) {
      return e.name == o.name && e.points_m == o.points_m;
    });
    if (!repeat) out.push_back(std::move(o));
  };
  for (const auto& p : scene.primitives) {
    MeshBuffer m;
    appendPrimitive(p, m);
    keep(outlineOf(p.name, m));
  }
  // A mesh of many separate pieces (a rubble field) is outlined piece by
  // piece: one hull per connected set of triangles.
  for (const auto& mesh : scene.meshes) {
    std::vector<std::size_t> parent(mesh.vertices_m.size());
    std::iota(parent.begin(), parent.end(), std::size_t{0});
    const auto root = [&](std::size_t i) {
      while (parent[i] != i) i = parent[i] = parent[parent[i]];
      return i;
    };
    for (const auto& t : mesh.triangles) {
      if (t[0] >= parent.size() || t[1] >= parent.size() || t[2] >= parent.size()) {
        throw std::invalid_argument("mesh '" + mesh.name + "': triangle index out of range");
      }
      parent[root(t[1])] = root(t[0]);
      parent[root(t[2])] = root(t[0]);
    }
    std::map<std::size_t, std::vector<Eigen::Vector2d>> pieces;
    const Eigen::Matrix3d r = mesh.pose.orientation.normalized().toRotationMatrix();
    for (const auto& t : mesh.triangles) {
      auto& pts = pieces[root(t[0])];
      for (const auto i : t) pts.push_back((mesh.pose.position_m + r * mesh.vertices_m[i]).head<2>());
    }
    for (auto& [id, pts] : pieces) keep({mesh.name, convexHull(std::move(pts))});
  }
  return out;
}

void writeOutlinesCsv(std::ostream& out, const std::vector<Outline>& outlines, const std::string& scene_name) {
  out << "# plan-view outlines of the obstacles of " << scene_name
      << " (convex hulls, world frame); one block per object\n# x_m,y_m\n";
  for (const auto& o : outlines) {
    out << "# " << o.name << "\n";
    for (const auto& p : o.points_m) out << fmt::format("{:.4f},{:.4f}\n", p.x(), p.y());
    out << fmt::format("{:.4f},{:.4f}\n\n", o.points_m.front().x(), o.points_m.front().y());
  }
}

}  // namespace vine::render
