#pragma once
// 4DO (HoxelDraw 4DO specification v1), the native 4D mesh format.
#include <fourveo/mesh/tetmesh4.h>

#include <string>
#include <string_view>

namespace fourveo {

/// Parses 4DO text. On failure returns false and sets error to "<sourceName>:<line>: <what>";
/// `out` is then left unchanged. The `orient` frame, when given, is applied to every vertex and
/// normal so the mesh comes back in Fourveo's x right, y up, z forward, w over.
bool parse4do(std::string_view text, const std::string &sourceName, TetMesh4 &out,
              std::string *error);
/// Reads a 4DO file (see parse4do); a file that cannot be opened gives "<path>: <reason>".
bool read4do(const std::string &path, TetMesh4 &out, std::string *error);

/// Writes 4DO text: `4DO 1`, v/vn/vt/co, one tformat, t, c and p commands. Reading the result
/// back gives the same mesh.
std::string format4do(const TetMesh4 &mesh, std::string_view headerComment = {});
/// Writes a 4DO file atomically (temporary file, then rename).
bool write4do(const std::string &path, const TetMesh4 &mesh, std::string *error,
              std::string_view headerComment = {});

} // namespace fourveo
