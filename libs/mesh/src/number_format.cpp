#include "number_format.h"

#include <fourveo/mesh/reserve.h>

namespace fourveo::detail {

void reserveLargeBuffer(std::string &buffer, std::size_t capacity) {
    if (capacity <= buffer.capacity())
        return;
    buffer.reserve(capacity);
    // The untouched tail only: what is written already has its pages.
    adviseHugePages(buffer.data() + buffer.size(), buffer.capacity() - buffer.size());
}

} // namespace fourveo::detail
