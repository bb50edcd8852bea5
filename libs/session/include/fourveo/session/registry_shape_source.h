#pragma once
// The document's ShapeSource backed by the plugin registry's shape generators: what the studio
// and fourveo-cli hand a Scene so that loading a .fourveo file regenerates its shapes. It lives
// here, above both the document and the SDK, so that plugins need only the SDK.
#include <fourveo/document/shape_source.h>

namespace fourveo::sdk {
class PluginRegistry;
}

namespace fourveo::session {

class RegistryShapeSource : public doc::ShapeSource {
public:
    /// The registry must outlive the source.
    explicit RegistryShapeSource(const sdk::PluginRegistry &registry);

    /// Looks the generator up, checks the numbers against its declared parameters (Int, Double
    /// and Bool take the number; a Choice takes the index of its entry; String parameters cannot
    /// come from a scene file) and runs it. Fails with a message for an unknown generator, an
    /// unknown parameter, a value out of range, or a generator that fails.
    bool generate(const std::string &generatorId, const doc::ShapeParameters &params, TetMesh4 &out,
                  std::string *error) const override;

private:
    const sdk::PluginRegistry &m_registry;
};

} // namespace fourveo::session
