#include "space_filling_curve.h"

#include <algorithm>
#include <cstddef>

namespace fourveo::detail {

std::uint64_t hilbertKey4(const std::array<std::uint32_t, 4> &cell) {
    // J. Skilling, "Programming the Hilbert curve" (AIP Conf. Proc. 707, 2004): AxesToTranspose,
    // then the transposed bits are interleaved, most significant first.
    constexpr int kBits = 16;
    constexpr int kDims = 4;
    std::array<std::uint32_t, kDims> x = cell;
    for (std::uint32_t &v : x)
        v &= (1u << kBits) - 1;
    for (std::uint32_t q = 1u << (kBits - 1); q > 1; q >>= 1) {
        const std::uint32_t p = q - 1;
        for (int i = 0; i < kDims; ++i) {
            if (x[i] & q) {
                x[0] ^= p;
            } else {
                const std::uint32_t t = (x[0] ^ x[i]) & p;
                x[0] ^= t;
                x[i] ^= t;
            }
        }
    }
    for (int i = 1; i < kDims; ++i)
        x[i] ^= x[i - 1];
    std::uint32_t t = 0;
    for (std::uint32_t q = 1u << (kBits - 1); q > 1; q >>= 1)
        if (x[kDims - 1] & q)
            t ^= q - 1;
    for (std::uint32_t &v : x)
        v ^= t;
    std::uint64_t key = 0;
    for (int bit = kBits - 1; bit >= 0; --bit)
        for (int i = 0; i < kDims; ++i)
            key = (key << 1) | ((x[i] >> bit) & 1u);
    return key;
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
