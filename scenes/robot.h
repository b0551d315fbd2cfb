// robot: a compiled robot file: the body description and the base-station
// plant (model/) and the controller configuration (controller/), all SI,
// all validated by their own validate() as well as by the file's range
// checks. Invariant: station.robot == body, and the station's motor supply
// and encoder agree with the controller's.
//
// A robot file (or a scene's inline `robot:` block) names a preset,
// `competition` or `archaeology`, and overrides fields of it. Value type.
#pragma once

#include <string>
#include <vector>

#include "controller/config.h"
#include "model/base_station/station_params.h"
#include "model/robot_description.h"
#include "scenes/diagnostic.h"
#include "scenes/document.h"
#include "scenes/overrides.h"

namespace vine::scenes {

struct RobotConfig {
  std::string name;    // file's `name`, else the preset name
  std::string preset;  // "competition" | "archaeology"
  std::string source;  // robot file path, or "preset:<name>"
  model::RobotDescription body;
  controller::ControllerConfig controller{};  // value-initialised: the struct has no defaults
  model::base_station::BaseStationParams station{};
};

// The everted length a run starts from [m]: the tube is clamped to the base
// and folded, so a short stub is out before growth starts, 0.1 m or two
// links, whichever is longer.
double initialLength(const RobotConfig& robot);

// Names accepted as presets.
const std::vector<std::string>& robotPresetNames();

// Loads a robot file, or a preset when `file_or_preset` is a preset name.
// Overrides address the file's keys directly ("body.pressure_max_kpa").
LoadResult<RobotConfig> loadRobot(const std::string& file_or_preset,
                                  const std::vector<Override>& overrides = {});

// Compiles a robot tree (robot file content, possibly merged with a scene's
// inline block). `what` prefixes messages.
std::optional<RobotConfig> compileRobot(const Node& root, const std::string& source, Diagnostics& diags);

}  // namespace vine::scenes
