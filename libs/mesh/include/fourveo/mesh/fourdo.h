#pragma once
// 4DO (HoxelDraw 4DO specification v1), the native 4D mesh format.
#include <fourveo/mesh/tetmesh4.h>

#include <string>
#include <string_view>

namespace fourveo {

/// Parses 4DO text. On failure returns false and sets error to "<sourceName>:<line>: <what>";
/// `out` is then left unchanged. The `orient` frame, when given, is applied to every vertex and
/// normal so the mesh comes back in Fourveo's x right, y up, z forward, w over; the stored winding
/// is kept (4DO defines it as seen in that physical frame).
///
/// TetMesh4 keeps normals, texture coordinates and colours per vertex. When the file indexes them
/// separately (`tformat v/vn/vt` with other indices than the position's) or per tetrahedron or
/// polyline (`tformat vt v`, `pformat co v`), each position keeps its own index for the first
/// combination it is used with and gets a copy (appended to the vertex array) for every further
/// combination, so nothing is lost. A vertex no tetrahedron or polyline uses takes the attribute
/// with its own index when the file lists as many of that attribute as positions. Per-tetrahedron
/// colours (`tformat co ...`) go to tetColors, `usemtl` to tetMaterial / materials (in order of
/// first use; a bare `usemtl`, written by format4do, means no material again).
bool parse4do(std::string_view text, const std::string &sourceName, TetMesh4 &out,
              std::string *error);
/// Reads a 4DO file (see parse4do); a file that cannot be opened gives "<path>: <reason>".
bool read4do(const std::string &path, TetMesh4 &out, std::string *error);

/// Writes 4DO text: `4DO 1`, the header comment as `#` lines, mtllib, v/vn/vt/co (doubles in
/// shortest round-trip form), one tformat (for example `tformat co v/vn`, every vertex attribute
/// with its position's index), usemtl, t, c and p commands. Reading the result back gives the same
/// mesh, bit for bit, as long as the materials list is in order of first use.
/// A position, normal or texture coordinate that is inf or NaN is never written: the result is
/// then empty (4DO text always has its header), with `error` (when given) naming the number.
std::string format4do(const TetMesh4 &mesh, std::string_view headerComment = {},
                      std::string *error = nullptr);
/// Writes a 4DO file atomically (temporary file, then rename); refuses like format4do, writing
/// nothing.
bool write4do(const std::string &path, const TetMesh4 &mesh, std::string *error,
              std::string_view headerComment = {});

} // namespace fourveo
