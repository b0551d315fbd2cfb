// Fuzz harness: mesh files through assimp (scenes/mesh.h). The format the
// loader is told follows the content, so that the shipped files are seeds as
// they are and a mutation of the first bytes reaches another importer:
// "ply" -> PLY, "glTF" -> GLB, "{" -> glTF, "solid" or a NUL byte -> STL
// (ASCII or binary), anything else -> OBJ. A mesh that loads must keep the
// TriangleMesh invariant: finite vertices and in-range, non-degenerate
// triangles. assimp runs in a child process (scenes/isolated_call.h), so a
// file that hangs or crashes assimp is an error of the loader here.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_check.h"
#include "scenes/mesh.h"

namespace {

// Below libFuzzer's 1 s hang limit: an input that hangs assimp must end as
// the loader's error, not as a fuzzer timeout.
constexpr double kTimeLimitS = 0.5;

const char* formatOf(std::string_view d) {
  if (d.starts_with("ply")) return ".ply";
  if (d.starts_with("glTF")) return ".glb";
  if (d.starts_with("{")) return ".gltf";
  if (d.starts_with("solid") || (!d.empty() && d.front() == '\0')) return ".stl";
  return ".obj";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const std::string extension = formatOf(bytes);
  const vine::scenes::MeshLoad load =
      vine::scenes::loadTriangleMeshFromMemory(data, size, extension, "mesh" + extension, 1.0, kTimeLimitS);
  if (load.mesh.has_value() == !load.error.empty()) vine::fuzz::fail("a mesh together with an error, or neither");
  if (!load.mesh) return 0;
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
