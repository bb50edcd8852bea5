#pragma once
// Wavefront OBJ writing for slices and projections: Y up, x y z straight from view space,
// faces counter-clockwise seen from outside, 1-based indices, floats in shortest round-trip form.
#include <fourveo/mesh/tetmesh4.h>

#include <string>
#include <string_view>

namespace fourveo {

struct ObjWriteOptions {
    bool normals = true;   ///< vn and f v//vn (or v/vt/vn) when the mesh has normals
    bool texcoords = true; ///< vt u v w when the mesh has texture coordinates
    bool segments = true;  ///< l lines for the mesh's segments
};

/// Running 1-based index bases, so several objects can share one OBJ file.
struct ObjIndexBase {
    std::size_t position = 1;
    std::size_t normal = 1;
    std::size_t texcoord = 1;
};

/// Appends `# line` for every line of `comment` (may be empty).
void appendObjComment(std::string &out, std::string_view comment);
/// Appends one object: `o name`, optional `usemtl`, then v, vt, vn, f (`a b c`, `a//n` or
/// `a/t/n`, 1-based from `base`, counter-clockwise as stored) and l lines.
/// Coordinates are rounded to float, since OBJ consumers (Blender, Maya, Houdini, tinyobjloader)
/// read floats, and written as the shortest text that reads back as that float
/// (std::to_chars(float)). Control characters in names become spaces.
/// A number that no float holds (beyond ±3.4e38, inf or NaN; see float_range.h) is never written:
/// then `out` and `base` are left as they were and false is returned, with `error` (when given)
/// saying which number it is. Callers check their geometry before (findFloatOutOfRange) to name
/// the object and frame; this is the last line of defence.
bool appendObjObject(std::string &out, const TriMesh3 &mesh, std::string_view name,
                     std::string_view material, ObjIndexBase &base,
                     const ObjWriteOptions &options = {}, std::string *error = nullptr);

/// A whole single-object file: the header comment (see appendObjComment), then the object with
/// 1-based indices and no material. When a number does not fit a float: empty, with `error`
/// (when given) saying which (see appendObjObject).
std::string formatObj(const TriMesh3 &mesh, std::string_view headerComment = {},
                      std::string_view objectName = "fourveo", const ObjWriteOptions &options = {},
                      std::string *error = nullptr);

/// formatObj written to `path` as it is formatted, a few megabytes at a time, through
/// AtomicFileWriter (file_io.h): the file is never held whole in memory (a projection of a large
/// mesh is hundreds of megabytes of text) and a reader never sees half of it. A number that does
/// not fit a float writes nothing, as formatObj; errors are "path: what is wrong".
bool writeObjFile(const std::string &path, const TriMesh3 &mesh, std::string_view headerComment,
                  std::string_view objectName, const ObjWriteOptions &options, std::string *error);

} // namespace fourveo
