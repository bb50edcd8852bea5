#pragma once
// The plugin interfaces: shape generators, importers and exporters.
// A plugin implements fourveo::sdk::Plugin (plugin.h) and hands out any number of each.
#include <fourveo/mesh/tetmesh4.h>
#include <fourveo/parameters/parameters.h>

#include <functional>
#include <string>
#include <variant>
#include <vector>

namespace fourveo::sdk {

/// Makes a 4D shape from its parameters.
class ShapeGenerator {
public:
    virtual ~ShapeGenerator() = default;
    virtual std::string id() const = 0;    ///< e.g. "hypercube"; unique across plugins
    virtual std::string label() const = 0; ///< e.g. "Hypercube"
    virtual std::string description() const = 0;
    virtual std::vector<ParameterSpec> parameters() const = 0;
    /// Builds a closed, outward mesh with feature edges and cells. Parameters arrive resolved
    /// (checked against parameters()); returns false with a message on failure.
    virtual bool generate(const ResolvedParameters &parameters, TetMesh4 &out,
                          std::string *error) const = 0;
};

/// What a format holds: a 4D tetrahedral mesh or a 3D triangle mesh.
using MeshData = std::variant<TetMesh4, TriMesh3>;
enum class MeshKind { Tet4, Tri3 };
inline MeshKind kindOf(const MeshData &data) {
    return std::holds_alternative<TetMesh4>(data) ? MeshKind::Tet4 : MeshKind::Tri3;
}

struct FileFormat {
    std::string id;                      ///< e.g. "4do"
    std::string name;                    ///< e.g. "4DO tetrahedral mesh"
    std::vector<std::string> extensions; ///< lower case, without dot: {"4do"}
    MeshKind kind = MeshKind::Tet4;
};

/// Reports progress in [0, 1]; returning false asks the operation to stop (it then fails with
/// "cancelled").
using ProgressCallback = std::function<bool(double)>;

class MeshImporter {
public:
    virtual ~MeshImporter() = default;
    virtual FileFormat format() const = 0;
    virtual std::vector<ParameterSpec> options() const { return {}; }
    /// Reads `path`. On failure returns false with "file:line: what is wrong" (or "file: ...")
    /// and leaves `out` unchanged.
    virtual bool read(const std::string &path, const ResolvedParameters &options, MeshData &out,
                      const ProgressCallback &progress, std::string *error) const = 0;
};

class MeshExporter {
public:
    virtual ~MeshExporter() = default;
    virtual FileFormat format() const = 0;
    virtual std::vector<ParameterSpec> options() const { return {}; }
    /// Writes `data` atomically. Returns false with a message when the kind is not accepted or
    /// the write fails; an existing file is then left as it was.
    virtual bool write(const std::string &path, const MeshData &data,
                       const ResolvedParameters &options, const ProgressCallback &progress,
                       std::string *error) const = 0;
};

} // namespace fourveo::sdk
