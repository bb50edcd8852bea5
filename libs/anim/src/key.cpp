#include <fourveo/anim/key.h>

#include <array>
#include <cmath>

namespace fourveo::anim {

namespace {

constexpr std::array<std::string_view, 7> kTangentNames{"auto",    "spline",       "linear", "flat",
                                                        "stepped", "stepped-next", "fixed"};
constexpr std::array<std::string_view, 5> kInfinityNames{"constant", "linear", "cycle",
                                                         "cycle-with-offset", "oscillate"};

} // namespace

double snapToFrame(double frame) {
    return std::round(frame);
}

std::string_view tangentTypeName(TangentType type) {
    return kTangentNames[static_cast<std::size_t>(type)];
}

std::optional<TangentType> tangentTypeFromName(std::string_view name) {
    for (std::size_t i = 0; i < kTangentNames.size(); ++i) {
        if (kTangentNames[i] == name)
            return static_cast<TangentType>(i);
    }
    return std::nullopt;
}

std::string_view infinityTypeName(InfinityType type) {
    return kInfinityNames[static_cast<std::size_t>(type)];
}

std::optional<InfinityType> infinityTypeFromName(std::string_view name) {
    for (std::size_t i = 0; i < kInfinityNames.size(); ++i) {
        if (kInfinityNames[i] == name)
            return static_cast<InfinityType>(i);
    }
    return std::nullopt;
}

} // namespace fourveo::anim
