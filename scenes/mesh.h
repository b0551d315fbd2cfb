// mesh: loads triangle meshes (OBJ, STL, PLY, glTF/GLB) through assimp and
// enforces where mesh files may live.
//
// Asset-root rule (docs/file-formats.md, "Mesh paths"): a mesh path in a
// scene is resolved relative to the scene file's directory D. After
// resolving `..` and symbolic links, the file must lie inside D (or below
// it), or inside the project asset root: the `assets/` directory of the
// nearest ancestor of D (D itself included) that has one. Absolute paths
// follow the same rule. Anything else is refused, so a scene cannot make a
// run read arbitrary files.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "scenes/diagnostic.h"
#include "scenes/geometry.h"
#include "scenes/isolated_call.h"

namespace vine::scenes {

struct AssetRoots {
  std::vector<std::filesystem::path> roots;  // canonical directories
};

AssetRoots assetRootsFor(const std::string& scene_file);

// Canonical path of `reference` (as written in the scene), or the reason it
// is refused ("mesh file not found", "outside the asset roots").
struct ResolvedPath {
  std::string path;   // set on success
  std::string error;  // set on failure
};
ResolvedPath resolveAssetPath(const AssetRoots& roots, const std::string& scene_file, const std::string& reference);

// Extensions accepted: .obj .stl .ply .gltf .glb (case-insensitive).
bool isSupportedMeshExtension(const std::string& path);

// All triangles of all meshes in the file, node transforms applied, scaled
// by `scale` (file units -> m). Error text on failure: the file cannot be
// read, has no triangles, or has a vertex that is not finite (NaN or inf in
// the file, or a finite value that the scale overflows). assimp reads the
// file in a child process (isolated_call.h), so a file that hangs or crashes
// it is an error too, after at most time_limit_s [s], and so is one for
// which assimp wants more than kMeshReadMemoryBytes of memory.
struct MeshLoad {
  std::optional<TriangleMesh> mesh;
  std::string error;
};
inline constexpr double kMeshReadLimitS = 60.0;  // a 10^6-triangle OBJ reads in about 2 s here
inline constexpr std::uint64_t kMeshReadMemoryBytes = std::uint64_t{4} << 30;  // [B] beyond vinesim's own
MeshLoad loadTriangleMesh(const std::string& path, double scale, double time_limit_s = kMeshReadLimitS);

// The same from bytes in memory; `extension` (".obj", ".stl", ...) tells
// assimp the format, `name` is used in messages. For the fuzz harness.
MeshLoad loadTriangleMeshFromMemory(const void* data, std::size_t size, const std::string& extension,
                                    const std::string& name, double scale, double time_limit_s = kMeshReadLimitS);

// loadTriangleMeshFromMemory's read, with the same checks, answers and
// messages, but assimp runs in one child process for call after call (a new
// one after a crash or a time-out: IsolatedServer), not one per call. For the
// mesh fuzz harness, whose 10^6 reads would otherwise cost a fork and an exit
// each. What one read leaves in assimp's state meets the next; the memory
// bound is the child's, for all its reads.
class MeshReaderProcess {
 public:
  explicit MeshReaderProcess(std::uint64_t memory_limit_bytes = kMeshReadMemoryBytes);
  MeshLoad read(const void* data, std::size_t size, const std::string& extension, const std::string& name,
                double scale, double time_limit_s);
  int processesStarted() const { return server_.childrenStarted(); }

 private:
  IsolatedServer server_;
  std::uint64_t memory_limit_bytes_;
};

}  // namespace vine::scenes
