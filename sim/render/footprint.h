// Plan-view outlines of a scene's obstacles, for plots drawn over the scene's
// footprint (scripts/plot_tip_plan.sh): each primitive's tessellated
// vertices, and each connected piece of a mesh (one rock of a rubble
// field), projected on the ground plane, and their convex hull.
//
// Units: m, world x and y. Ownership: value types. Invariant: an outline has
// at least three points, counter-clockwise, not closed (the first point is
// not repeated); degenerate objects (all points on a line) are left out.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/render/render_scene.h"

namespace vine::render {

struct Outline {
  std::string name;                       // the primitive's or mesh's name
  std::vector<Eigen::Vector2d> points_m;  // [m] world x, y, counter-clockwise
};

// One outline per primitive and per mesh piece, in scene order (primitives
// first); the robot and the ground are not outlined.
std::vector<Outline> planOutlines(const RenderScene& scene);

// The convex hull (Andrew's monotone chain) of points in the plane,
// counter-clockwise, without collinear points; fewer than three points
// when they are all on a line.
std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> points);

// CSV for gnuplot: a comment header, then per outline a "# name" line, its
// points as "x_m,y_m" rows with the first repeated to close it, and a blank
// line (gnuplot draws each block as one closed polyline).
void writeOutlinesCsv(std::ostream& out, const std::vector<Outline>& outlines, const std::string& scene_name);

}  // namespace vine::render
