#pragma once
// Import of tesserxel's 4D OBJ (tetrahedral meshes): `v x y z w`, `t a b c d` (1-based, negative
// indices count back from the last vertex so far), `#` comments. Its files end in ".obj", which the
// 3D OBJ importer takes, so this importer answers to ".obj4".
#include <fourveo/mesh/tetmesh4.h>
#include <fourveo/sdk/interfaces.h>

#include <string>
#include <string_view>

namespace fourveo::formats {

sdk::FileFormat tesserxelFormat();

/// Reads tesserxel text (what TesserxelImporter::read does after reading the file): parses it,
/// then welds, orients and validates the mesh. Errors: "name:line: ..." for a bad line,
/// "name: ..." for a problem of the whole mesh; `out` is changed only on success. `progress`
/// (may be empty) hears 0.7 after the parse and may cancel there.
bool parseTesserxel(std::string_view text, const std::string &name, TetMesh4 &out,
                    std::string *error, const sdk::ProgressCallback &progress = {});

class TesserxelImporter : public sdk::MeshImporter {
public:
    sdk::FileFormat format() const override { return tesserxelFormat(); }
    /// Parses the file, then welds, orients and validates the mesh (fourveo/mesh/validate.h), so
    /// what it returns is closed and outward. Errors: "file:line: ..." for a bad line, "file: ..."
    /// for a problem of the whole mesh.
    bool read(const std::string &path, const sdk::ResolvedParameters &options, sdk::MeshData &out,
              const sdk::ProgressCallback &progress, std::string *error) const override;
};

} // namespace fourveo::formats
