#include "scenes/mesh.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "scenes/isolated_call.h"
#include "scenes/schema.h"

namespace vine::scenes {

namespace fs = std::filesystem;

namespace {

std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

bool isInside(const fs::path& file, const fs::path& root) {
  const auto [r, f] = std::mismatch(root.begin(), root.end(), file.begin(), file.end());
  return r == root.end();
}

}  // namespace

AssetRoots assetRootsFor(const std::string& scene_file) {
  AssetRoots out;
  std::error_code ec;
  const fs::path dir = fs::weakly_canonical(fs::absolute(fs::path(scene_file), ec).parent_path(), ec);
  out.roots.push_back(dir);
  for (fs::path p = dir; !p.empty(); p = p.parent_path()) {
    if (fs::is_directory(p / "assets", ec)) {
      out.roots.push_back(fs::weakly_canonical(p / "assets", ec));
      break;
    }
    if (p == p.root_path()) break;
  }
  return out;
}

ResolvedPath resolveAssetPath(const AssetRoots& roots, const std::string& scene_file, const std::string& reference) {
  std::error_code ec;
  fs::path p(reference);
  if (p.is_relative()) p = fs::absolute(fs::path(scene_file), ec).parent_path() / p;
  const fs::path canonical = fs::weakly_canonical(p, ec);
  bool inside = false;
  for (const fs::path& root : roots.roots) inside = inside || isInside(canonical, root);
  if (!inside) {
    std::string list;
    for (const fs::path& root : roots.roots) list += (list.empty() ? "" : ", ") + root.string();
    return {"", "mesh '" + reference + "' is outside the asset roots (" + list + ")"};
  }
  if (!fs::is_regular_file(canonical, ec)) return {"", "mesh file not found: '" + reference + "'"};
  return {canonical.string(), ""};
}

bool isSupportedMeshExtension(const std::string& path) {
  const std::string ext = lowerExtension(path);
  return ext == ".obj" || ext == ".stl" || ext == ".ply" || ext == ".gltf" || ext == ".glb";
}

namespace {

// PreTransformVertices bakes the node hierarchy into world-of-file
// coordinates, so multi-node glTF files arrive as placed by their author;
// ValidateDataStructure makes assimp refuse a file whose indices or counts
// do not hold together instead of handing them on.
constexpr unsigned kImportFlags =
    aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices | aiProcess_SortByPType |
    aiProcess_ValidateDataStructure;

std::string vertexText(const Eigen::Vector3d& v) {
  return "(" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + ")";
}

MeshLoad collectTriangles(const aiScene* scene, const Assimp::Importer& importer, const std::string& name,
                          double scale) {
  if (scene == nullptr) return {std::nullopt, std::string("cannot read mesh: ") + importer.GetErrorString()};
  TriangleMesh out;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    const auto base = static_cast<std::uint32_t>(out.vertices_m.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      const Eigen::Vector3d file_units(static_cast<double>(p.x), static_cast<double>(p.y), static_cast<double>(p.z));
      const Eigen::Vector3d si = scale * file_units;
      // Bullet builds its trees from these; one NaN there poisons every contact.
      if (!si.allFinite()) {
        const std::string where = file_units.allFinite() ? " after scaling by " + num(scale) : "";
        return {std::nullopt, "mesh has a vertex that is not finite" + where + ": " + vertexText(file_units) +
                                  " in '" + name + "'"};
      }
      out.vertices_m.push_back(si);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines of mixed files
      for (unsigned k = 0; k < 3; ++k) {
        if (face.mIndices[k] >= mesh->mNumVertices) {
          return {std::nullopt, "mesh face " + std::to_string(f) + " refers to vertex " +
                                    std::to_string(face.mIndices[k]) + " of " + std::to_string(mesh->mNumVertices) +
                                    " in '" + name + "'"};
        }
      }
      const std::array<std::uint32_t, 3> tri{base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]};
      if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) continue;
      out.triangles.push_back(tri);
    }
  }
  if (out.triangles.empty()) return {std::nullopt, "mesh has no triangles: '" + name + "'"};
  return {std::move(out), ""};
}

// The child's answer on the pipe: 'E' and the error text, or 'M', the vertex
// and triangle counts (std::uint64_t) and their raw doubles and indices.
std::string encode(const MeshLoad& load) {
  if (!load.mesh) return "E" + load.error;
  const std::uint64_t nv = load.mesh->vertices_m.size();
  const std::uint64_t nt = load.mesh->triangles.size();
  std::string out = "M";
  out.append(reinterpret_cast<const char*>(&nv), sizeof nv);
  out.append(reinterpret_cast<const char*>(&nt), sizeof nt);
  for (const Eigen::Vector3d& v : load.mesh->vertices_m) out.append(reinterpret_cast<const char*>(v.data()), 3 * sizeof(double));
  for (const auto& t : load.mesh->triangles) out.append(reinterpret_cast<const char*>(t.data()), sizeof t);
  return out;
}

MeshLoad decode(const std::string& bytes, const std::string& name) {
  const MeshLoad malformed{std::nullopt, "the mesh reader's answer for '" + name + "' is malformed"};
  if (bytes.empty()) return malformed;
  if (bytes[0] == 'E') return {std::nullopt, bytes.substr(1)};
  std::uint64_t nv = 0;
  std::uint64_t nt = 0;
  if (bytes[0] != 'M' || bytes.size() < 1 + 2 * sizeof nv) return malformed;
  std::memcpy(&nv, bytes.data() + 1, sizeof nv);
  std::memcpy(&nt, bytes.data() + 1 + sizeof nv, sizeof nt);
  const std::size_t head = 1 + 2 * sizeof nv;
  const std::size_t vertex_bytes = 3 * sizeof(double);
  const std::size_t triangle_bytes = sizeof(std::array<std::uint32_t, 3>);
  if (nv > bytes.size() / vertex_bytes || nt > bytes.size() / triangle_bytes ||
      bytes.size() != head + nv * vertex_bytes + nt * triangle_bytes) {
    return malformed;
  }
  TriangleMesh mesh;
  mesh.vertices_m.resize(nv);
  mesh.triangles.resize(nt);
  const char* p = bytes.data() + head;
  for (Eigen::Vector3d& v : mesh.vertices_m) {
    std::memcpy(v.data(), p, vertex_bytes);
    p += vertex_bytes;
  }
  for (auto& t : mesh.triangles) {
    std::memcpy(t.data(), p, triangle_bytes);
    p += triangle_bytes;
  }
  return {std::move(mesh), ""};
}

// Files that assimp 5.2 mishandles (found by tests/fuzz) are refused from
// their first bytes, before assimp sees them:
// * a PLY header without its end_header line: the PLY reader never returns;
// * a PLY header that declares more element instances than there are bytes
//   after it, each instance taking one at least (an element without
//   properties, an empty line in ASCII, is no use in a mesh): the reader
//   works through the missing ones one by one at the end of the file (a
//   126-byte file declaring 4198340 vertices took 10 s, 1.5 million reads);
// * a binary glTF (GLB, both versions) whose JSON chunk claims more bytes
//   than the file has: the importer allocates and zero-fills that many (up
//   to 4 GB) before it finds out; a 564-byte file claiming 2 GB took 3 s,
//   one claiming 4 GB 20 s (9 s of it clearing pages).
constexpr std::size_t kHeadBytes = 1 << 16;

std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t at = 0;
  while (true) {
    at = line.find_first_not_of(" \t\r", at);
    if (at == std::string_view::npos) return out;
    const std::size_t end = std::min(line.find_first_of(" \t\r", at), line.size());
    out.push_back(line.substr(at, end - at));
    at = end;
  }
}

// The instances that the header's `element NAME COUNT` lines declare.
std::uint64_t plyInstances(std::string_view header) {
  std::uint64_t total = 0;
  for (std::size_t start = 0; start < header.size();) {
    const std::size_t end = std::min(header.find('\n', start), header.size());
    const std::vector<std::string_view> w = words(header.substr(start, end - start));
    start = end + 1;
    std::uint64_t count = 0;
    if (w.size() < 3 || w[0] != "element" ||
        std::from_chars(w[2].data(), w[2].data() + w[2].size(), count).ptr != w[2].data() + w[2].size()) {
      continue;
    }
    total = count > std::numeric_limits<std::uint64_t>::max() - total ? std::numeric_limits<std::uint64_t>::max()
                                                                       : total + count;
  }
  return total;
}

std::string plyHeaderProblem(std::string_view head, std::uint64_t file_size, const std::string& name) {
  for (std::size_t at = head.find("end_header"); at != std::string_view::npos; at = head.find("end_header", at + 1)) {
    const bool starts_line = at > 0 && head[at - 1] == '\n';
    std::size_t after = at + std::string_view("end_header").size();
    const bool ends_line = after < head.size() && (head[after] == '\n' || head[after] == '\r');
    if (!starts_line || !ends_line) continue;
    if (head[after] == '\r' && after + 1 < head.size() && head[after + 1] == '\n') ++after;
    const std::uint64_t data = file_size - (after + 1);
    const std::uint64_t instances = plyInstances(head.substr(0, at));
    if (instances <= data) return "";
    return "cannot read mesh '" + name + "': its PLY header declares " + std::to_string(instances) +
           " element instances, but only " + std::to_string(data) + " bytes follow it";
  }
  return "cannot read mesh '" + name + "': its PLY header has no end_header line in the first " +
         std::to_string(kHeadBytes) + " bytes";
}

// A GLB file: "glTF", its version, its length, then (both versions) the
// JSON chunk's length at byte 12 and its content from byte 20.
constexpr std::size_t kGlbHeadBytes = 20;

std::string glbHeaderProblem(std::string_view head, std::uint64_t file_size, const std::string& name) {
  if (head.size() < kGlbHeadBytes || !head.starts_with("glTF")) return "";
  std::uint64_t chunk = 0;
  for (int k = 3; k >= 0; --k) chunk = chunk << 8 | static_cast<unsigned char>(head[12 + static_cast<std::size_t>(k)]);
  if (chunk <= file_size - kGlbHeadBytes) return "";
  return "cannot read mesh '" + name + "': its GLB header gives its JSON chunk " + std::to_string(chunk) +
         " bytes, but the file has " + std::to_string(file_size - kGlbHeadBytes) + " after the headers";
}

// `head`: the file's first bytes (up to kHeadBytes) of file_size.
std::string headerProblem(std::string_view head, std::uint64_t file_size, bool ply, const std::string& name) {
  if (ply) {
    if (std::string problem = plyHeaderProblem(head, file_size, name); !problem.empty()) return problem;
  }
  return glbHeaderProblem(head, file_size, name);
}

// The reader's answer; assimp reports an allocation that the child's memory
// bound refused as its error "std::bad_alloc", which is told with the bound.
MeshLoad answerOf(const IsolatedResult& r, const std::string& name, std::uint64_t memory_limit_bytes) {
  if (!r.output) return {std::nullopt, "cannot read mesh '" + name + "': the reader (assimp) " + r.error};
  MeshLoad load = decode(*r.output, name);
  if (load.error == "cannot read mesh: std::bad_alloc") {
    load.error = "cannot read mesh '" + name + "': the reader (assimp) needs more than the " +
                 num(static_cast<double>(memory_limit_bytes) / (1 << 30)) + " GB of memory a mesh read may take";
  }
  return load;
}

MeshLoad readIsolated(const std::function<MeshLoad()>& read, const std::string& name, double time_limit_s) {
  return answerOf(runIsolated([&read] { return encode(read()); }, time_limit_s, kMeshReadMemoryBytes), name,
                  kMeshReadMemoryBytes);
}

// assimp's format hint: the extension without its dot.
std::string formatHint(const std::string& extension) {
  return extension.empty() || extension.front() != '.' ? extension : extension.substr(1);
}

std::string headerProblemInMemory(const void* data, std::size_t size, const std::string& hint, const std::string& name) {
  return headerProblem(std::string_view(static_cast<const char*>(data), std::min(size, kHeadBytes)), size,
                       lowerExtension("x." + hint) == ".ply", name);
}

MeshLoad importFromMemory(const void* data, std::size_t size, const std::string& hint, const std::string& name,
                          double scale) {
  Assimp::Importer importer;
  return collectTriangles(importer.ReadFileFromMemory(data, size, kImportFlags, hint.c_str()), importer, name, scale);
}

// A request to a MeshReaderProcess: the hint and the name, each ended by a
// NUL byte, the scale (a double's bytes), then the file's bytes.
std::string meshRequest(const void* data, std::size_t size, const std::string& hint, const std::string& name,
                        double scale) {
  std::string out = hint + '\0' + name + '\0';
  out.append(reinterpret_cast<const char*>(&scale), sizeof scale);
  out.append(static_cast<const char*>(data), size);
  return out;
}

std::string serveMeshRequest(const std::string& request) {
  const std::size_t hint_end = request.find('\0');
  const std::size_t name_end = request.find('\0', hint_end + 1);
  const std::size_t data_at = name_end + 1 + sizeof(double);
  if (hint_end == std::string::npos || name_end == std::string::npos || data_at > request.size()) {
    throw std::invalid_argument("malformed mesh request");
  }
  double scale = 0.0;
  std::memcpy(&scale, request.data() + name_end + 1, sizeof scale);
  return encode(importFromMemory(request.data() + data_at, request.size() - data_at, request.substr(0, hint_end),
                                 request.substr(hint_end + 1, name_end - hint_end - 1), scale));
}

}  // namespace

MeshLoad loadTriangleMesh(const std::string& path, double scale, double time_limit_s) {
  {
    std::ifstream in(path, std::ios::binary);
    std::string head(kHeadBytes, '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(in.gcount()));
    std::error_code ec;
    const std::uintmax_t size = fs::file_size(path, ec);
    if (std::string problem = headerProblem(head, ec ? head.size() : size, lowerExtension(path) == ".ply", path);
        !problem.empty()) {
      return {std::nullopt, problem};
    }
  }
  return readIsolated(
      [&] {
        Assimp::Importer importer;
        return collectTriangles(importer.ReadFile(path, kImportFlags), importer, path, scale);
      },
      path, time_limit_s);
}

MeshLoad loadTriangleMeshFromMemory(const void* data, std::size_t size, const std::string& extension,
                                    const std::string& name, double scale, double time_limit_s) {
  const std::string hint = formatHint(extension);
  if (std::string problem = headerProblemInMemory(data, size, hint, name); !problem.empty()) return {std::nullopt, problem};
  return readIsolated([&] { return importFromMemory(data, size, hint, name, scale); }, name, time_limit_s);
}

MeshReaderProcess::MeshReaderProcess(std::uint64_t memory_limit_bytes)
    : server_(serveMeshRequest, memory_limit_bytes), memory_limit_bytes_(memory_limit_bytes) {}

MeshLoad MeshReaderProcess::read(const void* data, std::size_t size, const std::string& extension,
                                 const std::string& name, double scale, double time_limit_s) {
  const std::string hint = formatHint(extension);
  if (std::string problem = headerProblemInMemory(data, size, hint, name); !problem.empty()) return {std::nullopt, problem};
  return answerOf(server_.call(meshRequest(data, size, hint, name, scale), time_limit_s), name, memory_limit_bytes_);
}

}  // namespace vine::scenes
