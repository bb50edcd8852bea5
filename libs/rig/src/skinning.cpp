#include <fourveo/rig/skinning.h>

#include "rig_text.h"
#include "skinning_kernels.h"

#include <fourveo/math/rotor4.h>
#include <fourveo/mesh/parallel_for.h>

#include <Eigen/SVD>

#include <atomic>
#include <cmath>

namespace fourveo::rig {

namespace {

// The kernels read the palette and the positions as flat arrays of doubles.
static_assert(sizeof(SkinningPalette::Affine) == 20 * sizeof(double));
static_assert(sizeof(SkinningPalette::RotorCoeffs) == 8 * sizeof(double));
static_assert(sizeof(Vec4) == 4 * sizeof(double));

std::atomic<bool> g_simd{true};

bool useSimd() {
    return g_simd.load(std::memory_order_relaxed) && detail::haveAvx2Fma();
}

detail::KernelData kernelData(const SkinBinding &binding, const SkinningPalette &palette,
                              std::span<const Vec4> rest, std::span<Vec4> out) {
    return {binding.weights().offsets.data(),
            binding.weights().entries.data(),
            palette.affine.empty() ? nullptr : palette.affine[0].data(),
            palette.rotors.empty() ? nullptr : palette.rotors[0].data(),
            binding.centres().empty() ? nullptr : binding.centres()[0].data(),
            rest.empty() ? nullptr : rest[0].data(),
            out.empty() ? nullptr : out[0].data(),
            palette.pairSigns.empty() ? nullptr : palette.pairSigns.data(),
            palette.rotors.size()};
}

// Vertices per block handed to a thread: large enough that the hand-out costs nothing next to
// the work (a block is ~50 µs of linear blend), small enough to balance two loaded cores.
constexpr std::size_t kGrain = 8192;

using detail::setRigError;

bool isFiniteAffine(const Mat5 &m) {
    return m.allFinite() && m(4, 0) == 0.0 && m(4, 1) == 0.0 && m(4, 2) == 0.0 && m(4, 3) == 0.0 &&
           m(4, 4) == 1.0;
}

bool checkSizes(const SkinBinding &binding, const SkinningPalette &palette,
                std::span<const Vec4> rest, std::span<Vec4> out, std::string *error) {
    if (palette.affine.size() != binding.jointCount() ||
        palette.rotors.size() != binding.jointCount() ||
        palette.stretch.size() != binding.jointCount() ||
        palette.pairSigns.size() != (binding.jointCount() <= kMaxPairSignJoints
                                         ? binding.jointCount() * binding.jointCount()
                                         : 0)) {
        setRigError(error,
                    QT_TRANSLATE_NOOP("fourveo::rig", "the palette has %1 joints, the binding %2"),
                    {std::to_string(palette.affine.size()), std::to_string(binding.jointCount())});
        return false;
    }
    if (rest.size() != binding.vertexCount() || out.size() != binding.vertexCount()) {
        setRigError(
            error,
            QT_TRANSLATE_NOOP("fourveo::rig", "skinning %1 vertices into %2 for a binding of %3"),
            {std::to_string(rest.size()), std::to_string(out.size()),
             std::to_string(binding.vertexCount())});
        return false;
    }
    return true;
}

// Hamilton product on Eigen's coefficient order (x, y, z, w) = w + x·i + y·j + z·k.
inline Vec4 quatMul(const Vec4 &p, const Vec4 &q) {
    return Vec4(p[3] * q[0] + p[0] * q[3] + p[1] * q[2] - p[2] * q[1],
                p[3] * q[1] - p[0] * q[2] + p[1] * q[3] + p[2] * q[0],
                p[3] * q[2] + p[0] * q[1] - p[1] * q[0] + p[2] * q[3],
                p[3] * q[3] - p[0] * q[0] - p[1] * q[1] - p[2] * q[2]);
}

// Polar decomposition A = Q P with Q a rotation. An orthogonal A (to 1e-12) is its own Q.
void polar(const Mat4 &a, Mat4 &q, Mat4 &p, bool &stretched) {
    if ((a.transpose() * a - Mat4::Identity()).cwiseAbs().maxCoeff() <= 1e-12 &&
        a.determinant() > 0.0) {
        q = a;
        p = Mat4::Identity();
        stretched = false;
        return;
    }
    const Eigen::JacobiSVD<Mat4> svd(a, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Mat4 u = svd.matrixU();
    Vec4 sigma = svd.singularValues();
    const Mat4 &v = svd.matrixV();
    if ((u * v.transpose()).determinant() < 0.0) {
        // A mirrors: keep Q a rotation and let P carry the reflection along the weakest axis.
        u.col(3) = -u.col(3);
        sigma[3] = -sigma[3];
    }
    q = u * v.transpose();
    p = v * sigma.asDiagonal() * v.transpose();
    stretched = (p - Mat4::Identity()).cwiseAbs().maxCoeff() > 1e-12;
}

struct RotorKernelData {
    const std::uint32_t *offsets;
    const Influence *entries;
    const SkinningPalette::Affine *affine;
    const SkinningPalette::RotorCoeffs *rotors;
    const Mat4 *stretch;
    const Vec4 *centres; ///< null: each vertex's rest position
    const Vec4 *rest;
    Vec4 *out;
};

// The rotor blend of vertices [begin, end); the stretch sum is compiled out when no joint scales.
template <bool kStretch>
void rotorBlendRange(const RotorKernelData &d, std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
        const Vec4 p = d.rest[i];
        const Vec4 c = d.centres ? d.centres[i] : p;
        const Influence &first = d.entries[d.offsets[i]];
        const SkinningPalette::RotorCoeffs &q0 = d.rotors[first.joint];
        SkinningPalette::RotorCoeffs q = first.weight * q0;
        SkinningPalette::Affine blend = first.weight * d.affine[first.joint];
        Mat4 stretch = Mat4::Identity();
        if constexpr (kStretch)
            stretch = first.weight * d.stretch[first.joint];
        for (std::uint32_t e = d.offsets[i] + 1; e < d.offsets[i + 1]; ++e) {
            const Influence &inf = d.entries[e];
            const SkinningPalette::RotorCoeffs &qj = d.rotors[inf.joint];
            // The whole pair flips, never one quaternion of it.
            q += (qj.dot(q0) < 0.0 ? -inf.weight : inf.weight) * qj;
            blend += inf.weight * d.affine[inf.joint];
            if constexpr (kStretch)
                stretch += inf.weight * d.stretch[inf.joint];
        }
        Vec4 left = q.head<4>();
        Vec4 right = q.tail<4>();
        const double n2 = left.squaredNorm() * right.squaredNorm();
        if (!(n2 > 1e-24)) {
            // Opposite rotations in equal parts (R and −R) have no blend: the heaviest wins.
            left = q0.head<4>();
            right = q0.tail<4>();
        } else {
            left /= std::sqrt(n2); // scales the product qL·x·qR by 1 / (|qL| |qR|)
        }
        Vec4 local = p - c;
        if constexpr (kStretch)
            local = stretch * local;
        d.out[i] = quatMul(quatMul(left, local), right) + blend.leftCols<4>() * c + blend.col(4);
    }
}

} // namespace

bool bindSkin(const SkinWeights &weights, std::span<const Mat5> bindWorld, std::size_t vertexCount,
              std::span<const Vec4> centres, SkinBinding &out, std::string *error) {
    if (!weights.validate(vertexCount, bindWorld.size(), error))
        return false;
    std::vector<Mat5> inverse(bindWorld.size());
    for (std::size_t j = 0; j < bindWorld.size(); ++j) {
        const Mat5 &b = bindWorld[j];
        if (!isFiniteAffine(b)) {
            setRigError(
                error,
                QT_TRANSLATE_NOOP("fourveo::rig", "joint %1: bind matrix is not finite and affine"),
                {std::to_string(j)});
            return false;
        }
        const Mat4 linear = b.topLeftCorner<4, 4>();
        const double scale = linear.cwiseAbs().maxCoeff();
        if (!(std::abs(linear.determinant()) > 1e-14 * scale * scale * scale * scale)) {
            setRigError(error,
                        QT_TRANSLATE_NOOP("fourveo::rig", "joint %1: bind matrix is singular"),
                        {std::to_string(j)});
            return false;
        }
        const Mat4 inv = linear.inverse();
        inverse[j] = Mat5::Identity();
        inverse[j].topLeftCorner<4, 4>() = inv;
        inverse[j].topRightCorner<4, 1>() = -inv * b.topRightCorner<4, 1>();
    }
    if (!centres.empty()) {
        if (centres.size() != vertexCount) {
            setRigError(error,
                        QT_TRANSLATE_NOOP("fourveo::rig", "%1 centres of rotation for %2 vertices"),
                        {std::to_string(centres.size()), std::to_string(vertexCount)});
            return false;
        }
        for (std::size_t v = 0; v < centres.size(); ++v) {
            if (!centres[v].allFinite()) {
                setRigError(error,
                            QT_TRANSLATE_NOOP("fourveo::rig",
                                              "vertex %1: centre of rotation is not finite"),
                            {std::to_string(v)});
                return false;
            }
        }
    }
    out.m_weights = weights;
    out.m_inverseBind = std::move(inverse);
    out.m_centres.assign(centres.begin(), centres.end());
    out.m_vertexCount = vertexCount;
    return true;
}

bool updateSkinningPalette(const SkinBinding &binding, std::span<const Mat5> world,
                           SkinningPalette &palette, std::string *error) {
    if (world.size() != binding.jointCount()) {
        setRigError(
            error,
            QT_TRANSLATE_NOOP("fourveo::rig", "%1 joint matrices for a binding of %2 joints"),
            {std::to_string(world.size()), std::to_string(binding.jointCount())});
        return false;
    }
    for (std::size_t j = 0; j < world.size(); ++j) {
        if (!isFiniteAffine(world[j])) {
            setRigError(error,
                        QT_TRANSLATE_NOOP("fourveo::rig",
                                          "joint %1: world matrix is not finite and affine"),
                        {std::to_string(j)});
            return false;
        }
    }
    const std::size_t n = world.size();
    palette.skinning.resize(n);
    palette.affine.resize(n);
    palette.rotors.resize(n);
    palette.stretch.resize(n);
    palette.anyStretch = false;
    for (std::size_t j = 0; j < n; ++j) {
        const Mat5 s = world[j] * binding.inverseBindMatrices()[j];
        palette.skinning[j] = s;
        palette.affine[j] = s.topRows<4>();
        Mat4 q, p;
        bool stretched = false;
        polar(s.topLeftCorner<4, 4>(), q, p, stretched);
        const Rotor4 r = Rotor4::fromMatrix(q);
        palette.rotors[j].head<4>() = r.left().coeffs();
        palette.rotors[j].tail<4>() = r.right().coeffs();
        palette.stretch[j] = p;
        palette.anyStretch = palette.anyStretch || stretched;
    }
    alignRotorSigns(palette);
    return true;
}

void alignRotorSigns(SkinningPalette &palette) {
    const std::size_t n = palette.rotors.size();
    if (n > kMaxPairSignJoints) {
        palette.pairSigns.clear();
        return;
    }
    palette.pairSigns.resize(n * n);
    for (std::size_t a = 0; a < n; ++a)
        for (std::size_t b = 0; b < n; ++b)
            palette.pairSigns[a * n + b] =
                palette.rotors[b].dot(palette.rotors[a]) < 0.0 ? -0.0 : 0.0;
}

bool skinLinearBlend(const SkinBinding &binding, const SkinningPalette &palette,
                     std::span<const Vec4> rest, std::span<Vec4> out, int threads,
                     std::string *error) {
    if (!checkSizes(binding, palette, rest, out, error))
        return false;
    if (useSimd()) {
        const detail::KernelData data = kernelData(binding, palette, rest, out);
        parallelFor(threads, rest.size(), kGrain, [&](std::size_t begin, std::size_t end) {
            detail::linearBlendAvx2(data, begin, end);
        });
        return true;
    }
    const std::uint32_t *offsets = binding.weights().offsets.data();
    const Influence *entries = binding.weights().entries.data();
    const SkinningPalette::Affine *affine = palette.affine.data();
    parallelFor(threads, rest.size(), kGrain, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            const Vec4 p = rest[i];
            // Σ w S_j as one 4×5 matrix, then applied once: 20 multiply-adds per influence.
            SkinningPalette::Affine blend =
                entries[offsets[i]].weight * affine[entries[offsets[i]].joint];
            for (std::uint32_t e = offsets[i] + 1; e < offsets[i + 1]; ++e)
                blend += entries[e].weight * affine[entries[e].joint];
            out[i] = blend.leftCols<4>() * p + blend.col(4);
        }
    });
    return true;
}

bool skinRotorBlend(const SkinBinding &binding, const SkinningPalette &palette,
                    std::span<const Vec4> rest, std::span<Vec4> out, int threads,
                    std::string *error) {
    if (!checkSizes(binding, palette, rest, out, error))
        return false;
    if (!palette.anyStretch && useSimd()) {
        const detail::KernelData simd = kernelData(binding, palette, rest, out);
        parallelFor(threads, rest.size(), kGrain, [&](std::size_t begin, std::size_t end) {
            detail::rotorBlendAvx2(simd, begin, end);
        });
        return true;
    }
    const RotorKernelData data{binding.weights().offsets.data(),
                               binding.weights().entries.data(),
                               palette.affine.data(),
                               palette.rotors.data(),
                               palette.stretch.data(),
                               binding.centres().empty() ? nullptr : binding.centres().data(),
                               rest.data(),
                               out.data()};
    parallelFor(threads, rest.size(), kGrain, [&](std::size_t begin, std::size_t end) {
        if (palette.anyStretch)
            rotorBlendRange<true>(data, begin, end);
        else
            rotorBlendRange<false>(data, begin, end);
    });
    return true;
}

void setSkinningSimd(bool enabled) {
    g_simd.store(enabled, std::memory_order_relaxed);
}

bool skinningUsesSimd() {
    return useSimd();
}

} // namespace fourveo::rig
