#pragma once
// Where 4D shapes come from. The plugin registry sits above the document, so the application
// (or the CLI, or a test) hands the Scene an object that turns a generator id and parameter
// values into a mesh.
#include <fourveo/mesh/tetmesh4.h>

#include <map>
#include <string>

namespace fourveo::doc {

/// Parameter values by parameter id. Numbers only: the document stores what generators take.
using ShapeParameters = std::map<std::string, double>;

class ShapeSource {
public:
    virtual ~ShapeSource() = default;
    /// Builds the mesh of `generatorId` with `params` (missing ids take their defaults). On
    /// failure returns false with a message and leaves `out` alone. Called from the GUI thread
    /// only (commands and scene loading).
    virtual bool generate(const std::string &generatorId, const ShapeParameters &params,
                          TetMesh4 &out, std::string *error) const = 0;
};

} // namespace fourveo::doc
