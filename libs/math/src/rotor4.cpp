#include <fourveo/math/rotor4.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace fourveo {

namespace {

// Quaternion coordinates are indexed like Eigen's coeffs() and like Vec4: 0 = i, 1 = j, 2 = k,
// 3 = the real unit. So the 4-vector (x, y, z, w) and the quaternion w + x·i + y·j + z·k share
// the same index for every component.
constexpr int kReal = 3;

struct SignedUnit {
    int index;
    int sign;
};

// Hamilton product of two basis units: i·j = k, j·k = i, k·i = j, and i² = j² = k² = −1.
constexpr SignedUnit unitProduct(int a, int b) {
    if (a == kReal)
        return {b, 1};
    if (b == kReal)
        return {a, 1};
    if (a == b)
        return {kReal, -1};
    const int c = 3 - a - b; // the third imaginary unit
    return {c, (b - a + 3) % 3 == 1 ? 1 : -1};
}

// The 16 maps B_pq : x ↦ e_p · x · e_q are signed permutation matrices and an orthogonal basis of
// the 4x4 matrices (⟨B_pq, B_p'q'⟩ = 4·δ_pp'·δ_qq', the isomorphism ℍ ⊗ ℍ ≅ ℝ^{4×4}). Column j of
// B_pq has its single entry `sign` in row `row`.
struct AssociateEntry {
    int row;
    int sign;
};
using AssociateTable = std::array<std::array<std::array<AssociateEntry, 4>, 4>, 4>;

constexpr AssociateTable makeAssociateTable() {
    AssociateTable table{};
    for (int p = 0; p < 4; ++p) {
        for (int q = 0; q < 4; ++q) {
            for (int j = 0; j < 4; ++j) {
                const SignedUnit pj = unitProduct(p, j);
                const SignedUnit pjq = unitProduct(pj.index, q);
                table[p][q][j] = {pjq.index, pj.sign * pjq.sign};
            }
        }
    }
    return table;
}
constexpr AssociateTable kAssociate = makeAssociateTable();

// Generators of the six plane rotations as (left, right) pure unit quaternions (indices 0..2):
// R_ab(θ) = (exp(θ/2 · uL), exp(θ/2 · uR)). For a plane with w, e_w is the real unit and
// x ↦ q·x·q with q = exp(−θ/2·u) turns u towards 1. For an imaginary plane (u, v),
// x ↦ q·x·q̄ with q = exp(θ/2·(u×v)) is the 3D rotation turning u towards v.
// The six pairs are orthogonal in ℝ⁶ with squared norm 2, which makes log() a projection.
struct Generator {
    int leftIndex;
    int leftSign;
    int rightIndex;
    int rightSign;
};
constexpr std::array<Generator, kPlaneCount> kGenerators{{
    {2, 1, 2, -1},  // xy: (k, −k)
    {1, -1, 1, 1},  // xz: (−j, j)
    {0, -1, 0, -1}, // xw: (−i, −i)
    {0, 1, 0, -1},  // yz: (i, −i)
    {1, -1, 1, -1}, // yw: (−j, −j)
    {2, -1, 2, -1}, // zw: (−k, −k)
}};

constexpr std::array<Plane, kPlaneCount> kOrthogonalPlane{Plane::ZW, Plane::YW, Plane::YZ,
                                                          Plane::XW, Plane::XZ, Plane::XY};

Eigen::Quaterniond quaternionFromCoeffs(const Vec4 &c) {
    Eigen::Quaterniond q;
    q.coeffs() = c;
    return q;
}

// exp of the pure quaternion ω (as a 3-vector): cos|ω| + ω/|ω|·sin|ω|.
Eigen::Quaterniond quaternionExp(const Vec3 &omega) {
    const double angle = omega.norm();
    // sin(a)/a loses nothing to cancellation, but is 0/0 at a = 0: use its series there.
    const double sinc = angle < 1e-8 ? 1.0 - angle * angle / 6.0 : std::sin(angle) / angle;
    Eigen::Quaterniond q;
    q.w() = std::cos(angle);
    q.vec() = omega * sinc;
    return q;
}

// log of a unit quaternion as a 3-vector ω with |ω| ∈ [0, π]; atan2 keeps it accurate near 0 and π.
Vec3 quaternionLog(const Eigen::Quaterniond &q) {
    const double s = q.vec().norm();
    const double angle = std::atan2(s, q.w());
    if (s == 0.0) {
        // q = ±1: the axis is arbitrary for −1 (any half-turn axis gives the same quaternion).
        return angle == 0.0 ? Vec3::Zero() : Vec3(angle, 0.0, 0.0);
    }
    return q.vec() * (angle / s);
}

// The quaternion angle in [0, π] of a unit quaternion.
double quaternionAngle(const Eigen::Quaterniond &q) {
    return std::atan2(q.vec().norm(), q.w());
}

// Left and right multiplication by q as 4x4 matrices in (x, y, z, w) order.
Mat4 leftMatrix(const Eigen::Quaterniond &q) {
    const double a = q.w(), b = q.x(), c = q.y(), d = q.z();
    Mat4 m;
    m << a, -d, c, b, //
        d, a, -b, c,  //
        -c, b, a, d,  //
        -b, -c, -d, a;
    return m;
}

Mat4 rightMatrix(const Eigen::Quaterniond &q) {
    const double a = q.w(), b = q.x(), c = q.y(), d = q.z();
    Mat4 m;
    m << a, d, -c, b, //
        -d, a, b, c,  //
        c, -b, a, d,  //
        -b, -c, -d, a;
    return m;
}

} // namespace

Rotor4::Rotor4()
    : m_left(Eigen::Quaterniond::Identity())
    , m_right(Eigen::Quaterniond::Identity()) {}

namespace {

// `q` itself when it is unit to rounding, else normalised. Normalising a quaternion that is
// already unit moves its last bits, so a rotor rebuilt from its own quaternions (a scene file
// read back) would differ from the one written, and every save and reopen would drift. Within
// 8 ulp of 1 is what one normalisation leaves.
Eigen::Quaterniond unitQuaternion(const Eigen::Quaterniond &q) {
    const double deviation = std::abs(q.squaredNorm() - 1.0);
    return deviation <= 8 * std::numeric_limits<double>::epsilon() ? q : q.normalized();
}

} // namespace

Rotor4::Rotor4(const Eigen::Quaterniond &left, const Eigen::Quaterniond &right)
    : m_left(unitQuaternion(left))
    , m_right(unitQuaternion(right)) {
    // Normalising here keeps long chains of compositions from drifting off the unit sphere.
}

Rotor4 Rotor4::fromPlaneAngle(Plane plane, double radians) {
    const Generator &g = kGenerators[static_cast<int>(plane)];
    const double c = std::cos(0.5 * radians);
    const double s = std::sin(0.5 * radians);
    Vec4 left(0, 0, 0, c);
    Vec4 right(0, 0, 0, c);
    left[g.leftIndex] = g.leftSign * s;
    right[g.rightIndex] = g.rightSign * s;
    return Rotor4(quaternionFromCoeffs(left), quaternionFromCoeffs(right));
}

Rotor4 Rotor4::fromDoubleRotation(Plane plane, double radians1, double radians2) {
    // Rotations in orthogonal planes commute, so the order does not matter.
    return fromPlaneAngle(plane, radians1) *
           fromPlaneAngle(kOrthogonalPlane[static_cast<int>(plane)], radians2);
}

Rotor4 Rotor4::fromPlaneAngles(const PlaneAngles &radians) {
    Rotor4 r;
    for (int i = 0; i < kPlaneCount; ++i) {
        if (radians[i] != 0.0)
            r = fromPlaneAngle(static_cast<Plane>(i), radians[i]) * r;
    }
    return r;
}

Rotor4 Rotor4::fromMatrix(const Mat4 &m) {
    // Van Elfrinkhof's construction: m = Σ l_p·r_q·B_pq, so the associate matrix
    // A_pq = ⟨B_pq, m⟩ / 4 equals l·rᵀ, a rank-one matrix. Every rotation, including the identity
    // and 180° double rotations, has a column of A with norm ≥ 1/2 (|r| = 1), so taking the
    // largest column never divides by a small number.
    Mat4 a;
    for (int p = 0; p < 4; ++p) {
        for (int q = 0; q < 4; ++q) {
            double sum = 0.0;
            for (int j = 0; j < 4; ++j) {
                const AssociateEntry &e = kAssociate[p][q][j];
                sum += e.sign * m(e.row, j);
            }
            a(p, q) = 0.25 * sum;
        }
    }
    int best = 0;
    a.colwise().squaredNorm().maxCoeff(&best);
    Vec4 l = a.col(best).normalized();
    Vec4 r = (a.transpose() * l).normalized();
    // One power-iteration step makes (l, r) the best rank-one fit when m is slightly off SO(4).
    l = (a * r).normalized();
    r = (a.transpose() * l).normalized();
    return Rotor4(quaternionFromCoeffs(l), quaternionFromCoeffs(r));
}

Rotor4 Rotor4::exp(const Bivector4 &b) {
    // The bivector maps linearly onto the pair of pure quaternions (ωL, ωR), and because left and
    // right multiplications commute, exp of the sum is the pair (exp ωL, exp ωR).
    Vec3 omegaL = Vec3::Zero();
    Vec3 omegaR = Vec3::Zero();
    for (int i = 0; i < kPlaneCount; ++i) {
        const Generator &g = kGenerators[i];
        omegaL[g.leftIndex] += 0.5 * g.leftSign * b[i];
        omegaR[g.rightIndex] += 0.5 * g.rightSign * b[i];
    }
    return Rotor4(quaternionExp(omegaL), quaternionExp(omegaR));
}

Mat4 Rotor4::toMatrix() const {
    return leftMatrix(m_left) * rightMatrix(m_right);
}

Vec4 Rotor4::rotate(const Vec4 &v) const {
    return (m_left * quaternionFromCoeffs(v) * m_right).coeffs();
}

Rotor4 Rotor4::operator*(const Rotor4 &other) const {
    // a·(b·x·b')·a' = (a·b)·x·(b'·a').
    return Rotor4(m_left * other.m_left, other.m_right * m_right);
}

Rotor4 Rotor4::inverse() const {
    return Rotor4(m_left.conjugate(), m_right.conjugate());
}

Rotor4 Rotor4::canonical() const {
    // The angles of the rotation are αL + αR and |αL − αR| (αL, αR the quaternion angles in
    // [0, π]); negating both quaternions replaces each α by π − α. αL + αR ≤ π, the shorter of the
    // two, holds exactly when cos αL + cos αR ≥ 0.
    if (m_left.w() + m_right.w() >= 0.0)
        return *this;
    return Rotor4(Eigen::Quaterniond(-m_left.coeffs()), Eigen::Quaterniond(-m_right.coeffs()));
}

Bivector4 Rotor4::log() const {
    const Rotor4 c = canonical();
    const Vec3 omegaL = quaternionLog(c.m_left);
    const Vec3 omegaR = quaternionLog(c.m_right);
    // The generator pairs are orthogonal with squared norm 2, so b_p = ⟨(ωL, ωR), g_p⟩ inverts
    // (ωL, ωR) = ½·Σ b_p·g_p.
    Bivector4 b{};
    for (int i = 0; i < kPlaneCount; ++i) {
        const Generator &g = kGenerators[i];
        b[i] = g.leftSign * omegaL[g.leftIndex] + g.rightSign * omegaR[g.rightIndex];
    }
    return b;
}

std::array<double, 2> Rotor4::angles() const {
    const Rotor4 c = canonical();
    const double alphaL = quaternionAngle(c.m_left);
    const double alphaR = quaternionAngle(c.m_right);
    return {alphaL + alphaR, std::abs(alphaL - alphaR)};
}

Rotor4 Rotor4::slerp(const Rotor4 &a, const Rotor4 &b, double t) {
    // Interpolate the relative rotation d = b·a⁻¹ on its shortest path: log() picks the sign of
    // (dL, dR) jointly, never one quaternion alone, and exp(t·log d) scales both of its angles by
    // t.
    const Bivector4 relative = (b * a.inverse()).log();
    Bivector4 scaled;
    for (int i = 0; i < kPlaneCount; ++i)
        scaled[i] = t * relative[i];
    return exp(scaled) * a;
}

bool Rotor4::isSameRotation(const Rotor4 &other, double tolerance) const {
    const double plus = (m_left.coeffs() - other.m_left.coeffs()).cwiseAbs().maxCoeff() +
                        (m_right.coeffs() - other.m_right.coeffs()).cwiseAbs().maxCoeff();
    const double minus = (m_left.coeffs() + other.m_left.coeffs()).cwiseAbs().maxCoeff() +
                         (m_right.coeffs() + other.m_right.coeffs()).cwiseAbs().maxCoeff();
    return std::min(plus, minus) <= tolerance;
}

} // namespace fourveo
