#include <fourveo/viz/frame_range.h>
#include <fourveo/viz/frame_set.h>

#include <fourveo/document/scene.h>
#include <fourveo/math/view.h>
#include <fourveo/mesh/float_range.h>
#include <fourveo/mesh/prepared_bounds.h>

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <optional>

namespace fourveo::viz {

namespace {

/// Bounds within this fraction of the float range count as not fitting, so the rounding between
/// a box corner and a vertex never lets a number through.
constexpr double kBoundMargin = 0.999;

std::string text(const char *english) {
    return QCoreApplication::translate("fourveo::viz", english).toStdString();
}

std::string replaced(std::string pattern, std::initializer_list<std::string> args) {
    std::string out;
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        const char c = pattern[i];
        if (c == '%' && i + 1 < pattern.size() && pattern[i + 1] >= '1' && pattern[i + 1] <= '9') {
            const std::size_t n = std::size_t(pattern[i + 1] - '1');
            if (n < args.size()) {
                out += *(args.begin() + n);
                ++i;
                continue;
            }
        }
        out += c;
    }
    return out;
}

std::string objectName(const doc::Scene &scene, doc::NodeId id) {
    const doc::Node *node = scene.node(id);
    return node ? node->name() : "node" + std::to_string(id);
}

/// "frame 12: " before `what`; without a frame (the caller names it itself), `what` alone.
std::string framed(std::optional<double> frame, const std::string &what) {
    if (!frame)
        return what;
    return replaced(text(QT_TRANSLATE_NOOP("fourveo::viz", "frame %1: %2")),
                    {frameText(*frame), what});
}

std::string refusal(const doc::Scene &scene, std::optional<double> frame, doc::NodeId id,
                    const NumberOutOfRange &where) {
    return framed(frame,
                  replaced(text(QT_TRANSLATE_NOOP(
                               "fourveo::viz",
                               "object '%1': %2 in view space, which single precision cannot "
                               "hold (OBJ and USD files store floats, at most ±3.4e+38); bring "
                               "its transform, its parents' or the camera's back in range")),
                           {objectName(scene, id), describeOutOfRange(where)}));
}

/// Whether every point of the box lo..hi under `objectToView` lands within the float range,
/// after the projection `options` asks for (a slice stays within the transformed box; a
/// perspective projection scales by at most d/(d − w) up to its near clip).
bool shapeBoundFits(const PreparedMesh &mesh, const Mat5 &objectToView, GeometryMode mode,
                    const FrameGeometryOptions &options, double eyeDistance) {
    Vec4 lo, hi;
    preparedBounds(mesh, lo, hi);
    double extent = 0, wMax = -HUGE_VAL;
    for (int corner = 0; corner < 16; ++corner) {
        Vec4 p;
        for (int a = 0; a < 4; ++a)
            p[a] = (corner >> a) & 1 ? hi[a] : lo[a];
        const Vec4 v = transformPoint(objectToView, p);
        for (int a = 0; a < 4; ++a)
            if (!std::isfinite(v[a]))
                return false;
        extent = std::max({extent, std::abs(v.x()), std::abs(v.y()), std::abs(v.z())});
        wMax = std::max(wMax, v.w());
    }
    double scale = 1;
    if (mode != GeometryMode::Slice && options.projection == ProjectionKind::Perspective &&
        eyeDistance > 0 && std::isfinite(eyeDistance))
        scale = std::max(1.0, eyeDistance / std::max(eyeDistance - wMax, kPerspectiveNearEpsilon));
    return extent * scale <= kBoundMargin * kFloatLimit;
}

bool objectBoundFits(const TriMesh3 &mesh, const Eigen::Matrix4d &transform) {
    if (mesh.positions.empty())
        return true;
    Vec3 lo = mesh.positions.front(), hi = lo;
    for (const Vec3 &p : mesh.positions) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    for (int corner = 0; corner < 8; ++corner) {
        Eigen::Vector4d p(1, 1, 1, 1);
        for (int a = 0; a < 3; ++a)
            p[a] = (corner >> a) & 1 ? hi[a] : lo[a];
        const Eigen::Vector4d v = transform * p;
        for (int a = 0; a < 3; ++a)
            if (!(std::abs(v[a]) <= kBoundMargin * kFloatLimit))
                return false;
    }
    return true;
}

} // namespace

std::string checkFrameGeometryRange(const doc::Scene &scene, std::optional<double> frame,
                                    const FrameGeometry &geometry) {
    for (const ObjectGeometry &g : geometry.objects)
        for (const TriMesh3 *mesh : {&g.mesh, &g.section})
            if (const auto bad = findFloatOutOfRange(*mesh))
                return refusal(scene, frame, g.id, *bad);
    return {};
}

std::string checkFrameRange(const doc::Scene &scene, double frame,
                            const doc::EvaluatedScene &evaluated,
                            const FrameGeometryOptions &options, FrameGeometry &scratch) {
    bool fits = true;
    for (const doc::EvaluatedShape &shape : evaluated.shapes) {
        // Scales multiplied down a hierarchy can overflow even double precision; a slice under
        // such a matrix is meaningless (and may come out empty), so it is refused, not drawn.
        const Mat5 objectToView = evaluated.view * shape.world;
        if (!objectToView.allFinite())
            return framed(frame,
                          replaced(text(QT_TRANSLATE_NOOP(
                                       "fourveo::viz",
                                       "object '%1': its transform to view space is not finite "
                                       "(its scales or translations, with its parents' and the "
                                       "camera's, overflow double precision); bring them back "
                                       "in range")),
                                   {objectName(scene, shape.id)}));
        const GeometryMode mode =
            options.mode
                ? *options.mode
                : (shape.displayMode == doc::DisplayMode::Projection ? GeometryMode::Projection
                   : shape.displayMode == doc::DisplayMode::Both     ? GeometryMode::Both
                                                                     : GeometryMode::Slice);
        fits = fits && shapeBoundFits(shape.mesh->preparedMesh(), objectToView, mode, options,
                                      evaluated.perspectiveDistance);
    }
    for (const doc::EvaluatedObject3 &object : evaluated.objects)
        fits = fits && objectBoundFits(*object.mesh, object.transform);
    // Texture coordinates come from the meshes as they are: checked with the geometry, once a
    // bound fails, and by the writers.
    if (fits)
        return {};
    computeFrameGeometry(evaluated, options, scratch);
    return checkFrameGeometryRange(scene, frame, scratch);
}

} // namespace fourveo::viz
