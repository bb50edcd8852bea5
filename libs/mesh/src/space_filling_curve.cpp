#include "space_filling_curve.h"

#include <algorithm>
#include <cstddef>

namespace fourveo::detail {

namespace {

/// Spreads the 16 bits of x to every fourth bit of a 64-bit word (bit i goes to bit 4i).
std::uint64_t spreadBy4(std::uint64_t x) {
    x &= 0xffffu;
    x = (x | (x << 24)) & 0x000000ff000000ffull;
    x = (x | (x << 12)) & 0x000f000f000f000full;
    x = (x | (x << 6)) & 0x0303030303030303ull;
    x = (x | (x << 3)) & 0x1111111111111111ull;
    return x;
}

} // namespace

std::uint64_t hilbertKey4(const std::array<std::uint32_t, 4> &cell) {
    // J. Skilling, "Programming the Hilbert curve" (AIP Conf. Proc. 707, 2004): AxesToTranspose
    // written without branches, then the transposed bits are interleaved, most significant
    // first, x0 leading.
    constexpr int kBits = kHilbertBits;
    constexpr std::uint32_t kMask = (1u << kBits) - 1;
    std::uint32_t x0 = cell[0] & kMask, x1 = cell[1] & kMask, x2 = cell[2] & kMask,
                  x3 = cell[3] & kMask;
    for (int bit = kBits - 1; bit > 0; --bit) {
        const std::uint32_t p = (1u << bit) - 1;
        // Axis i: where its bit is set, invert the low bits of x0, else exchange them with x0.
        x0 ^= p & (0u - ((x0 >> bit) & 1u));
        auto step = [&](std::uint32_t &xi) {
            const std::uint32_t set = 0u - ((xi >> bit) & 1u);
            const std::uint32_t t = (x0 ^ xi) & p & ~set;
            x0 ^= (p & set) | t;
            xi ^= t;
        };
        step(x1);
        step(x2);
        step(x3);
    }
    x1 ^= x0;
    x2 ^= x1;
    x3 ^= x2;
    std::uint32_t t = 0;
    for (int bit = kBits - 1; bit > 0; --bit)
        t ^= (0u - ((x3 >> bit) & 1u)) & ((1u << bit) - 1);
    x0 ^= t;
    x1 ^= t;
    x2 ^= t;
    x3 ^= t;
    return (spreadBy4(x0) << 3) | (spreadBy4(x1) << 2) | (spreadBy4(x2) << 1) | spreadBy4(x3);
}

std::vector<std::uint32_t> sortByKey(const std::vector<std::uint64_t> &keys) {
    // LSD radix sort on 16-bit digits of (key, index) pairs; digits that are equal everywhere
    // are skipped.
    const std::size_t n = keys.size();
    struct Item {
        std::uint64_t key;
        std::uint32_t index;
    };
    std::vector<Item> a(n), b(n);
    std::uint64_t all = ~std::uint64_t(0), any = 0;
    for (std::size_t i = 0; i < n; ++i) {
        a[i] = {keys[i], static_cast<std::uint32_t>(i)};
        all &= keys[i];
        any |= keys[i];
    }
    const std::uint64_t varying = any ^ all; // bits that differ between some keys
    std::vector<std::size_t> count(1u << 16);
    for (int shift = 0; shift < 64; shift += 16) {
        if (((varying >> shift) & 0xffffu) == 0)
            continue;
        std::fill(count.begin(), count.end(), 0);
        for (const Item &it : a)
            ++count[(it.key >> shift) & 0xffffu];
        std::size_t sum = 0;
        for (std::size_t &c : count) {
            const std::size_t here = c;
            c = sum;
            sum += here;
        }
        for (const Item &it : a)
            b[count[(it.key >> shift) & 0xffffu]++] = it;
        a.swap(b);
    }
    std::vector<std::uint32_t> order(n);
    for (std::size_t i = 0; i < n; ++i)
        order[i] = a[i].index;
    return order;
}

} // namespace fourveo::detail
