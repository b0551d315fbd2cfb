// Fuzz harness: `--set PATH=VALUE` arguments (scenes/overrides.h). Each line
// of the input is one argument; those that parse are applied to the shipped
// RoboSoft scene, which is then compiled with them, as `vinesim run` does.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_check.h"
#include "scenes/overrides.h"
#include "scenes/scene_loader.h"
#include "scenes/text_file.h"

namespace {

constexpr std::size_t kMaxArguments = 16;  // more says nothing new and only slows each run

const std::string& courseText() {
  static const std::string text = [] {
    const vine::scenes::LoadResult<std::string> t = vine::scenes::readTextFile(VINESIM_SOURCE_DIR "/scenes/robosoft2018.yaml");
    if (!t.ok()) vine::fuzz::fail("cannot read scenes/robosoft2018.yaml");
    return *t.value;
  }();
  return text;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> args;
  for (std::size_t start = 0; start <= input.size() && args.size() < kMaxArguments;) {
    const std::size_t end = std::min(input.find('\n', start), input.size());
    args.push_back(input.substr(start, end - start));
    start = end + 1;
  }
  const vine::scenes::LoadResult<std::vector<vine::scenes::Override>> sets = vine::scenes::parseSetArguments(args);
  vine::fuzz::checkResult(sets);
  if (!sets.ok()) return 0;
  vine::fuzz::checkResult(
      vine::scenes::loadSceneText(VINESIM_SOURCE_DIR "/scenes/robosoft2018.yaml", courseText(), *sets.value));
  return 0;
}
