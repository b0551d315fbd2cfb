// Fuzz harness: regression-case files (scenes/batch.h), read as if they were
// tests/batch/fuzz_input.yaml, so that the scene references of the shipped
// case files in the seed corpus resolve to the shipped scenes.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.h"
#include "scenes/batch.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  vine::fuzz::checkResult(vine::scenes::loadCaseText(VINESIM_SOURCE_DIR "/tests/batch/fuzz_input.yaml", text));
  return 0;
}
