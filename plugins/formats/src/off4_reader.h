#pragma once
// Reading 4OFF as Stella4D and miratope write it: "4OFF", the counts "V F E C" (faces before
// edges), V vertices "x y z w", F faces "n i0 .. i(n-1)" (vertex loops, 0-based), C cells
// "m f0 .. f(m-1)" (face indices); '#' starts a comment anywhere, blank lines are ignored, and a
// colour after a face or cell (1, 3 or 4 numbers, as OFF allows) is ignored.
// No Qt: the plugin, its tests and the benchmark all call these.
#include <fourveo/mesh/polytope_tetrahedralise.h>
#include <fourveo/mesh/tetmesh4.h>

#include <functional>
#include <string>
#include <string_view>

namespace fourveo::formats {

/// Parses 4OFF text into `out` (with the line of every face and cell). Returns false with
/// "name:line: what is wrong" for a malformed line, a count that disagrees with the file, an index
/// out of range or repeated, and for the other flavours of 4OFF (geomview's homogeneous 3D 4OFF,
/// recognised by its three counts "V F E", and files with faces but no cells, C = 0), which
/// describe surfaces and not solids. The header's E is not checked: edges come from the faces.
bool parseOff4(std::string_view text, const std::string &name, Polytope4 &out, std::string *error);

/// parseOff4, then tetrahedralisePolytope, then a final validation (closed, consistently oriented
/// outward, no degenerate tetrahedra). `progress` (may be empty) gets fractions in [0, 1] and
/// stops the import with "name: cancelled" when it returns false. `out` is changed only on
/// success.
bool importOff4(std::string_view text, const std::string &name, TetMesh4 &out, std::string *error,
                const std::function<bool(double)> &progress = {});
/// importOff4 of the file at `path`, read in pieces as it is parsed (libs/mesh file_io.h: only a
/// regular file is read; errors name the path).
bool importOff4File(const std::string &path, TetMesh4 &out, std::string *error,
                    const std::function<bool(double)> &progress = {});

} // namespace fourveo::formats
