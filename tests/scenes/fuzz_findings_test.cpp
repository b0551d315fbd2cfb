// What fuzzing found (tests/fuzz, docs/design/reliability.md, "Fuzzing"): each input is
// kept in the seed corpus, and its loader must answer it with the
// diagnostic below instead of hanging or crashing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <stdexcept>

#include "scenes/isolated_call.h"
#include "scenes/mesh.h"
#include "scenes/text_file.h"
#include "scenes/yaml_document.h"
#include "test_util.h"

namespace vine::scenes {
namespace {

using test::sourcePath;

// yaml-cpp 0.7's LoadAll looped forever (allocating) on a document that
// starts with a stray ','; the event-based reader reports it.
TEST(FuzzFindings, StrayCommaIsASyntaxError) {
  const std::string path = sourcePath("tests/fuzz/corpus/teleop/stray_comma_loops_yaml_cpp.yaml");
  const LoadResult<std::string> text = readTextFile(path);
  ASSERT_TRUE(text.ok());
  const LoadResult<Node> doc = parseYamlText(path, *text.value);
  ASSERT_EQ(doc.diagnostics.size(), 1u);
  EXPECT_EQ(formatDiagnostic(doc.diagnostics[0]), path + ":7:1: error: YAML syntax: unexpected ','");
  // The same at the very start of a file.
  const LoadResult<Node> bare = parseYamlText("comma.yaml", ",\n");
  ASSERT_EQ(bare.diagnostics.size(), 1u);
  EXPECT_EQ(formatDiagnostic(bare.diagnostics[0]), "comma.yaml:1:1: error: YAML syntax: unexpected ','");
}

// assimp 5.2's PLY reader never returned (or crashed) on a header without
// its end_header line; the loader refuses such a file before assimp sees it.
TEST(FuzzFindings, PlyWithoutEndHeaderIsRefused) {
  const std::string path = sourcePath("tests/fuzz/corpus/mesh/ply_no_end_header_hangs_assimp.ply");
  const MeshLoad load = loadTriangleMesh(path, 1.0);
  EXPECT_FALSE(load.mesh.has_value());
  EXPECT_EQ(load.error, "cannot read mesh '" + path + "': its PLY header has no end_header line in the first 65536 bytes");
}

// assimp aborted (an internal assertion) on a malformed PLY property line.
// It reads meshes in a child process, so this process lives on and gets an
// error; the exact text is assimp's business (a fixed assimp may give a
// parse error instead of a crash), so only its start is checked.
TEST(FuzzFindings, MeshThatCrashesAssimpIsAnError) {
  const std::string path = sourcePath("tests/fuzz/corpus/mesh/ply_bad_property_aborts_assimp.ply");
  const MeshLoad load = loadTriangleMesh(path, 1.0);
  EXPECT_FALSE(load.mesh.has_value());
  EXPECT_EQ(load.error.rfind("cannot read mesh", 0), 0u) << load.error;
}

// The child process that runs a reader: its answer comes back whole, and a
// child that hangs, crashes or throws ends as an error of the caller's.
TEST(FuzzFindings, IsolatedWorkEndsAsAnAnswerOrAnError) {
  const IsolatedResult fine = runIsolated([] { return std::string(200000, 'x') + "end"; }, 10.0);
  ASSERT_TRUE(fine.output.has_value()) << fine.error;
  EXPECT_EQ(fine.output->size(), 200003u);  // more than a pipe holds at once
  const IsolatedResult hang = runIsolated(
      [] {
        for (;;) ::pause();
        return std::string();
      },
      0.3);
  EXPECT_FALSE(hang.output.has_value());
  EXPECT_EQ(hang.error, "did not finish within 0.3 s");
  const IsolatedResult crash = runIsolated(
      [] {
        std::raise(SIGSEGV);
        return std::string();
      },
      10.0);
  EXPECT_EQ(crash.error, "crashed (signal 11)");
  const IsolatedResult thrown = runIsolated([]() -> std::string { throw std::runtime_error("no"); }, 10.0);
  EXPECT_EQ(thrown.error, "failed (an exception)");
}

}  // namespace
}  // namespace vine::scenes
