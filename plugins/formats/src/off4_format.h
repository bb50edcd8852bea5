#pragma once
// Import of 4OFF polytopes (Stella4D, miratope): see off4_reader.h for the format.
#include <fourveo/sdk/interfaces.h>

#include <string>

namespace fourveo::formats {

sdk::FileFormat off4Format();

class Off4Importer : public sdk::MeshImporter {
public:
    sdk::FileFormat format() const override { return off4Format(); }
    /// Reads the polytope and tetrahedralises it (off4_reader.h): a closed, outward TetMesh4 with
    /// the OFF cells as cells and the face edges as feature polylines. Errors: "file:line: ..."
    /// for a bad line, face or cell, "file: ..." for a problem of the whole boundary.
    bool read(const std::string &path, const sdk::ResolvedParameters &options, sdk::MeshData &out,
              const sdk::ProgressCallback &progress, std::string *error) const override;
};

} // namespace fourveo::formats
