#include <fourveo/mesh/reserve.h>

#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace fourveo {

void adviseHugePages(void *data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    constexpr std::uintptr_t kHugePage = std::uintptr_t(2) << 20;
    const auto first = reinterpret_cast<std::uintptr_t>(data);
    const std::uintptr_t begin = (first + kHugePage - 1) & ~(kHugePage - 1);
    const std::uintptr_t end = (first + bytes) & ~(kHugePage - 1);
    // Only whole huge pages inside the range: the advice must not reach memory of another
    // allocation. A refusal (no transparent huge pages in this kernel) changes nothing.
    if (end > begin)
        madvise(reinterpret_cast<void *>(begin), end - begin, MADV_HUGEPAGE);
#else
    (void)data;
    (void)bytes;
#endif
}

} // namespace fourveo
