// validate: `vinesim validate FILE...` support: detects what a file is and
// loads it fully (scene with its robot, teleop and meshes; cases and sweeps
// with every scene they name), returning every problem found.
//
// Kind detection: a CSV whose header has a `p_body_<unit>` column =
// measured-input log; `.csv` = recorded teleop log; a YAML file's top-level
// `kind:` (scene | robot | teleop | cases | sweep | fit); without `kind`, the
// distinctive top-level key (obstacles/ground -> scene, preset -> robot,
// keyframes -> teleop, cases -> cases, grid/runs -> sweep).
#pragma once

#include <string>
#include <vector>

#include "scenes/diagnostic.h"

namespace vine::scenes {

enum class FileKind { Scene, Robot, Teleop, TeleopLog, Cases, Sweep, Fit, MeasuredLog, Unknown };
const char* fileKindName(FileKind k);

struct ValidationReport {
  FileKind kind = FileKind::Unknown;
  std::vector<Diagnostic> diagnostics;  // empty = valid
};

ValidationReport validateFile(const std::string& path);

}  // namespace vine::scenes
