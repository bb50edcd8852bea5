#pragma once
// OBJ text to TriMesh3 with tinyobjloader: polygons triangulated, normals and texture
// coordinates kept, `l` polylines kept as segments.
#include <fourveo/mesh/tetmesh4.h>

#include <string>
#include <string_view>

namespace fourveo::formats {

/// Parses OBJ text. On failure returns false with "<sourceName>:<line>: <what>" (or
/// "<sourceName>: <what>" when no line applies) and leaves `out` unchanged.
///
/// Positions keep the file's vertex order. Texture coordinates are kept when every face corner
/// has one; a vertex used with two different texture coordinates is then duplicated, because
/// TriMesh3 stores them per position. Normals are kept (per corner, as in OBJ) when every face
/// corner has one. Materials and `p` points are ignored.
bool parseObj(std::string_view text, const std::string &sourceName, TriMesh3 &out,
              std::string *error);

} // namespace fourveo::formats
