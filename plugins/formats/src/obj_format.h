#pragma once
// OBJ import (obj_import.h) and export (libs/mesh obj.h) for TriMesh3.
#include <fourveo/sdk/interfaces.h>

namespace fourveo::formats {

sdk::FileFormat objFormat();

class ObjImporter : public sdk::MeshImporter {
public:
    sdk::FileFormat format() const override { return objFormat(); }
    bool read(const std::string &path, const sdk::ResolvedParameters &options, sdk::MeshData &out,
              const sdk::ProgressCallback &progress, std::string *error) const override;
};

class ObjExporter : public sdk::MeshExporter {
public:
    sdk::FileFormat format() const override { return objFormat(); }
    /// normals, texcoords, segments (Bool, default on), object (the `o` name) and comment (the
    /// header comment).
    std::vector<sdk::ParameterSpec> options() const override;
    bool write(const std::string &path, const sdk::MeshData &data,
               const sdk::ResolvedParameters &options, const sdk::ProgressCallback &progress,
               std::string *error) const override;
};

} // namespace fourveo::formats
