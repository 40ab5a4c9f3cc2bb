#pragma once
// OBJ text rewritten, before assimp reads it, into a plain form whose every index is checked.
//
// assimp 5.2.5 (Debian 12) leaks the meshes it has already made when a later one holds a vertex
// index out of range, or a line statement of one vertex (assimp issue 4131, fixed upstream in
// 2024); a hostile upload would leak a little server memory each time. Its tokenizer also reads
// "1.5", "+3" or "007" in a face as several indices. Here each statement is read once, by the OBJ
// grammar, and written back so that assimp's reading of it is the plain one:
//   - "v" with 3, 4 or 6 numbers, "vt" with 2 or 3, "vn" with 3: the number tokens as written (so
//     assimp parses the same digits);
//   - "f": each corner v[/[vt][/vn]] with v resolved to its positive index (relative ones against
//     the vertices read so far) and checked against every vertex of the file; vt and vn written as
//     canonical integers;
//   - line ("l") and point ("p") statements and comments are dropped (not surfaces), as is any
//     other statement starting with f, l, p or v; every other line (o, g, usemtl, mtllib, s, ...)
//     is kept as written, trimmed.
// Continuation lines (a trailing backslash) are joined. Real files read as before: the same
// vertices and faces in the same order, so the same triangles.
#include <string>
#include <string_view>

namespace vp {

/// The canonical text of an OBJ file; throws bad_input ("OBJ line N: ...") for a statement that
/// breaks the grammar or an index out of range.
std::string canonical_obj(std::string_view text);

}  // namespace vp
