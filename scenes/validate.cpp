#include "scenes/validate.h"

#include <algorithm>

#include "scenes/batch.h"
#include "scenes/csv_rows.h"
#include "scenes/fit_file.h"
#include "scenes/measured_log.h"
#include "scenes/robot.h"
#include "scenes/scene_loader.h"
#include "scenes/teleop_loader.h"
#include "scenes/text_file.h"
#include "scenes/yaml_document.h"

namespace vine::scenes {

const char* fileKindName(FileKind k) {
  switch (k) {
    case FileKind::Scene: return "scene";
    case FileKind::Robot: return "robot";
    case FileKind::Teleop: return "teleop";
    case FileKind::TeleopLog: return "teleop log";
    case FileKind::Cases: return "cases";
    case FileKind::Sweep: return "sweep";
    case FileKind::Fit: return "fit";
    case FileKind::MeasuredLog: return "measured-input log";
    case FileKind::Unknown: return "unknown";
  }
  return "?";
}

namespace {

FileKind kindFromTree(const Node& root, Diagnostics& diags) {
  if (!root.isMap()) {
    diags.error(root.mark, "expected a mapping at the top of the file, got a " + std::string(kindName(root.kind)));
    return FileKind::Unknown;
  }
  if (const Node* k = root.find("kind")) {
    if (k->isScalar()) {
      if (k->text == "scene") return FileKind::Scene;
      if (k->text == "robot") return FileKind::Robot;
      if (k->text == "teleop") return FileKind::Teleop;
      if (k->text == "cases") return FileKind::Cases;
      if (k->text == "sweep") return FileKind::Sweep;
      if (k->text == "fit") return FileKind::Fit;
    }
    diags.error(k->mark, "'kind' must be one of scene, robot, teleop, cases, sweep, fit; got '" + k->text + "'");
    return FileKind::Unknown;
  }
  if (root.find("obstacles") != nullptr || root.find("ground") != nullptr) return FileKind::Scene;
  if (root.find("keyframes") != nullptr) return FileKind::Teleop;
  if (root.find("cases") != nullptr) return FileKind::Cases;
  if (root.find("grid") != nullptr || root.find("runs") != nullptr) return FileKind::Sweep;
  if (root.find("preset") != nullptr) return FileKind::Robot;
  diags.error(root.mark, "cannot tell what this file is: add 'kind: scene|robot|teleop|cases|sweep'");
  return FileKind::Unknown;
}

// A CSV whose header names a body pressure column is a measured-input log.
bool isMeasuredLogText(const std::string& text) {
  bool measured = false;
  forEachCsvRow(text, [&](int, const std::vector<CsvField>& fields) {
    measured = std::any_of(fields.begin(), fields.end(), [](const CsvField& f) { return f.text.rfind("p_body", 0) == 0; });
    return false;
  });
  return measured;
}

}  // namespace

ValidationReport validateFile(const std::string& path) {
  ValidationReport report;
  LoadResult<std::string> text = readTextFile(path);
  if (!text.ok()) {
    report.diagnostics = std::move(text.diagnostics);
    return report;
  }
  if (isMeasuredLogText(*text.value)) {
    report.kind = FileKind::MeasuredLog;
    report.diagnostics = parseMeasuredLog(path, *text.value).diagnostics;
    return report;
  }
  if (detectTeleopFormat(path, *text.value) == TeleopFormat::Log) {
    report.kind = FileKind::TeleopLog;
    report.diagnostics = parseRecordedLog(path, *text.value).diagnostics;
    return report;
  }
  LoadResult<Node> doc = parseYamlText(path, *text.value);
  if (!doc.ok()) {
    report.diagnostics = std::move(doc.diagnostics);
    return report;
  }
  Diagnostics diags;
  report.kind = kindFromTree(*doc.value, diags);
  switch (report.kind) {
    case FileKind::Scene: report.diagnostics = loadScene(path).diagnostics; break;
    case FileKind::Robot: report.diagnostics = loadRobot(path).diagnostics; break;
    case FileKind::Teleop: report.diagnostics = loadTeleop(path).diagnostics; break;
    case FileKind::Cases: report.diagnostics = loadCaseFile(path).diagnostics; break;
    case FileKind::Sweep: report.diagnostics = loadSweepFile(path).diagnostics; break;
    case FileKind::Fit: report.diagnostics = loadFitFile(path).diagnostics; break;
    case FileKind::MeasuredLog:
    case FileKind::TeleopLog:
    case FileKind::Unknown: report.diagnostics = diags.take(); break;
  }
  return report;
}

}  // namespace vine::scenes
