#include <fourveo/viz/handles.h>

#include <Eigen/LU>
#include <Eigen/QR>

#include <cmath>

namespace fourveo::viz {

namespace {

constexpr std::array<doc::Color4, 4> kAxisColors{{
    {0.9, 0.15, 0.15, 1.0}, // x red
    {0.2, 0.8, 0.2, 1.0},   // y green
    {0.2, 0.4, 1.0, 1.0},   // z blue
    {1.0, 0.85, 0.1, 1.0},  // w yellow
}};

// Indexed by Plane: xy blue, xz green, xw yellow, yz red, yw magenta, zw cyan.
constexpr std::array<doc::Color4, kPlaneCount> kPlaneColors{{
    {0.2, 0.4, 1.0, 1.0},   // xy blue
    {0.2, 0.8, 0.2, 1.0},   // xz green
    {1.0, 0.85, 0.1, 1.0},  // xw yellow
    {0.9, 0.15, 0.15, 1.0}, // yz red
    {0.9, 0.2, 0.9, 1.0},   // yw magenta
    {0.1, 0.85, 0.9, 1.0},  // zw cyan
}};

// Embeds the 3D part (x, y, z) of a 5x5 matrix's linear part, w untouched.
Mat4 linear3(const Mat5 &m) {
    Mat4 out = Mat4::Identity();
    out.topLeftCorner<3, 3>() = m.topLeftCorner<3, 3>();
    return out;
}

// The rotation R of L = R·(H·S), S with positive entries: the Q of a QR factorisation with
// U's diagonal made non-negative (as decomposeTransform does). A mirroring L keeps det R = +1
// by flipping x, as decomposeTransform moves the reflection into scale x.
Mat4 rotationOf(const Mat4 &linear) {
    Eigen::HouseholderQR<Mat4> qr(linear);
    Mat4 q = qr.householderQ();
    const Mat4 u = qr.matrixQR().triangularView<Eigen::Upper>();
    for (int i = 0; i < 4; ++i)
        if (u(i, i) < 0)
            q.col(i) *= -1;
    if (q.determinant() < 0)
        q.col(0) *= -1;
    return q;
}

} // namespace

doc::Color4 axisColor(int axis) {
    return axis >= 0 && axis < 4 ? kAxisColors[axis] : doc::Color4{1, 1, 1, 1};
}

doc::Color4 planeColor(Plane plane) {
    const int i = static_cast<int>(plane);
    return i >= 0 && i < kPlaneCount ? kPlaneColors[i] : doc::Color4{1, 1, 1, 1};
}

doc::Color4 handleHighlightColor() {
    return {1.0, 1.0, 1.0, 1.0};
}

std::optional<NodeAxes> nodeAxes(const doc::EvaluatedScene &scene, doc::NodeId id,
                                 AxisOrientation orientation) {
    const doc::EvaluatedNode *node = scene.find(id);
    if (!node)
        return std::nullopt;
    Mat5 parentWorld = Mat5::Identity();
    if (node->parent != doc::kNoNode) {
        const doc::EvaluatedNode *parent = scene.find(node->parent);
        if (!parent)
            return std::nullopt;
        parentWorld = parent->world;
    }
    if (!node->world.allFinite() || !parentWorld.allFinite())
        return std::nullopt;

    NodeAxes out;
    out.id = id;
    out.is3D = node->type == doc::NodeType::Object3;
    Mat4 parentLinear, worldLinear;
    if (out.is3D) {
        // A 3D object's world acts in view space (evaluate.h): no view matrix, and only its
        // 3D part counts.
        parentLinear = linear3(parentWorld);
        worldLinear = linear3(node->world);
        out.parentToView = parentLinear;
        out.parentToView(3, 3) = 0.0; // a 3D object has no w axis
        out.origin << node->world.block<3, 1>(0, 4), 0.0;
    } else {
        parentLinear = parentWorld.topLeftCorner<4, 4>();
        worldLinear = node->world.topLeftCorner<4, 4>();
        out.parentToView = scene.view.topLeftCorner<4, 4>() * parentLinear;
        out.origin = transformPoint(scene.view, node->world.topRightCorner<4, 1>());
    }
    const Eigen::FullPivLU<Mat4> parentLu(parentLinear);
    if (!parentLu.isInvertible() || !out.origin.allFinite())
        return std::nullopt;
    const Mat4 local = parentLu.inverse() * worldLinear;
    if (!local.allFinite())
        return std::nullopt;
    out.rotation = rotationOf(local);
    out.orientation = orientation;
    // World: the parent-space vectors that the parent's world matrix takes to the world's axes.
    out.frame = orientation == AxisOrientation::World ? Mat4(parentLu.inverse()) : out.rotation;

    const Mat4 axes = out.parentToView * out.frame;
    for (int a = 0; a < 4; ++a) {
        const double n = axes.col(a).norm();
        out.viewScale[a] = std::isfinite(n) ? n : 0.0;
        out.viewAxes.col(a) = n > 1e-300 && std::isfinite(n) ? Vec4(axes.col(a) / n) : Vec4::Zero();
    }
    return out;
}

HandleSet computeHandles(const NodeAxes &axes, double size) {
    HandleSet set;
    set.valid = true;
    set.origin = axes.origin.head<3>();
    set.size = size;
    for (int a = 0; a < 4; ++a) {
        AxisHandle &h = set.axes[a];
        h.axis = a;
        const Vec3 xyz = axes.viewAxes.col(a).head<3>();
        h.length = std::min(1.0, xyz.norm());
        h.direction = h.length > 1e-12 ? Vec3(xyz / xyz.norm()) : Vec3::Zero();
        h.tip = set.origin + size * xyz;
        h.color = axisColor(a);
        h.enabled = !(axes.is3D && a == 3) && axes.viewScale[a] > 0.0;
    }
    const double step = 2.0 * kPi / kCircleVertexCount;
    for (int p = 0; p < kPlaneCount; ++p) {
        RotationCircle &c = set.circles[p];
        c.plane = p;
        const auto [a, b] = planeAxes(static_cast<Plane>(p));
        const Vec3 u = axes.viewAxes.col(a).head<3>();
        const Vec3 v = axes.viewAxes.col(b).head<3>();
        for (int k = 0; k < kCircleVertexCount; ++k)
            c.points[k] = set.origin + size * (std::cos(k * step) * u + std::sin(k * step) * v);
        c.color = planeColor(static_cast<Plane>(p));
        c.enabled = !(axes.is3D && b == 3) && axes.viewScale[a] > 0.0 && axes.viewScale[b] > 0.0;
    }
    return set;
}

HandleSet computeHandles(const doc::EvaluatedScene &scene, doc::NodeId node, double size) {
    const auto axes = nodeAxes(scene, node);
    return axes ? computeHandles(*axes, size) : HandleSet{};
}

Vec3 circleTangent(const RotationCircle &circle, int vertex) {
    const int n = kCircleVertexCount;
    const int k = ((vertex % n) + n) % n;
    const Vec3 &next = circle.points[(k + 1) % n];
    const Vec3 &prev = circle.points[(k + n - 1) % n];
    // p(θ ± h) = c + cos(θ ± h)·u + sin(θ ± h)·v, so their difference is 2·sin h·p'(θ).
    return (next - prev) / (2.0 * std::sin(2.0 * kPi / n));
}

} // namespace fourveo::viz
