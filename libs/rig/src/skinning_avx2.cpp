#include "skinning_kernels.h"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define FOURVEO_RIG_AVX2 1
#include <immintrin.h>
#endif

#include <cmath>

namespace fourveo::rig::detail {

#if FOURVEO_RIG_AVX2

bool haveAvx2Fma() {
    static const bool have = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    return have;
}

#define FOURVEO_RIG_TARGET __attribute__((target("avx2,fma")))

namespace {

// S_j p for the 4×5 column-major matrix m and the broadcast coordinates of p.
FOURVEO_RIG_TARGET inline __m256d apply(const double *m, __m256d x, __m256d y, __m256d z,
                                        __m256d w) {
    __m256d r = _mm256_fmadd_pd(_mm256_loadu_pd(m), x, _mm256_loadu_pd(m + 16));
    r = _mm256_fmadd_pd(_mm256_loadu_pd(m + 4), y, r);
    r = _mm256_fmadd_pd(_mm256_loadu_pd(m + 8), z, r);
    return _mm256_fmadd_pd(_mm256_loadu_pd(m + 12), w, r);
}

// The sum of the four lanes, in every lane.
FOURVEO_RIG_TARGET inline __m256d broadcastSum(__m256d v) {
    const __m256d halves = _mm256_add_pd(v, _mm256_permute2f128_pd(v, v, 1));
    return _mm256_add_pd(halves, _mm256_permute_pd(halves, 0b0101));
}

// Hamilton products on the coefficient order (x, y, z, w) = w + x·i + y·j + z·k, as sums of
// signed permutations: q·v = q.w v + q.x (i v) + q.y (j v) + q.z (k v) and
// v·q = q.w v + q.x (v i) + q.y (v j) + q.z (v k). The signs are flipped with XOR masks.
// Lane k of v in every lane.
template <int k>
FOURVEO_RIG_TARGET inline __m256d lane(__m256d v) {
    return _mm256_permute4x64_pd(v, _MM_SHUFFLE(k, k, k, k));
}

FOURVEO_RIG_TARGET inline __m256d flip(__m256d v, double a, double b, double c, double d) {
    return _mm256_xor_pd(v, _mm256_setr_pd(a, b, c, d));
}

FOURVEO_RIG_TARGET inline __m256d leftMultiply(__m256d q, __m256d v) {
    // i v = (w, −z, y, −x), j v = (z, w, −x, −y), k v = (−y, x, w, −z)
    const __m256d iv =
        flip(_mm256_permute4x64_pd(v, _MM_SHUFFLE(0, 1, 2, 3)), 0.0, -0.0, 0.0, -0.0);
    const __m256d jv =
        flip(_mm256_permute4x64_pd(v, _MM_SHUFFLE(1, 0, 3, 2)), 0.0, 0.0, -0.0, -0.0);
    const __m256d kv =
        flip(_mm256_permute4x64_pd(v, _MM_SHUFFLE(2, 3, 0, 1)), -0.0, 0.0, 0.0, -0.0);
    __m256d r = _mm256_mul_pd(lane<3>(q), v);
    r = _mm256_fmadd_pd(lane<0>(q), iv, r);
    r = _mm256_fmadd_pd(lane<1>(q), jv, r);
    return _mm256_fmadd_pd(lane<2>(q), kv, r);
}

FOURVEO_RIG_TARGET inline __m256d rightMultiply(__m256d v, __m256d q) {
    // v i = (w, z, −y, −x), v j = (−z, w, x, −y), v k = (y, −x, w, −z)
    const __m256d vi =
        flip(_mm256_permute4x64_pd(v, _MM_SHUFFLE(0, 1, 2, 3)), 0.0, 0.0, -0.0, -0.0);
    const __m256d vj =
        flip(_mm256_permute4x64_pd(v, _MM_SHUFFLE(1, 0, 3, 2)), -0.0, 0.0, 0.0, -0.0);
    const __m256d vk =
        flip(_mm256_permute4x64_pd(v, _MM_SHUFFLE(2, 3, 0, 1)), 0.0, -0.0, 0.0, -0.0);
    __m256d r = _mm256_mul_pd(lane<3>(q), v);
    r = _mm256_fmadd_pd(lane<0>(q), vi, r);
    r = _mm256_fmadd_pd(lane<1>(q), vj, r);
    return _mm256_fmadd_pd(lane<2>(q), vk, r);
}

} // namespace

FOURVEO_RIG_TARGET void linearBlendAvx2(const KernelData &d, std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
        const double *p = d.rest + 4 * i;
        const __m256d x = _mm256_broadcast_sd(p), y = _mm256_broadcast_sd(p + 1),
                      z = _mm256_broadcast_sd(p + 2), w = _mm256_broadcast_sd(p + 3);
        __m256d acc = _mm256_setzero_pd();
        for (std::uint32_t e = d.offsets[i]; e < d.offsets[i + 1]; ++e) {
            const Influence &inf = d.entries[e];
            acc = _mm256_fmadd_pd(_mm256_set1_pd(inf.weight),
                                  apply(d.affine + 20 * std::size_t(inf.joint), x, y, z, w), acc);
        }
        _mm256_storeu_pd(d.out + 4 * i, acc);
    }
}

// kTable: the pair signs come from the palette's table instead of a dot product per influence.
template <bool kTable>
FOURVEO_RIG_TARGET void rotorBlendRange(const KernelData &d, std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
        const double *p = d.rest + 4 * i;
        const double *c = d.centres ? d.centres + 4 * i : p;
        const __m256d cx = _mm256_broadcast_sd(c), cy = _mm256_broadcast_sd(c + 1),
                      cz = _mm256_broadcast_sd(c + 2), cw = _mm256_broadcast_sd(c + 3);
        const Influence &first = d.entries[d.offsets[i]];
        const double *q0 = d.rotors + 8 * std::size_t(first.joint);
        const __m256d l0 = _mm256_loadu_pd(q0), r0 = _mm256_loadu_pd(q0 + 4);
        const __m256d w0 = _mm256_set1_pd(first.weight);
        __m256d left = _mm256_mul_pd(w0, l0);
        __m256d right = _mm256_mul_pd(w0, r0);
        __m256d moved =
            _mm256_mul_pd(w0, apply(d.affine + 20 * std::size_t(first.joint), cx, cy, cz, cw));
        for (std::uint32_t e = d.offsets[i] + 1; e < d.offsets[i + 1]; ++e) {
            const Influence &inf = d.entries[e];
            const double *q = d.rotors + 8 * std::size_t(inf.joint);
            const __m256d l = _mm256_loadu_pd(q), r = _mm256_loadu_pd(q + 4);
            const __m256d w = _mm256_set1_pd(inf.weight);
            // The whole pair flips when qL·qL0 + qR·qR0 < 0, never one quaternion of it: the
            // weight takes the sign of the dot product (no branch to mispredict).
            __m256d ws;
            if constexpr (kTable) {
                ws = _mm256_xor_pd(
                    w, _mm256_broadcast_sd(d.pairSigns + first.joint * d.jointCount + inf.joint));
            } else {
                const __m256d dot = broadcastSum(_mm256_fmadd_pd(l, l0, _mm256_mul_pd(r, r0)));
                ws = _mm256_xor_pd(w, _mm256_and_pd(dot, _mm256_set1_pd(-0.0)));
            }
            left = _mm256_fmadd_pd(ws, l, left);
            right = _mm256_fmadd_pd(ws, r, right);
            moved = _mm256_fmadd_pd(
                w, apply(d.affine + 20 * std::size_t(inf.joint), cx, cy, cz, cw), moved);
        }
        const double n2 = _mm256_cvtsd_f64(broadcastSum(_mm256_mul_pd(left, left))) *
                          _mm256_cvtsd_f64(broadcastSum(_mm256_mul_pd(right, right)));
        if (!(n2 > 1e-24)) {
            // Opposite rotations in equal parts (R and −R) have no blend: the heaviest wins.
            left = l0;
            right = r0;
        } else {
            left = _mm256_mul_pd(left, _mm256_set1_pd(1.0 / std::sqrt(n2))); // by |qL| |qR|
        }
        const __m256d local = _mm256_sub_pd(_mm256_loadu_pd(p), _mm256_loadu_pd(c));
        const __m256d rotated = rightMultiply(leftMultiply(left, local), right);
        _mm256_storeu_pd(d.out + 4 * i, _mm256_add_pd(rotated, moved));
    }
}

FOURVEO_RIG_TARGET void rotorBlendAvx2(const KernelData &d, std::size_t begin, std::size_t end) {
    if (d.pairSigns)
        rotorBlendRange<true>(d, begin, end);
    else
        rotorBlendRange<false>(d, begin, end);
}

#else

bool haveAvx2Fma() {
    return false;
}
void linearBlendAvx2(const KernelData &, std::size_t, std::size_t) {}
void rotorBlendAvx2(const KernelData &, std::size_t, std::size_t) {}

#endif

} // namespace fourveo::rig::detail
