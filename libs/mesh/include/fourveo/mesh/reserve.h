#pragma once
// Reserving a reader's large arrays once, at their final size (from countLineKeywords() of
// text_scanner.h): an array grown by doubling is copied at every step and touches about twice
// its final memory, and on a large mesh file the page faults of that memory cost more than the
// parse itself (most of all on a virtual machine). The writers' output buffers take the same
// huge-page advice (number_format.h).
#include <cstddef>
#include <cstdint>
#include <new>
#include <stdexcept>
#include <vector>

namespace fourveo {

/// Asks the kernel to back the whole 2 MiB pages inside [data, data + bytes) with huge pages when
/// they are first touched (Linux's transparent huge pages in their `madvise` mode, Debian's
/// default): filling a large array then takes a 512th of the page faults. Does nothing for a
/// small range or where there are no transparent huge pages.
void adviseHugePages(void *data, std::size_t bytes);

/// `v.reserve(count)` and, for a large array, adviseHugePages() over its room. Only a hint: when
/// the memory is refused (an address-space limit), nothing is reserved and the array grows as
/// it is filled, or fails then, where the reader reports it.
template <typename T, typename Allocator>
void reserveForFilling(std::vector<T, Allocator> &v, std::size_t count) {
    if (count <= v.capacity())
        return;
    try {
        v.reserve(count);
    } catch (const std::bad_alloc &) {
        return;
    } catch (const std::length_error &) {
        return;
    }
    adviseHugePages(v.data(), v.capacity() * sizeof(T));
}

/// A count of keyword lines (countLineKeywords) capped by how many lines of at least
/// `shortestLine` bytes (line break included) `textBytes` can hold: a file of bare keywords
/// ("v" lines, which the reader then refuses) reserves no more than real lines would.
inline std::size_t plausibleCount(std::size_t counted, std::uint64_t textBytes,
                                  std::size_t shortestLine) {
    const std::uint64_t most = textBytes / shortestLine;
    return counted < most ? counted : static_cast<std::size_t>(most);
}

} // namespace fourveo
