#include "number_format.h"

#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace fourveo::detail {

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
