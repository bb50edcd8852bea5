#include <fourveo/mesh/allocator_tuning.h>

#include <cstdlib> // defines __GLIBC__ with glibc

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace fourveo {

void keepFreedMemoryForReuse() {
#if defined(__GLIBC__)
    // Blocks up to 32 MiB (glibc's largest mmap threshold) come from the heap, and the heap's top
    // is not trimmed until a gigabyte is free there.
    mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
    mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);
#endif
}

} // namespace fourveo
