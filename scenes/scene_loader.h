// scene_loader: reads a scene file, applies `--set` overrides, loads the
// robot, teleop and mesh files it references, and compiles everything into
// a validated Scene (scene.h). Either every problem is reported, one
// Diagnostic each, or a complete Scene is returned: nothing half-loaded.
//
// Override routing: paths starting with "teleop." edit the teleop script
// (the rest of the path addresses the script's keys); every other path
// edits the scene tree, including "robot.<robot-file key>", which is merged
// over the robot file or preset. The schema is docs/file-formats.md.
#pragma once

#include <string>
#include <vector>

#include "scenes/diagnostic.h"
#include "scenes/overrides.h"
#include "scenes/scene.h"

namespace vine::scenes {

struct SceneLoadOptions {
  std::string robot;   // `--robot PRESET|FILE`: replaces the scene's robot preset/file; "" keeps it
  std::string teleop;  // `--teleop FILE` (script or log): replaces the scene's teleop; "" keeps it
};

LoadResult<Scene> loadScene(const std::string& path, const std::vector<Override>& overrides = {},
                            const SceneLoadOptions& options = {});

// The same for scene text already in memory, as if read from `path` (marks,
// and the directory that robot, teleop and mesh references are relative to).
LoadResult<Scene> loadSceneText(const std::string& path, const std::string& text,
                                const std::vector<Override>& overrides = {}, const SceneLoadOptions& options = {});

}  // namespace vine::scenes
