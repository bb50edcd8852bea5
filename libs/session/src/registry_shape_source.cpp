#include <fourveo/session/registry_shape_source.h>

#include <fourveo/sdk/plugin_registry.h>

#include <charconv>
#include <cmath>

namespace fourveo::session {

namespace {

bool fail(std::string *error, const std::string &message) {
    if (error)
        *error = message;
    return false;
}

std::string shortest(double value) {
    char buffer[32];
    return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, value).ptr);
}

} // namespace

RegistryShapeSource::RegistryShapeSource(const sdk::PluginRegistry &registry)
    : m_registry(registry) {}

bool RegistryShapeSource::generate(const std::string &generatorId,
                                   const doc::ShapeParameters &params, TetMesh4 &out,
                                   std::string *error) const {
    const sdk::ShapeGenerator *generator = m_registry.shapeGenerator(generatorId);
    if (!generator)
        return fail(error, "no shape generator '" + generatorId + "' (is its plugin loaded?)");
    const std::vector<sdk::ParameterSpec> specs = generator->parameters();
    // The registry checks text values (the CLI's name=value), so numbers go through their
    // shortest round-trip text: the generator sees exactly the stored double.
    sdk::ParameterValues values;
    for (const auto &[id, number] : params) {
        const sdk::ParameterSpec *spec = nullptr;
        for (const auto &s : specs)
            if (s.id == id)
                spec = &s;
        if (!spec || spec->type != sdk::ParameterType::Choice) {
            // Unknown ids are left to resolveParameters, which names them.
            if (spec && spec->type == sdk::ParameterType::String)
                return fail(error, generatorId + ": parameter '" + id +
                                       "' takes text, which a scene stores no way to give");
            values[id] = shortest(number);
            continue;
        }
        if (number != std::floor(number) || number < 0 ||
            number >= static_cast<double>(spec->choices.size()))
            return fail(error, generatorId + ": parameter '" + id + "': " + shortest(number) +
                                   " is not the index of one of its " +
                                   std::to_string(spec->choices.size()) + " choices");
        values[id] = spec->choices[static_cast<std::size_t>(number)];
    }
    sdk::ResolvedParameters resolved;
    std::string message;
    if (!sdk::resolveParameters(specs, values, resolved, &message))
        return fail(error, generatorId + ": " + message);
    TetMesh4 mesh;
    if (!generator->generate(resolved, mesh, &message))
        return fail(error, generatorId + ": " + message);
    out = std::move(mesh);
    return true;
}

} // namespace fourveo::session
