#include <fourveo/document/types.h>

#include <array>

namespace fourveo::doc {

namespace {

template <typename Enum, std::size_t N>
std::optional<Enum> fromName(const std::array<std::string_view, N> &names, std::string_view name) {
    for (std::size_t i = 0; i < N; ++i)
        if (names[i] == name)
            return static_cast<Enum>(i);
    return std::nullopt;
}

constexpr std::array<std::string_view, 6> kNodeTypeNames{"group",   "shape4", "object3",
                                                         "camera4", "joint4", "ikHandle4"};
constexpr std::array<std::string_view, 4> kDisplayModeNames{"slice", "projection", "both",
                                                            "hidden"};
constexpr std::array<std::string_view, 2> kRotationModeNames{"euler", "rotor"};
constexpr std::array<std::string_view, 2> kSkinMethodNames{"linear", "rotor"};

} // namespace

std::string_view nodeTypeName(NodeType type) {
    return kNodeTypeNames[static_cast<std::size_t>(type)];
}
std::optional<NodeType> nodeTypeFromName(std::string_view name) {
    return fromName<NodeType>(kNodeTypeNames, name);
}
std::string_view displayModeName(DisplayMode mode) {
    return kDisplayModeNames[static_cast<std::size_t>(mode)];
}
std::optional<DisplayMode> displayModeFromName(std::string_view name) {
    return fromName<DisplayMode>(kDisplayModeNames, name);
}
std::string_view rotationModeName(RotationMode mode) {
    return kRotationModeNames[static_cast<std::size_t>(mode)];
}
std::optional<RotationMode> rotationModeFromName(std::string_view name) {
    return fromName<RotationMode>(kRotationModeNames, name);
}
std::string_view skinMethodName(SkinMethod method) {
    return kSkinMethodNames[static_cast<std::size_t>(method)];
}
std::optional<SkinMethod> skinMethodFromName(std::string_view name) {
    return fromName<SkinMethod>(kSkinMethodNames, name);
}

} // namespace fourveo::doc
