// libFuzzer target: arbitrary bytes through load_mesh_memory with one format hint (VP_FUZZ_FORMAT,
// empty: sniffing). Any typed vp::Error is a correct answer; a crash, a sanitizer report, a hang,
// an untyped exception, an internal error or an accepted mesh that breaks the loader's promises is
// a bug.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "common/error.h"
#include "mesh/load_mesh.h"

#ifndef VP_FUZZ_FORMAT
#define VP_FUZZ_FORMAT ""
#endif

namespace {

[[noreturn]] void broken(const char* what) {
  std::fprintf(stderr, "fuzz_load_mesh(%s): %s\n", VP_FUZZ_FORMAT, what);
  std::abort();
}

// What load_mesh_memory promises of an accepted mesh (load_mesh.h).
void check_loaded(const vp::LoadedMesh& loaded) {
  const vp::Mesh& m = loaded.mesh;
  if (m.triangles.empty() || m.vertices.empty()) broken("accepted an empty mesh");
  for (const auto& v : m.vertices) {
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
      broken("accepted a non-finite vertex");
  }
  for (const auto& t : m.triangles) {
    for (const auto i : t) {
      if (i >= m.vertices.size()) broken("accepted an index out of range");
    }
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) broken("accepted a degenerate triangle");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(data), size);
  vp::LoadOptions options;
  options.max_triangles = 200'000;  // keeps each run fast; the limit path itself is exercised
  try {
    check_loaded(vp::load_mesh_memory(bytes, VP_FUZZ_FORMAT, options));
  } catch (const vp::Error& e) {
    if (e.code() == vp::ErrorCode::internal) broken(e.what());
  } catch (const std::exception& e) {
    broken(e.what());
  }
  return 0;
}
