// Robot states for the figure tests, made without the physics: a centreline
// along a polyline (frames every 5 cm, +x along the path), as a snapshot of
// a shipped scene.
#pragma once

#include <string>
#include <vector>

#include "scenes/scene_loader.h"
#include "sim/run/render_adapter.h"

namespace vine::sim::testing {

inline scenes::Scene loadShipped(const std::string& name) {
  auto loaded = scenes::loadScene(std::string(VINESIM_SOURCE_DIR) + "/scenes/" + name + ".yaml");
  if (!loaded.ok()) throw std::runtime_error("cannot load " + name);
  return std::move(*loaded.value);
}

// Frames along the polyline's segments, each oriented along its segment
// (a sharp corner is what the spline of the renderer rounds).
inline RenderSnapshot polylineSnapshot(const std::vector<Eigen::Vector3d>& corners, double t_s = 0.0) {
  RenderSnapshot snap;
  snap.time_s = t_s;
  for (std::size_t i = 0; i + 1 < corners.size(); ++i) {
    const Eigen::Vector3d d = corners[i + 1] - corners[i];
    const int n = std::max(1, static_cast<int>(d.norm() / 0.05));
    const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), d.normalized());
    for (int k = 0; k < n; ++k) snap.frames.push_back({corners[i] + d * (static_cast<double>(k) / n), q});
    if (i + 2 == corners.size()) snap.frames.push_back({corners[i + 1], q});
  }
  return snap;
}

}  // namespace vine::sim::testing
