#pragma once
// OBJ to TriMesh3: polygons triangulated, normals and texture coordinates kept, `l` polylines
// kept as segments; numbers read exactly (std::from_chars), statements checked, every error with
// its line.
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
/// corner has one. Each `o` or `g` statement starts a section; when more than one section has
/// faces, triangleGroup numbers them in file order (0, 1, …). Materials and `p` points are
/// ignored. Faces have at most 255 corners.
bool parseObj(std::string_view text, const std::string &sourceName, TriMesh3 &out,
              std::string *error);
/// parseObj of the file at `path`, read in pieces as it is parsed, so the memory is the mesh and
/// not the text too; only a regular file is read (libs/mesh file_io.h).
bool readObj(const std::string &path, TriMesh3 &out, std::string *error);

} // namespace fourveo::formats
