// The examples in docs/file-formats.md are real files: every ```yaml block
// that declares a `kind`, and the measured-input log, validate without
// diagnostics. The blocks are laid
// out as the docs' relative paths expect, next to a copy of the shipped
// scenes and assets.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include "scenes/validate.h"
#include "test_util.h"

namespace vine::scenes {
namespace {

namespace fs = std::filesystem;

TEST(DocsExamples, EveryKindedExampleValidates) {
  std::ifstream in(test::sourcePath("docs/file-formats.md"));
  ASSERT_TRUE(in) << "docs/file-formats.md";
  std::stringstream buf;
  buf << in.rdbuf();
  const std::string md = buf.str();

  test::TempDir dir;
  fs::copy(test::sourcePath("scenes"), dir.path() / "scenes", fs::copy_options::recursive);
  fs::copy(test::sourcePath("assets"), dir.path() / "assets", fs::copy_options::recursive);
  fs::copy(test::sourcePath("examples"), dir.path() / "examples", fs::copy_options::recursive);

  // Where each kind's example goes so that its relative paths resolve.
  const std::map<std::string, std::string> place{{"scene", "scenes/example.yaml"},
                                                 {"robot", "robots/example.yaml"},
                                                 {"teleop", "scenes/teleop/straight.yaml"},
                                                 {"cases", "regress/cases.yaml"},
                                                 {"sweep", "regress/sweep.yaml"},
                                                 {"fit", "fit/fit.yaml"}};
  std::vector<std::pair<std::string, std::string>> examples;  // kind, path
  for (std::size_t p = md.find("```yaml\n"); p != std::string::npos; p = md.find("```yaml\n", p + 1)) {
    const std::size_t start = p + 8;
    const std::string block = md.substr(start, md.find("```", start) - start);
    const std::size_t k = block.find("kind: ");
    if (k != 0 && (k == std::string::npos || block[k - 1] != '\n')) continue;  // fragments without a kind
    const std::string kind = block.substr(k + 6, block.find('\n', k) - k - 6);
    ASSERT_TRUE(place.count(kind)) << kind;
    examples.emplace_back(kind, dir.write(place.at(kind), block));
  }
  // The measured-input log (the one ```csv block) sits where the fit example reads it.
  const std::size_t c = md.find("```csv\n");
  ASSERT_NE(c, std::string::npos);
  const std::string csv = md.substr(c + 7, md.find("```", c + 7) - c - 7);
  examples.emplace_back("measured-input log", dir.write("fit/log.csv", csv));
  EXPECT_EQ(examples.size(), 7u);  // one per YAML kind and the measured-input log
  for (const auto& [kind, path] : examples) {
    SCOPED_TRACE(kind);
    const ValidationReport r = validateFile(path);
    EXPECT_STREQ(fileKindName(r.kind), kind.c_str());
    EXPECT_TRUE(r.diagnostics.empty()) << test::formatAll(r.diagnostics);
  }
}

}  // namespace
}  // namespace vine::scenes
