// The kernel point as a linear programme: maximise t subject to n_i·k + t ≤ n_i·q_i for every
// face i (n_i its unit outward normal, q_i a corner). With four unknowns and one constraint per
// face, the dual has only four rows:
//     minimise Σ d_i y_i  subject to  Σ y_i (n_i, 1) = (0, 0, 0, 1),  y ≥ 0,
// which the revised simplex method solves with a 4×4 basis; the optimal basis's simplex
// multipliers are (k, t). The dual is feasible for a closed surface (Σ area_i n_i = 0) and
// bounded (the primal is feasible: t can always be small enough).
#include "star_kernel.h"

#include <Eigen/LU>

#include <cmath>
#include <limits>

namespace fourveo::modelling::detail {

namespace {

using Vec4d = Eigen::Vector4d;
using Mat4d = Eigen::Matrix4d;

double marginAt(const ClosedSurface &s, const std::vector<Vec3> &n, const Vec3 &k) {
    double margin = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < s.triangles.size(); ++i)
        margin = std::min(margin, n[i].dot(s.positions[s.triangles[i][0]] - k));
    return margin;
}

// Columns 0..m-1 are the faces, m..m+3 the phase-one artificial columns (unit vectors).
class DualSimplex {
public:
    DualSimplex(const std::vector<Vec3> &normals, const std::vector<double> &d)
        : m_normals(normals)
        , m_d(d)
        , m_m(normals.size()) {}

    bool solve(Vec4d &multipliers) {
        for (int r = 0; r < 4; ++r)
            m_basis[r] = m_m + r;
        if (!run(1))
            return false;
        Vec4d x;
        if (!basicSolution(x) || x.sum() < -1.0)
            return false;
        double artificial = 0.0;
        for (int r = 0; r < 4; ++r)
            if (m_basis[r] >= m_m)
                artificial += x[r];
        if (artificial > 1e-9)
            return false; // cannot happen for a closed surface; refuse rather than guess
        if (!run(2))
            return false;
        return multipliersOf(2, multipliers);
    }

private:
    Vec4d column(std::size_t j) const {
        if (j >= m_m)
            return Vec4d::Unit(int(j - m_m));
        return Vec4d(m_normals[j].x(), m_normals[j].y(), m_normals[j].z(), 1.0);
    }
    double cost(int phase, std::size_t j) const {
        if (phase == 1)
            return j >= m_m ? 1.0 : 0.0;
        return j >= m_m ? 0.0 : m_d[j];
    }
    Mat4d basisMatrix() const {
        Mat4d B;
        for (int r = 0; r < 4; ++r)
            B.col(r) = column(m_basis[r]);
        return B;
    }
    bool basicSolution(Vec4d &x) const {
        Eigen::FullPivLU<Mat4d> lu(basisMatrix());
        if (!lu.isInvertible())
            return false;
        x = lu.solve(Vec4d(0, 0, 0, 1));
        return true;
    }
    bool multipliersOf(int phase, Vec4d &pi) const {
        Vec4d cB;
        for (int r = 0; r < 4; ++r)
            cB[r] = cost(phase, m_basis[r]);
        Eigen::FullPivLU<Mat4d> luT(basisMatrix().transpose());
        if (!luT.isInvertible())
            return false;
        pi = luT.solve(cB);
        return true;
    }

    bool run(int phase) {
        constexpr double eps = 1e-12;
        // A sphere of 20480 faces pushed to random radii takes 13 steps; the cap keeps a
        // pathological input from running for hours (it is then refused as not star-shaped).
        const std::size_t maxIterations = 20000;
        int degenerateRun = 0;
        for (std::size_t iteration = 0; iteration < maxIterations; ++iteration) {
            Eigen::FullPivLU<Mat4d> lu(basisMatrix());
            if (!lu.isInvertible())
                return false;
            const Vec4d x = lu.solve(Vec4d(0, 0, 0, 1));
            Vec4d pi;
            if (!multipliersOf(phase, pi))
                return false;
            // Pricing: Dantzig's most negative reduced cost, or Bland's first negative one after
            // a run of degenerate steps (the dual is highly degenerate; Bland's rule cannot cycle).
            const bool bland = degenerateRun > 50;
            std::size_t entering = m_m;
            double best = -eps;
            for (std::size_t j = 0; j < m_m; ++j) {
                const double r = cost(phase, j) - pi.dot(column(j));
                if (r < best) {
                    best = r;
                    entering = j;
                    if (bland)
                        break;
                }
            }
            if (entering == m_m)
                return true; // optimal
            const Vec4d dir = lu.solve(column(entering));
            int leaving = -1;
            double ratio = std::numeric_limits<double>::infinity();
            for (int r = 0; r < 4; ++r) {
                double q;
                if (phase == 2 && m_basis[r] >= m_m && std::abs(dir[r]) > eps)
                    q = 0.0; // an artificial left at zero must leave before it could grow
                else if (dir[r] > eps)
                    q = std::max(0.0, x[r]) / dir[r];
                else
                    continue;
                if (q < ratio - eps ||
                    (q <= ratio + eps && leaving >= 0 && m_basis[r] < m_basis[leaving])) {
                    ratio = q;
                    leaving = r;
                }
            }
            if (leaving < 0)
                return false; // unbounded: not for a closed surface
            degenerateRun = ratio <= eps ? degenerateRun + 1 : 0;
            m_basis[leaving] = entering;
        }
        return false;
    }

    const std::vector<Vec3> &m_normals;
    const std::vector<double> &m_d;
    std::size_t m_m;
    std::size_t m_basis[4] = {};
};

} // namespace

KernelPoint starCentre(const ClosedSurface &surface, const std::vector<Vec3> &unitNormals) {
    Vec3 lo = surface.positions[0], hi = lo;
    for (const Vec3 &p : surface.positions) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    const double extent = (hi - lo).norm();
    KernelPoint centroid{surface.centroid, marginAt(surface, unitNormals, surface.centroid)};
    if (centroid.margin >= 1e-3 * extent)
        return centroid;

    // Solve in coordinates centred on the centroid and scaled to the extent, for the tolerances.
    std::vector<double> d(surface.triangles.size());
    for (std::size_t i = 0; i < d.size(); ++i)
        d[i] = unitNormals[i].dot(surface.positions[surface.triangles[i][0]] - surface.centroid) /
               extent;
    Vec4d pi;
    if (!DualSimplex(unitNormals, d).solve(pi))
        return centroid;
    const Vec3 k = surface.centroid + extent * pi.head<3>();
    const KernelPoint best{k, marginAt(surface, unitNormals, k)};
    return best.margin > centroid.margin ? best : centroid;
}

} // namespace fourveo::modelling::detail
