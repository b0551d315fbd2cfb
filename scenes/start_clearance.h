// start_clearance: checks that a compiled scene's robot starts in free space.
//
// A run starts with a short everted stub out of the base (initialLength of
// robot.h, along base +x), a tube of the body radius r. The scene is refused
// when that tube sinks more than r/2 into an obstacle or into the ground, or
// starts inside one: the contact solver would throw the body out at its
// first step instead of simulating the robot. Resting contact (the tube on
// the floor, the axis at height r) and shallow touches pass. Meshes are
// checked against their triangles (a mesh may be a cave around the base), the
// other shapes as solids.
#pragma once

#include "scenes/diagnostic.h"
#include "scenes/document.h"
#include "scenes/scene.h"

namespace vine::scenes {

// `obstacle_list` and `robot_block` are the scene file's nodes, for marks:
// an obstacle's problem is reported at its `pose` (or the item), the ground's
// at the robot's `base`.
void checkStartClearance(const Scene& scene, const Node* obstacle_list, const Node* robot_block, Diagnostics& diags);

}  // namespace vine::scenes
