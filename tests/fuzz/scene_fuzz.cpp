// Fuzz harness: scene files (scenes/scene_loader.h), read as if they were
// scenes/fuzz_input.yaml, so that the robot, teleop and mesh references of
// the shipped scenes in the seed corpus resolve to the shipped files.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.h"
#include "scenes/scene_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  vine::fuzz::checkResult(vine::scenes::loadSceneText(VINESIM_SOURCE_DIR "/scenes/fuzz_input.yaml", text));
  return 0;
}
