// Fuzz harness: mesh files through assimp (scenes/mesh.h). The format the
// loader is told follows the content, so that the shipped files are seeds as
// they are and a mutation of the first bytes reaches another importer:
// "ply" -> PLY, "glTF" -> GLB, "{" -> glTF, "solid" or a NUL byte -> STL
// (ASCII or binary), anything else -> OBJ. A mesh that loads must keep the
// TriangleMesh invariant: finite vertices and in-range, non-degenerate
// triangles.
//
// The read is loadTriangleMeshFromMemory's, with its checks and messages,
// through a MeshReaderProcess: assimp runs in one child process for read
// after read, not in a fresh one per read (a fork and an exit per read cost
// 20-70 times the read), and a file that hangs or crashes assimp is an error
// of the loader, after which the next read starts a new child. The child's
// memory bound is 1 GB, not the loader's 4 GB, so that assimp's requests for
// gigabytes fail there before they reach libFuzzer's 2 GB malloc limit,
// which the child inherits: under ASan with allocator_may_return_null=1 and
// tests/asan_throwing_new.cpp, as glibc's malloc and libstdc++'s new do. A
// child that ends with an exit status instead (a sanitizer's report: ASan
// and UBSan exit with 1) fails the harness, so that the fuzzer keeps the
// input. At exit the harness prints how many reads assimp crashed, hung,
// threw or ran out of memory on.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

#include "fuzz_check.h"
#include "scenes/mesh.h"

namespace {

// Below libFuzzer's 1 s hang limit: an input that hangs assimp must end as
// the loader's error, not as a fuzzer timeout. Every such input costs the
// whole limit, and they set the campaign's rate (31 of 6798 reads in a 60 s
// run at 0.5 s, a quarter of its time). Of the 148 inputs that run kept,
// the slowest that finished took 99 ms, a new reader child's start included.
constexpr double kTimeLimitS = 0.2;
constexpr std::uint64_t kMemoryLimitBytes = std::uint64_t{1} << 30;

const char* formatOf(std::string_view d) {
  if (d.starts_with("ply")) return ".ply";
  if (d.starts_with("glTF")) return ".glb";
  if (d.starts_with("{")) return ".gltf";
  if (d.starts_with("solid") || (!d.empty() && d.front() == '\0')) return ".stl";
  return ".obj";
}

// The reader process and what became of the reads, reported at exit.
struct Campaign {
  vine::scenes::MeshReaderProcess reader{kMemoryLimitBytes};
  long reads = 0;
  long meshes = 0;
  long crashed = 0;    // assimp crashed the reader process
  long timed_out = 0;  // assimp did not finish within kTimeLimitS
  long threw = 0;      // an exception left assimp's import
  long memory = 0;     // assimp wanted more than kMemoryLimitBytes
  ~Campaign() {
    std::fprintf(stderr,
                 "mesh harness: %ld reads, %ld meshes; assimp crashed on %ld, did not finish within %.1f s on %ld, threw "
                 "on %ld, wanted more than its memory on %ld (each an error of the loader); %d reader processes started\n",
                 reads, meshes, crashed, kTimeLimitS, timed_out, threw, memory, reader.processesStarted());
  }
};

// The loader's words for a reader process that gave no answer; matched at
// the start only, since assimp's own errors quote the file's bytes.
void count(Campaign& c, const std::string& name, const std::string& error) {
  const std::string reader = "cannot read mesh '" + name + "': the reader (assimp) ";
  const auto says = [&](std::string_view what) { return error.starts_with(reader + std::string(what)); };
  if (says("crashed")) ++c.crashed;
  if (says("did not finish")) ++c.timed_out;
  if (says("failed (an exception)")) ++c.threw;
  if (says("needs more than")) ++c.memory;
  if (says("failed (exit status")) vine::fuzz::fail("the reader's process reported: " + error);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Campaign campaign;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const std::string extension = formatOf(bytes);
  const std::string name = "mesh" + extension;
  const vine::scenes::MeshLoad load = campaign.reader.read(data, size, extension, name, 1.0, kTimeLimitS);
  ++campaign.reads;
  if (load.mesh.has_value() == !load.error.empty()) vine::fuzz::fail("a mesh together with an error, or neither");
  if (!load.mesh) {
    count(campaign, name, load.error);
    return 0;
  }
  ++campaign.meshes;
  const auto& m = *load.mesh;
  if (m.triangles.empty()) vine::fuzz::fail("a mesh without triangles");
  for (const auto& v : m.vertices_m) {
    if (!v.allFinite()) vine::fuzz::fail("a non-finite vertex");
  }
  for (const auto& t : m.triangles) {
    for (const std::uint32_t i : t) {
      if (i >= m.vertices_m.size()) vine::fuzz::fail("a triangle index past the vertices");
    }
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) vine::fuzz::fail("a degenerate triangle");
  }
  return 0;
}
