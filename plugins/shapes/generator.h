#pragma once
// The pieces every generator family of the shapes plugin shares: the SDK ShapeGenerator that
// wraps a core build function, and helpers that declare typed, ranged parameters. Each family
// (basic_generators.cpp, ...) appends its generators with one add*Generators function.
//
// Labels and descriptions are English, marked QT_TRANSLATE_NOOP("fourveo::shapes", ...) where
// they are written, and translated each time the host asks for them: the plugin's catalogue
// (shapes_de.ts, built into the module) is installed by the host's registry when the studio
// speaks German, and fourveo-cli, which installs none, reads the English.
#include <fourveo/sdk/interfaces.h>

#include <QCoreApplication>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace fourveo::shapes {

/// Builds the mesh from resolved parameters; may throw std::invalid_argument (reported as the
/// generator's error) or std::bad_alloc.
using Build = std::function<TetMesh4(const sdk::ResolvedParameters &)>;
using GeneratorList = std::vector<std::unique_ptr<sdk::ShapeGenerator>>;

// Sizes are bounded on both sides so a typo cannot ask for an empty or absurd shape; the core
// functions check again (and throw) for callers that bypass the ranges.
constexpr double kMinimumSize = 1e-3;
constexpr double kMaximumSize = 1e3;

/// The translation context of the plugin's texts.
inline constexpr const char *kTextContext = "fourveo::shapes";

/// `text` (an English text marked for kTextContext) in the user's language, as UTF-8.
std::string translated(const std::string &text);

/// A Double parameter in [kMinimumSize, kMaximumSize].
sdk::ParameterSpec length(std::string id, std::string label, std::string description,
                          double defaultValue);
/// An Int parameter in [minimum, maximum].
sdk::ParameterSpec count(std::string id, std::string label, std::string description,
                         int defaultValue, int minimum, int maximum);

/// Appends a generator that runs `build`, catching what it throws.
void addGenerator(GeneratorList &out, std::string id, std::string label, std::string description,
                  std::vector<sdk::ParameterSpec> parameters, Build build);

/// The families, in the order the plugin lists them.
void addBasicGenerators(GeneratorList &out);
void addPolytopeGenerators(GeneratorList &out);
void addCurvedGenerators(GeneratorList &out);

} // namespace fourveo::shapes
