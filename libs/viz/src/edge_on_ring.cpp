#include <fourveo/viz/edge_on_ring.h>

#include <fourveo/math/transform.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace fourveo::viz {

namespace {

/// `v` turned a quarter counterclockwise as the user sees it (screen y points down).
Vec2 counterclockwise(const Vec2 &v) {
    return {v.y(), -v.x()};
}

} // namespace

std::optional<EdgeOnRing> edgeOnRing(const RotationCircle &circle, const NodeAxes &axes,
                                     const Camera3 &camera, double width, double height) {
    if (!circle.enabled || circle.plane < 0 || circle.plane >= kPlaneCount)
        return std::nullopt;
    const auto centre = camera.toScreen(axes.origin.head<3>(), width, height);
    if (!centre)
        return std::nullopt;
    std::array<Vec2, kCircleVertexCount> points;
    Eigen::Matrix2d spread = Eigen::Matrix2d::Zero();
    for (int k = 0; k < kCircleVertexCount; ++k) {
        const auto p = camera.toScreen(circle.points[std::size_t(k)], width, height);
        if (!p || !p->allFinite())
            return std::nullopt;
        points[std::size_t(k)] = *p - *centre;
        spread += points[std::size_t(k)] * points[std::size_t(k)].transpose();
    }
    // The line is the points' main direction; the band is their extent across it.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(spread);
    if (solver.info() != Eigen::Success)
        return std::nullopt;
    Vec2 end = solver.eigenvectors().col(1).normalized(); // the larger eigenvalue's
    const Vec2 across = counterclockwise(end);
    double low = 0, high = 0, from = 0, to = 0;
    for (const Vec2 &p : points) {
        low = std::min(low, p.dot(across));
        high = std::max(high, p.dot(across));
        from = std::min(from, p.dot(end));
        to = std::max(to, p.dot(end));
    }
    const double radius = (to - from) / 2;
    if (!(high - low < kEdgeOnBandPixels) || !(radius >= kEdgeOnMinRadiusPixels))
        return std::nullopt;

    // The ring is c + (α·cos θ + β·sin θ)·end on screen, from its first axis u (θ = 0) and its
    // second v (θ = 90°). In the plane, m = α·u + β·v shows as the `end` side of the line and
    // k = −β·u + α·v, a quarter turn on from m, does not show: a positive turn takes m to k.
    // Orient the line so that k points above the hyperplane (+w), or, for a plane without w in
    // it, towards the viewer: then the sides follow from the plane alone.
    const auto [a, b] = planeAxes(Plane(circle.plane));
    const double alpha = points[0].dot(end);
    const double beta = points[kCircleVertexCount / 4].dot(end);
    const Vec4 hidden = -beta * axes.viewAxes.col(a) + alpha * axes.viewAxes.col(b);
    const double norm = hidden.norm();
    if (!(norm > 0))
        return std::nullopt;
    const double w = hidden[3] / norm;
    const double side = std::abs(w) > 1e-3 ? w : -camera.forward().dot(hidden.head<3>()) / norm;
    if (side < 0) {
        end = -end;
        std::swap(from, to);
        from = -from;
        to = -to;
    }

    EdgeOnRing ring;
    ring.plane = circle.plane;
    ring.centre = *centre;
    ring.end = end;
    ring.from = from;
    ring.to = to;
    ring.positive = counterclockwise(end);
    ring.radius = radius;
    return ring;
}

Vec2 footOn(const EdgeOnRing &ring, const Vec2 &p) {
    const double t = std::clamp((p - ring.centre).dot(ring.end), ring.from, ring.to);
    return ring.centre + t * ring.end;
}

double distanceTo(const EdgeOnRing &ring, const Vec2 &p) {
    return (p - footOn(ring, p)).norm();
}

double edgeOnTurn(const EdgeOnRing &ring, const Vec2 &pixelDelta) {
    if (!pixelDelta.allFinite() || !(ring.radius > 0))
        return 0.0;
    return pixelDelta.dot(ring.positive) / ring.radius;
}

TurnIndicator turnIndicator(const EdgeOnRing &ring, const Vec2 &press, const Vec2 &now) {
    TurnIndicator out;
    out.plane = ring.plane;
    const Vec2 foot = footOn(ring, press);
    // The guide reaches a third of the ring's radius each way, or as far as the drag went.
    const double reach = std::max(20.0, ring.radius / 3.0);
    const double amount = (now - press).allFinite() ? (now - press).dot(ring.positive) : 0.0;
    out.guideFrom = foot - std::max(reach, -amount) * ring.positive;
    out.guideTo = foot + std::max(reach, amount) * ring.positive;
    const double gap = out.labelSize;
    out.plusLabel = out.guideTo + gap * ring.positive;
    out.minusLabel = out.guideFrom - gap * ring.positive;
    out.radians = edgeOnTurn(ring, now - press);
    // Two pixels across the line give the turn a direction to show.
    if (std::abs(amount) >= 2.0) {
        out.arrow = true;
        out.arrowTip = foot + amount * ring.positive;
        out.arrowDirection = amount > 0 ? ring.positive : Vec2(-ring.positive);
    }
    return out;
}

} // namespace fourveo::viz
