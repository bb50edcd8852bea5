#include <fourveo/document/scene_views.h>

namespace fourveo::doc {

namespace {

constexpr std::string_view kModeNames[] = {"slice", "projection", "both", "per-shape"};

} // namespace

std::string_view viewportModeName(ViewportMode mode) {
    return kModeNames[int(mode)];
}

std::optional<ViewportMode> viewportModeFromName(std::string_view name) {
    for (int i = 0; i < 4; ++i)
        if (name == kModeNames[i])
            return ViewportMode(i);
    return std::nullopt;
}

std::string_view projectionKindName(ProjectionKind kind) {
    return kind == ProjectionKind::Parallel ? "parallel" : "perspective";
}

std::optional<ProjectionKind> projectionKindFromName(std::string_view name) {
    if (name == "perspective")
        return ProjectionKind::Perspective;
    if (name == "parallel")
        return ProjectionKind::Parallel;
    return std::nullopt;
}

} // namespace fourveo::doc
