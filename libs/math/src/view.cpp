#include <fourveo/math/vector4.h>
#include <fourveo/math/view.h>

namespace fourveo {

std::optional<Mat4> lookAtFrame(const Vec4 &from, const Vec4 &to, const Vec4 &up, const Vec4 &over)
{
    constexpr double kTiny = 1e-12;
    Vec4 w = from - to;
    if (w.norm() < kTiny)
        return std::nullopt;
    w.normalize();
    Vec4 y = up - up.dot(w) * w;
    if (y.norm() < kTiny)
        return std::nullopt;
    y.normalize();
    Vec4 z = over - over.dot(w) * w - over.dot(y) * y;
    if (z.norm() < kTiny)
        return std::nullopt;
    z.normalize();
    // det[x, y, z, w] = −det[y, z, w, x] (a 4-cycle is odd), and cross4 makes det[y, z, w, n] > 0.
    const Vec4 x = -cross4(y, z, w);
    Mat4 frame;
    frame << x, y, z, w;
    return frame;
}

std::optional<Mat5> lookAt(const Camera4 &camera)
{
    const auto frame = lookAtFrame(camera.from, camera.to, camera.up, camera.over);
    if (!frame)
        return std::nullopt;
    Mat5 m = Mat5::Identity();
    m.topLeftCorner<4, 4>() = frame->transpose();
    m.topRightCorner<4, 1>() = -frame->transpose() * camera.to;
    return m;
}

} // namespace fourveo
