// Mesh input: OFF, PLY and STL through our own readers; OBJ and glTF/GLB through assimp, from a
// sandboxed I/O system: the importer sees the file's bytes and, for a glTF read from disk, only
// sibling files of the same folder (no absolute paths, no "..").
#include "mesh/load_mesh.h"

#include <assimp/BaseImporter.h>
#include <assimp/importerdesc.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/IOStream.hpp>
#include <assimp/IOSystem.hpp>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cstring>
#include <fstream>
#include <memory>
#include <new>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "common/error.h"
#include "mesh/canonical_obj.h"
#include "mesh/mesh_header_checks.h"
#include "mesh/printable_text.h"
#include "mesh/read_off.h"
#include "mesh/read_ply.h"
#include "mesh/read_stl.h"
#include "mesh/weld_vertices.h"

namespace vp {

namespace {

constexpr const char* kMainName = "model";

class MemoryStream : public Assimp::IOStream {
 public:
  explicit MemoryStream(std::vector<std::byte> bytes) : bytes_(std::move(bytes)) {}
  size_t Read(void* buffer, size_t size, size_t count) override {
    if (size == 0) return 0;
    const size_t available = (bytes_.size() - position_) / size;
    const size_t n = std::min(count, available);
    std::memcpy(buffer, bytes_.data() + position_, n * size);
    position_ += n * size;
    return n;
  }
  size_t Write(const void*, size_t, size_t) override { return 0; }
  aiReturn Seek(size_t offset, aiOrigin origin) override {
    size_t target = 0;
    switch (origin) {
      case aiOrigin_SET:
        target = offset;
        break;
      case aiOrigin_CUR:
        target = position_ + offset;
        break;
      case aiOrigin_END:
        target = bytes_.size() - offset;
        break;
      default:
        return aiReturn_FAILURE;
    }
    if (target > bytes_.size()) return aiReturn_FAILURE;
    position_ = target;
    return aiReturn_SUCCESS;
  }
  size_t Tell() const override { return position_; }
  size_t FileSize() const override { return bytes_.size(); }
  void Flush() override {}

 private:
  std::vector<std::byte> bytes_;
  size_t position_ = 0;
};

std::vector<std::byte> read_file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorCode::bad_input, "cannot open " + path.string());
  in.seekg(0, std::ios::end);
  const auto size = static_cast<std::size_t>(in.tellg());
  in.seekg(0);
  std::vector<std::byte> bytes(size);
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size));
  if (!in) throw Error(ErrorCode::bad_input, "cannot read " + path.string());
  return bytes;
}

// Serves the main file from memory and, when `sibling_dir` is set, plain file names inside it.
class SandboxedIoSystem : public Assimp::IOSystem {
 public:
  SandboxedIoSystem(std::span<const std::byte> main, std::string main_name,
                    std::optional<std::filesystem::path> sibling_dir)
      : main_(main.begin(), main.end()),
        main_name_(std::move(main_name)),
        sibling_dir_(std::move(sibling_dir)) {}

  bool Exists(const char* file) const override { return resolve(file).has_value(); }
  char getOsSeparator() const override { return '/'; }
  Assimp::IOStream* Open(const char* file, const char* mode) override {
    if (std::strchr(mode, 'w') || std::strchr(mode, 'a')) return nullptr;
    const auto what = resolve(file);
    if (!what) return nullptr;
    if (what->empty()) return new MemoryStream(main_);
    try {
      return new MemoryStream(read_file_bytes(*what));
    } catch (const Error&) {
      return nullptr;
    }
  }
  void Close(Assimp::IOStream* stream) override { delete stream; }

 private:
  // Empty path: the main file. nullopt: refused.
  std::optional<std::filesystem::path> resolve(const char* file) const {
    std::string name = file ? file : "";
    while (name.rfind("./", 0) == 0) name = name.substr(2);
    if (name == main_name_) return std::filesystem::path{};
    if (!sibling_dir_ || name.empty() || name.front() == '/' ||
        name.find('\\') != std::string::npos || name.find("..") != std::string::npos ||
        name.find('/') != std::string::npos) {
      return std::nullopt;
    }
    const auto path = *sibling_dir_ / name;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
    // A link may point anywhere: only a target inside the same folder is a sibling.
    const auto target = std::filesystem::canonical(path, ec);
    if (ec || target.parent_path() != std::filesystem::canonical(*sibling_dir_, ec) || ec) {
      return std::nullopt;
    }
    return target;
  }

  std::vector<std::byte> main_;
  std::string main_name_;
  std::optional<std::filesystem::path> sibling_dir_;
};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

bool is_supported(const std::string& format) {
  static const char* kFormats[] = {"obj", "off", "ply", "stl", "gltf", "glb"};
  return std::any_of(std::begin(kFormats), std::end(kFormats),
                     [&](const char* f) { return format == f; });
}

// Collects all triangles of the scene (node transforms already applied), welding equal positions.
Mesh mesh_from_scene(const aiScene& scene, const LoadOptions& options) {
  std::size_t faces = 0;
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) faces += scene.mMeshes[m]->mNumFaces;
  if (faces > options.max_triangles) {
    throw Error(ErrorCode::too_large, "mesh has " + std::to_string(faces) +
                                          " triangles, over the limit of " +
                                          std::to_string(options.max_triangles));
  }
  Mesh mesh;
  VertexWelder welder(mesh);
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh& in = *scene.mMeshes[m];
    std::vector<std::uint32_t> index_of(in.mNumVertices);
    for (unsigned v = 0; v < in.mNumVertices; ++v) {
      index_of[v] = welder.index_of({in.mVertices[v].x, in.mVertices[v].y, in.mVertices[v].z});
    }
    for (unsigned f = 0; f < in.mNumFaces; ++f) {
      const aiFace& face = in.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines are not surfaces
      Triangle t{};
      for (int k = 0; k < 3; ++k) {
        const unsigned i = face.mIndices[k];
        if (i >= in.mNumVertices) {
          throw Error(ErrorCode::bad_input, "face " + std::to_string(f) + " refers to vertex " +
                                                std::to_string(i) + " of " +
                                                std::to_string(in.mNumVertices));
        }
        t[k] = index_of[i];
      }
      mesh.triangles.push_back(t);
    }
  }
  return mesh;
}

// Primitive flags of every mesh from its faces' sizes (1 point, 2 line, 3 triangle, more polygon).
void recount_primitive_types(const aiScene& scene) {
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    aiMesh* mesh = scene.mMeshes[m];
    if (!mesh || !mesh->mFaces) continue;  // validation reports it
    unsigned types = 0;
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const unsigned n = mesh->mFaces[f].mNumIndices;
      types |= n == 1   ? aiPrimitiveType_POINT
               : n == 2 ? aiPrimitiveType_LINE
               : n == 3 ? aiPrimitiveType_TRIANGLE
                        : aiPrimitiveType_POLYGON;
    }
    mesh->mPrimitiveTypes = types;
  }
}

LoadedMesh import(std::span<const std::byte> bytes, const std::string& format,
                  const LoadOptions& options, std::optional<std::filesystem::path> sibling_dir) {
  check_declared_counts(bytes, format, options.max_triangles);
  if (format == "off" || format == "ply" || format == "stl") {
    Mesh mesh = format == "off"
                    ? read_off({reinterpret_cast<const char*>(bytes.data()), bytes.size()})
                : format == "ply" ? read_ply(bytes)
                                  : read_stl(bytes);
    LoadedMesh loaded = validate_mesh(std::move(mesh), options);
    loaded.format = format;
    return loaded;
  }
  // Declared before the importer so they outlive it (unregistering does not delete them).
  std::vector<std::unique_ptr<Assimp::BaseImporter>> other_formats;
  Assimp::Importer importer;
  // Only the reader of the named format may see the bytes: assimp would otherwise fall back to
  // guessing among its dozens of readers, so a ".gltf" upload could reach any of them.
  std::vector<Assimp::BaseImporter*> unwanted;
  for (std::size_t i = 0; i < importer.GetImporterCount(); ++i) {
    const aiImporterDesc* info = importer.GetImporterInfo(i);
    std::istringstream extensions(info && info->mFileExtensions ? info->mFileExtensions : "");
    std::string extension;
    bool reads_format = false;
    while (extensions >> extension) reads_format = reads_format || extension == format;
    if (!reads_format) unwanted.push_back(importer.GetImporter(i));
  }
  for (Assimp::BaseImporter* reader : unwanted) {
    if (importer.UnregisterLoader(reader) == aiReturn_SUCCESS) other_formats.emplace_back(reader);
  }
  const std::string main_name = std::string(kMainName) + "." + format;
  {
    // assimp reads OBJ only in the form canonical_obj writes (every index checked first). The
    // handler keeps its own copy, so the rewritten text is freed before assimp parses.
    std::string canonical;
    std::span<const std::byte> main = bytes;
    if (format == "obj") {
      canonical = canonical_obj({reinterpret_cast<const char*>(bytes.data()), bytes.size()});
      main = std::as_bytes(std::span(canonical));
    }
    importer.SetIOHandler(new SandboxedIoSystem(main, main_name, std::move(sibling_dir)));
  }
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  // Validation first: the later steps index without checking, and hostile files carry bad indices.
  const unsigned flags = aiProcess_ValidateDataStructure | aiProcess_Triangulate |
                         aiProcess_PreTransformVertices | aiProcess_SortByPType;
  const aiScene* scene = nullptr;
  if (format == "obj") {
    // assimp 5.2's OBJ reader keeps two-vertex faces (`f a b`, common in real models) in a mesh
    // whose flags claim polygons only, and its own validation then refuses the file. Import,
    // recount the flags from the faces, and only then validate and post-process.
    scene = importer.ReadFile(main_name, 0);
    if (scene) {
      recount_primitive_types(*importer.GetScene());
      scene = importer.ApplyPostProcessing(flags);
    }
  } else {
    scene = importer.ReadFile(main_name, flags);
  }
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0) {
    std::string why = importer.GetErrorString();
    if (why.empty()) why = "no geometry";
    throw Error(ErrorCode::bad_input, "cannot read " + format + " mesh: " + why);
  }
  LoadedMesh loaded = validate_mesh(mesh_from_scene(*scene, options), options);
  loaded.format = format;
  return loaded;
}

}  // namespace

std::string sniff_mesh_format(std::span<const std::byte> bytes) {
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()),
                              std::min<std::size_t>(bytes.size(), 4096));
  auto starts = [&](std::string_view prefix) { return text.substr(0, prefix.size()) == prefix; };
  std::size_t first = text.find_first_not_of(" \t\r\n");
  const std::string_view trimmed =
      first == std::string_view::npos ? std::string_view{} : text.substr(first);
  if (starts("glTF")) return "glb";
  if (starts("ply")) return "ply";
  if (starts("OFF") || starts("COFF") || starts("NOFF") || starts("CNOFF")) return "off";
  if (bytes.size() >= 84) {
    std::uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, 4);
    if (84 + 50ull * count == bytes.size()) return "stl";
  }
  if (starts("solid") && text.find("facet") != std::string_view::npos) return "stl";
  if (!trimmed.empty() && trimmed.front() == '{' &&
      text.find("\"asset\"") != std::string_view::npos) {
    return "gltf";
  }
  for (const char* key : {"\nv ", "\nf ", "\nvn ", "\no ", "\ng "}) {
    if (text.find(key) != std::string_view::npos || starts(key + 1)) return "obj";
  }
  return {};
}

namespace {

// Runs a load so that every failure leaves as a vp::Error whose message is one printable line:
// messages quote file names and parser complaints, and both come from the input.
template <typename Load>
LoadedMesh with_clean_errors(Load load) {
  try {
    return load();
  } catch (const Error& e) {
    throw Error(e.code(), printable_text(e.what()));
  } catch (const std::bad_alloc&) {
    throw Error(ErrorCode::too_large, "not enough memory to load the mesh");
  } catch (const std::length_error& e) {
    throw Error(ErrorCode::bad_input, printable_text(std::string("mesh too large: ") + e.what()));
  }
}

LoadedMesh load_memory_unchecked(std::span<const std::byte> bytes, std::string_view format_hint,
                                 const LoadOptions& options) {
  if (bytes.empty()) throw Error(ErrorCode::bad_input, "empty mesh file");
  std::string format = lower(std::string(format_hint));
  if (!format.empty() && format.front() == '.') format.erase(0, 1);
  if (format.empty()) format = sniff_mesh_format(bytes);
  if (format.empty()) {
    throw Error(ErrorCode::unsupported_format,
                "not a mesh file of a known format (OBJ, OFF, PLY, STL, glTF, GLB)");
  }
  if (!is_supported(format)) {
    throw Error(ErrorCode::unsupported_format,
                "unsupported mesh format '" + format + "' (OBJ, OFF, PLY, STL, glTF, GLB)");
  }
  return import(bytes, format, options, std::nullopt);
}

LoadedMesh load_file_unchecked(const std::filesystem::path& path, const LoadOptions& options) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw Error(ErrorCode::bad_input, "no such file: " + path.string());
  }
  const auto bytes = read_file_bytes(path);
  if (bytes.empty()) throw Error(ErrorCode::bad_input, "empty mesh file: " + path.string());
  std::string format = lower(path.extension().string());
  if (!format.empty()) format.erase(0, 1);
  if (!is_supported(format)) format = sniff_mesh_format(bytes);
  if (format.empty()) {
    throw Error(
        ErrorCode::unsupported_format,
        path.string() + " is not a mesh file of a known format (OBJ, OFF, PLY, STL, glTF, GLB)");
  }
  try {
    return import(bytes, format, options,
                  path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path());
  } catch (const Error& e) {
    throw Error(e.code(), path.filename().string() + ": " + e.what());
  }
}

}  // namespace

LoadedMesh load_mesh_memory(std::span<const std::byte> bytes, std::string_view format_hint,
                            const LoadOptions& options) {
  return with_clean_errors([&] { return load_memory_unchecked(bytes, format_hint, options); });
}

LoadedMesh load_mesh_file(const std::filesystem::path& path, const LoadOptions& options) {
  return with_clean_errors([&] { return load_file_unchecked(path, options); });
}

}  // namespace vp
