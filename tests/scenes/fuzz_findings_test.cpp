// What fuzzing found (tests/fuzz, docs/design/reliability.md, "Fuzzing"): each input is
// kept in the seed corpus, and its loader must answer it with the
// diagnostic below instead of hanging or crashing.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>

#include "scenes/batch.h"
#include "scenes/isolated_call.h"
#include "scenes/mesh.h"
#include "scenes/text_file.h"
#include "scenes/yaml_document.h"
#include "test_util.h"

namespace vine::scenes {
namespace {

using test::sourcePath;

constexpr std::uint64_t kChildMemory = std::uint64_t{1} << 30;  // [B] for the children of these tests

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

// A 126-byte PLY whose header declares 4198340 vertices: assimp 5.2 went
// through them one by one at the end of the file (10 s, 1.5 million reads
// from a file; past the harness's 0.5 s from memory). Refused from its
// header; one instance fewer than its data bytes goes on to assimp.
TEST(FuzzFindings, PlyCountsPastTheEndAreRefused) {
  const std::string path = sourcePath("tests/fuzz/corpus/mesh/ply_count_past_the_end_reads_10s.ply");
  const MeshLoad load = loadTriangleMesh(path, 1.0);
  EXPECT_FALSE(load.mesh.has_value());
  EXPECT_EQ(load.error, "cannot read mesh '" + path + "': its PLY header declares 4198340 element instances, but only 40 "
                        "bytes follow it");
  const std::string fits = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nelement face 1\n"
                           "property list uchar int vertex_indices\nend_header\n0\n1\n2\n";  // 4 instances, 6 bytes
  const MeshLoad read = loadTriangleMeshFromMemory(fits.data(), fits.size(), ".ply", "m.ply", 1.0);
  EXPECT_EQ(read.error.find("element instances"), std::string::npos) << read.error;
  const std::string over = "ply\nformat ascii 1.0\nelement vertex 7\nproperty float x\nend_header\n0\n1\n2\n";
  EXPECT_EQ(loadTriangleMeshFromMemory(over.data(), over.size(), ".ply", "m.ply", 1.0).error,
            "cannot read mesh 'm.ply': its PLY header declares 7 element instances, but only 6 bytes follow it");
}

// A 564-byte GLB whose JSON chunk claims 2^31 + 460 bytes: assimp 5.2
// allocated and cleared 2 GB for it (3 s) before it gave up; the loader
// refuses it from its header, from a file and from memory alike.
TEST(FuzzFindings, GlbChunkPastTheEndIsRefused) {
  const std::string path = sourcePath("tests/fuzz/corpus/mesh/glb_chunk_past_the_end_allocates_2gb.glb");
  const MeshLoad load = loadTriangleMesh(path, 1.0);
  EXPECT_FALSE(load.mesh.has_value());
  const std::string why = "': its GLB header gives its JSON chunk 2147484108 bytes, but the file has 544 after the headers";
  EXPECT_EQ(load.error, "cannot read mesh '" + path + why);
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const MeshLoad from_memory = loadTriangleMeshFromMemory(bytes.data(), bytes.size(), ".obj", "m", 1.0);
  EXPECT_EQ(from_memory.error, "cannot read mesh 'm" + why);  // the magic decides, not the name
  // The same header with a chunk that fits goes on to assimp.
  std::string fitting = bytes;
  fitting[12] = static_cast<char>(fitting.size() - 20);
  fitting[13] = fitting[14] = fitting[15] = 0;
  const MeshLoad fits = loadTriangleMeshFromMemory(fitting.data(), fitting.size(), ".glb", "m", 1.0);
  EXPECT_EQ(fits.error.find("GLB header"), std::string::npos) << fits.error;
}

// A 233-byte PLY file (a mangled vertex element, then a face list count
// read as 02147483648) for which assimp 5.2 asked for 16 GB: 27 s and 16 GB
// of memory before std::bad_alloc here. The reader's memory is bounded, so
// the allocation fails at once.
TEST(FuzzFindings, PlyThatAsksForGigabytesMeetsTheMemoryBound) {
  const std::string path = sourcePath("tests/fuzz/corpus/mesh/ply_list_count_asks_16gb.ply");
  const MeshLoad load = loadTriangleMesh(path, 1.0);
  EXPECT_FALSE(load.mesh.has_value());
  EXPECT_EQ(load.error,
            "cannot read mesh '" + path + "': the reader (assimp) needs more than the 4 GB of memory a mesh read may take");
}

// A mutated case file whose Chavín run names a teleop script that does not
// exist beside the case file: that was reported as "cannot open scene" (the
// scene opened fine); and its three scene checks against the two Chavín
// meshes ran past libFuzzer's 1 s under ASan, most of it measuring every
// triangle from every point of the robot's start (start_clearance.cpp now
// passes over the triangles far from it). Read as the harness reads it, from
// tests/batch/.
TEST(FuzzFindings, CaseWithAMissingTeleopNamesTheTeleop) {
  const LoadResult<std::string> text =
      readTextFile(sourcePath("tests/fuzz/corpus/cases/mesh_scenes_and_a_missing_teleop.yaml"));
  ASSERT_TRUE(text.ok());
  const std::string as = sourcePath("tests/batch/fuzz_input.yaml");
  const LoadResult<CaseFile> r = loadCaseText(as, *text.value);
  ASSERT_EQ(r.diagnostics.size(), 3u) << test::formatAll(r.diagnostics);
  EXPECT_EQ(formatDiagnostic(r.diagnostics[0]),
            as + ":38:5: error: cannot open teleop file '" + sourcePath("tests/batch/teleop/grow_then_retract.yaml") + "'");
  EXPECT_EQ(formatDiagnostic(r.diagnostics[1]),
            as + ":54:9: error: case 'chavin_l3_duct       @' metric: missing required key 'tolerance'");
  EXPECT_EQ(formatDiagnostic(r.diagnostics[2]), as + ":54:54: error: case 'chavin_l3_duct       @' metric: unknown key '0'");
}

// A mutated sweep whose base misspells a scene key and whose grid axes are
// unknown paths: each of the six probes (base + one value) met the base's
// misspelling, and it was reported six times; it is told once. Each axis's
// unknown path is told once too, at the axis's key: its first two values
// fail alike. (Its 110 ms under ASan once ran past libFuzzer's 1 s on the
// shared machine: not a hang.)
TEST(FuzzFindings, SweepBaseProblemIsToldOnce) {
  const LoadResult<std::string> text =
      readTextFile(sourcePath("tests/fuzz/corpus/sweep/misspelt_base_key_met_by_every_probe.yaml"));
  ASSERT_TRUE(text.ok());
  const std::string as = sourcePath("tests/batch/fuzz_input.yaml");
  const LoadResult<SweepFile> r = loadSweepText(as, *text.value);
  const std::vector<std::string> expected{
      as + ":6:15: error: scene: unknown key 'duAation_s' (did you mean 'duration_s'?)",
      as + ":8:3: error: scene: unknown key 'r]oepobvr_ralps' (for every value of the axis)",
      as + ":9:3: error: teleop script: unknown key 'eed' (for every value of the axis)"};
  std::vector<std::string> got;
  for (const Diagnostic& d : r.diagnostics) got.push_back(formatDiagnostic(d));
  EXPECT_EQ(got, expected);
}

// A mutated sweep over the RoboSoft course whose one grid axis is an unknown
// 80-character path with 100 values: each value's probe loaded the course
// again (1.4-1.7 s under ASan + UBSan, past the fuzzing's 1 s limit) to tell
// the same unknown key 100 times. It is told once, at the key, after two
// probes; an axis whose values fail each in its own way still has each told
// at its value.
TEST(FuzzFindings, SweepAxisWithAnUnknownPathIsToldOnceAtItsKey) {
  const LoadResult<std::string> text =
      readTextFile(sourcePath("tests/fuzz/corpus/sweep/unknown_grid_key_with_a_hundred_values.yaml"));
  ASSERT_TRUE(text.ok());
  const std::string as = sourcePath("tests/batch/fuzz_input.yaml");
  const LoadResult<SweepFile> r = loadSweepText(as, *text.value);
  ASSERT_EQ(r.diagnostics.size(), 1u) << test::formatAll(r.diagnostics);
  EXPECT_EQ(formatDiagnostic(r.diagnostics[0]),
            as + ":7:3: error: scene: unknown key "
                 "'grown_length_m_slack_max_m_max_growth_speed_mps_tip_x_m_tip_y_m_goal_time_s_wall' (for every "
                 "value of the axis)");

  const std::string scene = sourcePath("scenes/robosoft2018.yaml");
  const std::string values = "kind: sweep\nname: b\nbase: {scene: " + scene + "}\ngrid:\n  duration_s: [-5, -5, -6, 3]\n";
  const LoadResult<SweepFile> v = loadSweepText(as, values);
  const std::string err = ": error: scene: 'duration_s' must be > 0 s, got ";
  const std::vector<std::string> each{as + ":5:16" + err + "-5", as + ":5:20" + err + "-5", as + ":5:24" + err + "-6"};
  std::vector<std::string> got;
  for (const Diagnostic& d : v.diagnostics) got.push_back(formatDiagnostic(d));
  EXPECT_EQ(got, each);
}

// Each file a run cannot open is named as what it is.
TEST(FuzzFindings, CaseRunsNameTheFileTheyCannotOpen) {
  test::TempDir dir;
  const std::string here = dir.path().string() + "/";
  const std::string scene = sourcePath("scenes/robosoft2018.yaml");
  const struct {
    std::string run;
    std::string error;
  } runs[] = {{"scene: none.yaml", "cannot open scene '" + here + "none.yaml'"},
              {"scene: " + scene + ", teleop: none.yaml", "cannot open teleop file '" + here + "none.yaml'"},
              {"scene: " + scene + ", robot: none.yaml", "cannot open robot file '" + here + "none.yaml'"}};
  for (const auto& run : runs) {
    const std::string path = dir.write("c.yaml", "kind: cases\ncases:\n  - {name: a, " + run.run +
                                                     ", metrics: [{name: buckled, golden: false, tolerance: 0}]}\n");
    const LoadResult<CaseFile> r = loadCaseFile(path);
    ASSERT_EQ(r.diagnostics.size(), 1u) << test::formatAll(r.diagnostics);
    EXPECT_EQ(formatDiagnostic(r.diagnostics[0]), path + ":3:5: error: " + run.error);
  }
}

// The child process that runs a reader: its answer comes back whole, and a
// child that hangs, crashes or throws ends as an error of the caller's.
TEST(FuzzFindings, IsolatedWorkEndsAsAnAnswerOrAnError) {
  const IsolatedResult fine = runIsolated([] { return std::string(200000, 'x') + "end"; }, 10.0, kChildMemory);
  ASSERT_TRUE(fine.output.has_value()) << fine.error;
  EXPECT_EQ(fine.output->size(), 200003u);  // more than a pipe holds at once
  const IsolatedResult hang = runIsolated(
      [] {
        for (;;) ::pause();
        return std::string();
      },
      0.3, kChildMemory);
  EXPECT_FALSE(hang.output.has_value());
  EXPECT_EQ(hang.error, "did not finish within 0.3 s");
  const IsolatedResult crash = runIsolated(
      [] {
        std::raise(SIGSEGV);
        return std::string();
      },
      10.0, kChildMemory);
  EXPECT_EQ(crash.error, "crashed (signal 11)");
  const IsolatedResult thrown = runIsolated([]() -> std::string { throw std::runtime_error("no"); }, 10.0, kChildMemory);
  EXPECT_EQ(thrown.error, "failed (an exception)");
}

// A reader child goes with its parent: a run killed (SIGKILL) while its
// child spins on a file that hangs assimp leaves no child behind (the fuzz
// campaign found one running on, orphaned, after its fuzzer was stopped).
TEST(FuzzFindings, IsolatedWorkEndsWithAKilledParent) {
  test::TempDir dir;
  const std::filesystem::path pid_file = dir.path() / "child.pid";
  const pid_t parent = ::fork();
  ASSERT_GE(parent, 0);
  if (parent == 0) {
    runIsolated(
        [&pid_file] {
          std::ofstream(pid_file) << ::getpid() << "\n";
          for (;;) ::pause();
          return std::string();
        },
        600.0, kChildMemory);
    ::_exit(0);
  }
  pid_t child = 0;
  for (int k = 0; k < 1000 && child == 0; ++k) {
    std::ifstream in(pid_file);
    if (!(in >> child)) child = 0;
    if (child == 0) ::usleep(10000);
  }
  ::kill(parent, SIGKILL);
  ::waitpid(parent, nullptr, 0);
  ASSERT_GT(child, 0) << "the child never started";
  bool gone = false;
  for (int k = 0; k < 500 && !gone; ++k) {
    gone = ::kill(child, 0) != 0 && errno == ESRCH;
    if (!gone) {  // dead but not yet reaped by whoever inherited it: state Z
      std::ifstream stat("/proc/" + std::to_string(child) + "/stat");
      std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
      const std::size_t paren = text.rfind(')');
      gone = paren != std::string::npos && paren + 2 < text.size() && (text[paren + 2] == 'Z' || text[paren + 2] == 'X');
    }
    if (!gone) ::usleep(10000);
  }
  if (!gone) ::kill(child, SIGKILL);
  EXPECT_TRUE(gone) << "child " << child << " outlived its killed parent";
}

// A child's memory is bounded: 64 MB fit in 256 MB, 2 GB do not, and the
// refusal is an allocation failure in the child (an exception here), not
// the machine's memory taken.
TEST(FuzzFindings, IsolatedWorkHasItsMemoryBounded) {
  const auto allocate = [](std::size_t bytes) {
    return [bytes] {
      std::vector<char> block(bytes, 'x');
      return std::to_string(block.size());
    };
  };
  const std::uint64_t bound = std::uint64_t{256} << 20;
  const IsolatedResult fits = runIsolated(allocate(std::size_t{64} << 20), 30.0, bound);
  ASSERT_TRUE(fits.output.has_value()) << fits.error;
  EXPECT_EQ(*fits.output, std::to_string(std::size_t{64} << 20));
  EXPECT_EQ(runIsolated(allocate(std::size_t{2} << 30), 30.0, bound).error, "failed (an exception)");
}

// The long-lived child of the mesh fuzz harness: answers come back whole, in
// order, from one process; a request that crashes it, hangs it or throws is
// that call's error, as runIsolated gives it, and the next call has a new child.
TEST(FuzzFindings, IsolatedServerAnswersUntilACrashThenStartsAgain) {
  IsolatedServer server([](const std::string& request) -> std::string {
    if (request == "segv") std::raise(SIGSEGV);
    if (request == "hang") {
      for (;;) ::pause();
    }
    if (request == "throw") throw std::runtime_error("no");
    if (request == "pid") return std::to_string(::getpid());
    return request + request;
  }, kChildMemory);
  const IsolatedResult big = server.call(std::string(150000, 'x'), 10.0);
  ASSERT_TRUE(big.output.has_value()) << big.error;
  EXPECT_EQ(*big.output, std::string(300000, 'x'));  // both ways more than a socket holds at once
  const IsolatedResult first = server.call("pid", 10.0);
  const IsolatedResult again = server.call("pid", 10.0);
  ASSERT_TRUE(first.output && again.output);
  EXPECT_EQ(*first.output, *again.output);  // the same child
  EXPECT_NE(*first.output, std::to_string(::getpid()));
  EXPECT_EQ(server.childrenStarted(), 1);
  EXPECT_EQ(server.call("segv", 10.0).error, "crashed (signal 11)");
  EXPECT_EQ(server.call("hang", 0.3).error, "did not finish within 0.3 s");
  EXPECT_EQ(server.call("throw", 10.0).error, "failed (an exception)");
  const IsolatedResult after = server.call("ab", 10.0);
  ASSERT_TRUE(after.output.has_value()) << after.error;
  EXPECT_EQ(*after.output, "abab");
  EXPECT_EQ(server.childrenStarted(), 4);  // the first, and one after each failure
}

// The fuzz harness's reader (one process for all reads) against the
// loader's (one process per read), on every mesh of the seed corpus at two
// scales: the same meshes bit for bit, the same errors word for word. A read
// that crashes or hangs assimp ends the reader's process; the next read
// starts another.
TEST(FuzzFindings, MeshReaderProcessReadsAsTheLoaderDoes) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(sourcePath("tests/fuzz/corpus/mesh"))) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  MeshReaderProcess reader;
  int meshes = 0;
  int errors = 0;
  int reader_failures = 0;
  bool last_failed = false;
  for (const std::filesystem::path& file : files) {
    std::ifstream in(file, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string ext = file.extension().string();
    const std::string name = file.filename().string();
    for (const double scale : {1.0, 0.001}) {
      SCOPED_TRACE(name + " at scale " + std::to_string(scale));
      const MeshLoad once = loadTriangleMeshFromMemory(bytes.data(), bytes.size(), ext, name, scale);
      const MeshLoad served = reader.read(bytes.data(), bytes.size(), ext, name, scale, kMeshReadLimitS);
      EXPECT_EQ(served.error, once.error);
      last_failed = once.error.find("the reader (assimp) crashed") != std::string::npos ||
                    once.error.find("the reader (assimp) did not finish") != std::string::npos ||
                    once.error.find("the reader (assimp) failed") != std::string::npos;
      reader_failures += last_failed ? 1 : 0;
      ASSERT_EQ(served.mesh.has_value(), once.mesh.has_value());
      if (!once.mesh) {
        ++errors;
        continue;
      }
      ++meshes;
      EXPECT_EQ(served.mesh->triangles, once.mesh->triangles);
      ASSERT_EQ(served.mesh->vertices_m.size(), once.mesh->vertices_m.size());
      for (std::size_t v = 0; v < once.mesh->vertices_m.size(); ++v) {
        EXPECT_EQ(served.mesh->vertices_m[v], once.mesh->vertices_m[v]);
      }
    }
  }
  // The corpus has seven well-formed meshes and, at least, the PLY whose
  // property line crashes assimp and the one refused before assimp.
  EXPECT_GE(meshes, 14);
  EXPECT_GE(errors, 4);
  EXPECT_GE(reader_failures, 2);
  EXPECT_EQ(reader.processesStarted(), 1 + reader_failures - (last_failed ? 1 : 0));
}

}  // namespace
}  // namespace vine::scenes
