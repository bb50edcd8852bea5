#pragma once
// 4DO import and export for TetMesh4, on top of libs/mesh (fourdo.h).
#include "progress.h"

#include <fourveo/sdk/interfaces.h>

namespace fourveo::formats {

sdk::FileFormat fourdoFormat();

class FourdoImporter : public sdk::MeshImporter {
public:
    sdk::FileFormat format() const override { return fourdoFormat(); }
    bool read(const std::string &path, const sdk::ResolvedParameters &options, sdk::MeshData &out,
              const sdk::ProgressCallback &progress, std::string *error) const override;
};

class FourdoExporter : public sdk::MeshExporter {
public:
    sdk::FileFormat format() const override { return fourdoFormat(); }
    /// comment: the header comment.
    std::vector<sdk::ParameterSpec> options() const override { return {commentOption()}; }
    bool write(const std::string &path, const sdk::MeshData &data,
               const sdk::ResolvedParameters &options, const sdk::ProgressCallback &progress,
               std::string *error) const override;
};

} // namespace fourveo::formats
