#pragma once
// Writing a TetMesh4 as tesserxel's 4D OBJ (.obj4) and as 4OFF (.off), so that a mesh made or
// edited in Fourveo goes back to tesserxel and to Stella4D or miratope.
#include "progress.h"

#include <fourveo/mesh/tetmesh4.h>
#include <fourveo/sdk/interfaces.h>

#include <string>

namespace fourveo::formats {

/// "v x y z w" per vertex (the shortest text that reads back as the same double), "t a b c d"
/// per tetrahedron (1-based), after a "#" header comment. Empty with `refusal` set when a
/// coordinate is not finite.
std::string formatTesserxel(const TetMesh4 &mesh, const std::string &comment, std::string *refusal);

/// 4OFF with one cell per tetrahedron: "4OFF", "V F E C", the vertices, every distinct triangle
/// once as a face, and each tetrahedron as the cell of its four faces. Every tetrahedron is
/// convex, so any 4OFF reader rebuilds the same solid. Empty with `refusal` for a non-finite
/// coordinate.
std::string formatOff4(const TetMesh4 &mesh, const std::string &comment, std::string *refusal);

class TesserxelExporter : public sdk::MeshExporter {
public:
    sdk::FileFormat format() const override;
    std::vector<sdk::ParameterSpec> options() const override { return {commentOption()}; }
    bool write(const std::string &path, const sdk::MeshData &data,
               const sdk::ResolvedParameters &options, const sdk::ProgressCallback &progress,
               std::string *error) const override;
};

class Off4Exporter : public sdk::MeshExporter {
public:
    sdk::FileFormat format() const override;
    std::vector<sdk::ParameterSpec> options() const override { return {commentOption()}; }
    bool write(const std::string &path, const sdk::MeshData &data,
               const sdk::ResolvedParameters &options, const sdk::ProgressCallback &progress,
               std::string *error) const override;
};

} // namespace fourveo::formats
