#include <fourveo/math/vector4.h>
#include <fourveo/math/view.h>

#include <algorithm>

namespace fourveo {

std::optional<Mat4> lookAtFrame(const Vec4 &from, const Vec4 &to, const Vec4 &up,
                                const Vec4 &over) {
    if (!from.allFinite() || !to.allFinite() || !up.allFinite() || !over.allFinite())
        return std::nullopt;
    // What survives each Gram–Schmidt step is compared with the vector's own length, so the test
    // does not depend on the scene's units; below this ratio the axis direction is mostly noise.
    constexpr double kRelativeTiny = 1e-10;
    Vec4 w = from - to;
    const double distance = w.norm();
    if (!(distance > kRelativeTiny * std::max(from.norm(), to.norm())))
        return std::nullopt;
    w /= distance;
    Vec4 y = up - up.dot(w) * w;
    if (!(y.norm() > kRelativeTiny * up.norm()))
        return std::nullopt;
    y.normalize();
    Vec4 z = over - over.dot(w) * w;
    z -= z.dot(y) * y; // modified Gram–Schmidt: project from the updated vector
    if (!(z.norm() > kRelativeTiny * over.norm()))
        return std::nullopt;
    z.normalize();
    // det[x, y, z, w] = −det[y, z, w, x] (a 4-cycle is odd), and cross4 makes det[y, z, w, n] > 0.
    const Vec4 x = -cross4(y, z, w);
    Mat4 frame;
    frame << x, y, z, w;
    return frame;
}

std::optional<Mat5> lookAt(const Camera4 &camera) {
    const auto frame = lookAtFrame(camera.from, camera.to, camera.up, camera.over);
    if (!frame)
        return std::nullopt;
    Mat5 m = Mat5::Identity();
    m.topLeftCorner<4, 4>() = frame->transpose();
    m.topRightCorner<4, 1>() = -frame->transpose() * camera.to;
    return m;
}

} // namespace fourveo
