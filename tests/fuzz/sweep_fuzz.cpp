// Fuzz harness: sweep files (scenes/batch.h), read as if they were
// tests/batch/fuzz_input.yaml (see cases_fuzz.cpp).
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.h"
#include "scenes/batch.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  vine::fuzz::checkResult(vine::scenes::loadSweepText(VINESIM_SOURCE_DIR "/tests/batch/fuzz_input.yaml", text));
  return 0;
}
