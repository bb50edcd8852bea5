#include "number_format.h"

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace fourveo::detail {

namespace {

// 10^j for j in [−64, 64] as correctly rounded doubles (from_chars rounds correctly).
constexpr int kPowMin = -64;
const std::array<double, 129> &powers() {
    static const std::array<double, 129> table = [] {
        std::array<double, 129> t{};
        for (int j = kPowMin; j <= 64; ++j) {
            char text[8] = {'1', 'e'};
            char *end = std::to_chars(text + 2, text + sizeof text, j).ptr;
            std::from_chars(text, end, t[j - kPowMin]);
        }
        return t;
    }();
    return table;
}

constexpr std::uint32_t kPow10u[10] = {1,      10,      100,      1000,      10000,
                                       100000, 1000000, 10000000, 100000000, 1000000000};

// Writes the digits of d (exactly n of them) at p.
inline void writeDigits(char *p, std::uint32_t d, int n) {
    for (int i = n - 1; i >= 0; --i) {
        p[i] = static_cast<char>('0' + d % 10);
        d /= 10;
    }
}

// Formats digits (no trailing zeros) × 10^exponent like std::to_chars does without a format:
// the shorter of fixed and scientific, fixed on a tie. In fixed form with trailing zeros every
// integer of that width is equally short, so std::to_chars writes the exact value (closest to
// it), which is `value` itself: such a float is an integer below 10^14.
char *formatDecimal(char *p, std::uint32_t digits, int n, int exponent, double value) {
    const int sciExp = exponent + n - 1;
    const int absSci = sciExp < 0 ? -sciExp : sciExp;
    const int sciLength = n + (n > 1 ? 1 : 0) + 2 + (absSci >= 100 ? 3 : 2);
    int fixedLength;
    if (exponent >= 0)
        fixedLength = n + exponent;
    else if (n + exponent > 0)
        fixedLength = n + 1;
    else
        fixedLength = 2 - exponent;
    if (fixedLength <= sciLength) {
        if (exponent > 0) {
            return writeUInt(p, static_cast<std::uint64_t>(value));
        } else if (exponent == 0) {
            writeDigits(p, digits, n);
        } else if (n + exponent > 0) {
            const int whole = n + exponent;
            char tmp[10];
            writeDigits(tmp, digits, n);
            std::memcpy(p, tmp, static_cast<std::size_t>(whole));
            p[whole] = '.';
            std::memcpy(p + whole + 1, tmp + whole, static_cast<std::size_t>(n - whole));
        } else {
            p[0] = '0';
            p[1] = '.';
            const int zeros = -exponent - n;
            std::memset(p + 2, '0', static_cast<std::size_t>(zeros));
            writeDigits(p + 2 + zeros, digits, n);
        }
        return p + fixedLength;
    }
    char tmp[10];
    writeDigits(tmp, digits, n);
    *p++ = tmp[0];
    if (n > 1) {
        *p++ = '.';
        std::memcpy(p, tmp + 1, static_cast<std::size_t>(n - 1));
        p += n - 1;
    }
    *p++ = 'e';
    *p++ = sciExp < 0 ? '-' : '+';
    if (absSci >= 100)
        *p++ = static_cast<char>('0' + absSci / 100);
    *p++ = static_cast<char>('0' + (absSci / 10) % 10);
    *p++ = static_cast<char>('0' + absSci % 10);
    return p;
}

// The fast path. Returns nullptr when a candidate lies too close to a rounding boundary (or two
// candidates are nearly equally close) for double arithmetic to decide.
char *writeFloatFast(char *p, float value) {
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(value);
    const std::uint32_t magnitude = bits & 0x7fffffffu;
    if (magnitude == 0 || magnitude >= 0x7f800000u)
        return nullptr; // zero, infinities and NaN go to std::to_chars
    if (bits >> 31)
        *p++ = '-';
    const double v = std::bit_cast<float>(magnitude);
    // The float's neighbours; the round-trip interval runs between the midpoints (exact in double).
    const double below = magnitude > 1 ? double(std::bit_cast<float>(magnitude - 1)) : 0.0;
    const double above =
        magnitude + 1 < 0x7f800000u ? double(std::bit_cast<float>(magnitude + 1)) : v + (v - below);
    const double low = (v + below) * 0.5;
    const double high = (v + above) * 0.5;

    // Decimal exponent k with 10^k ≤ v < 10^(k+1), from the binary exponent, then corrected.
    const int e2 = std::ilogb(v);
    int k = static_cast<int>(std::floor(e2 * 0.30102999566398120));
    const auto &pw = powers();
    // Scale so the value has 9 digits before the point: x in [1e8, 1e9).
    double scale = pw[8 - k - kPowMin];
    double x = v * scale;
    if (x >= 1e9) {
        ++k;
        scale = pw[8 - k - kPowMin];
        x = v * scale;
    } else if (x < 1e8) {
        --k;
        scale = pw[8 - k - kPowMin];
        x = v * scale;
    }
    if (x < 1e8 || x >= 1e9)
        return nullptr;
    const double lowS = low * scale, highS = high * scale;
    // Each scaled quantity carries a relative error of at most ~3·2⁻⁵³ (one rounding in the
    // table, one in the product), i.e. under 4e-7 absolute below 1e9; decide only with a margin
    // far above that.
    constexpr double kMargin = 1e-4;
    const auto xi = static_cast<std::uint64_t>(x);

    // Fewest digits n (1..9) with a multiple of 10^(9−n) strictly inside (lowS, highS). Existence
    // is monotone in n (append a zero), so search downwards from 9.
    std::uint64_t bestDigits = 0;
    int bestN = 0;
    for (int n = 9; n >= 1; --n) {
        const std::uint64_t step = kPow10u[9 - n];
        const std::uint64_t a = xi / step * step;
        const std::uint64_t b = a + step;
        const double da = static_cast<double>(a), db = static_cast<double>(b);
        if (std::abs(da - lowS) < kMargin || std::abs(db - highS) < kMargin ||
            std::abs(da - highS) < kMargin || std::abs(db - lowS) < kMargin)
            return nullptr;
        const bool aIn = da > lowS && da < highS;
        const bool bIn = db > lowS && db < highS;
        if (!aIn && !bIn)
            break;
        std::uint64_t chosen;
        if (aIn && bIn) {
            const double ea = x - da, eb = db - x;
            if (std::abs(ea - eb) < kMargin)
                return nullptr;
            chosen = ea < eb ? a : b;
        } else {
            chosen = aIn ? a : b;
        }
        bestDigits = chosen / step;
        bestN = n;
    }
    if (bestN == 0)
        return nullptr;
    int exponent = k - 8 + (9 - bestN);
    // A carry (for example 9.999 → 10) adds a digit; the number then ends in zeros.
    if (bestDigits >= kPow10u[bestN]) {
        bestDigits /= 10;
        ++exponent;
    }
    int n = bestN;
    while (n > 1 && bestDigits % 10 == 0) {
        bestDigits /= 10;
        --n;
        ++exponent;
    }
    return formatDecimal(p, static_cast<std::uint32_t>(bestDigits), n, exponent, v);
}

} // namespace

char *writeFloat(char *p, float v) {
    if (char *end = writeFloatFast(p, v))
        return end;
    return std::to_chars(p, p + kMaxFloatChars, v).ptr;
}

void reserveLargeBuffer(std::string &buffer, std::size_t capacity) {
    if (capacity <= buffer.capacity())
        return;
    buffer.reserve(capacity);
#if defined(MADV_HUGEPAGE)
    constexpr std::size_t kHuge = std::size_t(2) << 20;
    if (capacity < 2 * kHuge)
        return;
    // Only whole huge pages inside the untouched tail of the allocation; a hint, so errors are
    // ignored.
    const auto begin = reinterpret_cast<std::uintptr_t>(buffer.data() + buffer.size());
    const auto end = reinterpret_cast<std::uintptr_t>(buffer.data() + buffer.capacity());
    const std::uintptr_t first = (begin + kHuge - 1) & ~(kHuge - 1);
    const std::uintptr_t last = end & ~(kHuge - 1);
    if (last > first)
        (void)::madvise(reinterpret_cast<void *>(first), last - first, MADV_HUGEPAGE);
#endif
}

} // namespace fourveo::detail
