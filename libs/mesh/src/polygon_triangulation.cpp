#include <fourveo/mesh/polygon_triangulation.h>

#include <Eigen/Geometry>

namespace fourveo {

namespace {

double cross2(const Eigen::Vector2d &a, const Eigen::Vector2d &b) {
    return a.x() * b.y() - a.y() * b.x();
}

// p inside or on the closed triangle (a, b, c), which is counter-clockwise.
bool inTriangle(const Eigen::Vector2d &p, const Eigen::Vector2d &a, const Eigen::Vector2d &b,
                const Eigen::Vector2d &c) {
    return cross2(b - a, p - a) >= 0 && cross2(c - b, p - b) >= 0 && cross2(a - c, p - c) >= 0;
}

} // namespace

std::vector<std::array<int, 3>> triangulatePolygon(const std::vector<Vec3> &corners) {
    const int n = static_cast<int>(corners.size());
    std::vector<std::array<int, 3>> out;
    if (n < 3)
        return out;
    if (n == 3)
        return {{0, 1, 2}};

    // Newell's normal points along the polygon's counter-clockwise side even when it is concave.
    Vec3 normal = Vec3::Zero();
    for (int i = 0; i < n; ++i) {
        const Vec3 &p = corners[i];
        const Vec3 &q = corners[(i + 1) % n];
        normal += Vec3((p.y() - q.y()) * (p.z() + q.z()), (p.z() - q.z()) * (p.x() + q.x()),
                       (p.x() - q.x()) * (p.y() + q.y()));
    }
    std::vector<int> remaining(n);
    for (int i = 0; i < n; ++i)
        remaining[i] = i;
    if (normal.norm() > 0.0) {
        // Plane coordinates with e1 × e2 = normal, so the polygon runs counter-clockwise in 2D.
        const Vec3 e3 = normal.normalized();
        const Vec3 e1 = e3.unitOrthogonal();
        const Vec3 e2 = e3.cross(e1);
        std::vector<Eigen::Vector2d> flat(n);
        for (int i = 0; i < n; ++i)
            flat[i] = Eigen::Vector2d(corners[i].dot(e1), corners[i].dot(e2));

        while (remaining.size() > 3) {
            const int m = static_cast<int>(remaining.size());
            bool clipped = false;
            for (int k = 0; k < m && !clipped; ++k) {
                const int ia = remaining[(k + m - 1) % m];
                const int ib = remaining[k];
                const int ic = remaining[(k + 1) % m];
                const auto &a = flat[ia], &b = flat[ib], &c = flat[ic];
                if (cross2(b - a, c - b) <= 0) // reflex or straight: not an ear
                    continue;
                bool empty = true;
                for (int j : remaining) {
                    if (j == ia || j == ib || j == ic)
                        continue;
                    // A corner at the same place as an ear corner (a pinch) does not block it.
                    if (flat[j] == a || flat[j] == b || flat[j] == c)
                        continue;
                    if (inTriangle(flat[j], a, b, c)) {
                        empty = false;
                        break;
                    }
                }
                if (!empty)
                    continue;
                out.push_back({ia, ib, ic});
                remaining.erase(remaining.begin() + k);
                clipped = true;
            }
            if (!clipped)
                break; // degenerate or self-intersecting: fan the rest
        }
    }
    for (std::size_t k = 1; k + 1 < remaining.size(); ++k)
        out.push_back({remaining[0], remaining[k], remaining[k + 1]});
    return out;
}

} // namespace fourveo
