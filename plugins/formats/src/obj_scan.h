#pragma once
// A light first pass over OBJ text, before tinyobjloader: tinyobjloader reads "v 1 x 2" as
// (1, 0, 2), skips statements it does not know and reports bad face indices without their line,
// so this pass checks numbers and statements and remembers on which line each face stands.
#include <fourveo/math/types.h>

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace fourveo::formats {

struct ObjScan {
    std::vector<std::size_t> faceLines; ///< 1-based line of every `f` statement, in file order
    std::vector<std::size_t> lineLines; ///< 1-based line of every `l` statement, in file order
    // The numbers of every v, vn and vt, read exactly (std::from_chars). tinyobjloader's own
    // parser is not correctly rounded, and 2.0.0rc10 drops the third texture coordinate.
    std::vector<Vec3> positions; ///< x y z of each `v` (a fourth number or colours are ignored)
    std::vector<Vec3> normals;   ///< each `vn`
    std::vector<Vec3> texcoords; ///< u v w of each `vt`, missing ones 0
    /// The text without comments, line for line (tinyobjloader reads "f 1 2 3 # note" as a face
    /// with a vertex "#").
    std::string text;
};

/// Faces have at most this many corners (tinyobjloader counts them in a byte).
constexpr std::size_t kMaxFaceCorners = 255;

/// Returns false with "<sourceName>:<line>: <what>" on the first malformed line.
bool scanObj(std::string_view text, const std::string &sourceName, ObjScan &out,
             std::string *error);

} // namespace fourveo::formats
