#pragma once
// Private: fast number formatting into a raw character buffer for the mesh writers. The caller
// guarantees room: up to 20 characters for an integer, 16 for a float, 25 for a double.
#include <charconv>
#include <cstdint>
#include <cstring>
#include <string>

namespace fourveo::detail {

constexpr std::size_t kMaxUIntChars = 20;
constexpr std::size_t kMaxFloatChars = 16;  // "-1.17549435e-38" is 15
constexpr std::size_t kMaxDoubleChars = 25; // "-2.2250738585072014e-308" is 24

inline int decimalDigits(std::uint64_t v) {
    int n = 1;
    for (;;) {
        if (v < 10)
            return n;
        if (v < 100)
            return n + 1;
        if (v < 1000)
            return n + 2;
        if (v < 10000)
            return n + 3;
        v /= 10000;
        n += 4;
    }
}

/// Writes v in decimal at p and returns the end. Two digits per step from a table.
inline char *writeUInt(char *p, std::uint64_t v) {
    static constexpr char kPairs[] =
        "00010203040506070809101112131415161718192021222324252627282930"
        "31323334353637383940414243444546474849505152535455565758596061"
        "62636465666768697071727374757677787980818283848586878889909192"
        "93949596979899";
    const int n = decimalDigits(v);
    char *end = p + n;
    char *q = end;
    while (v >= 100) {
        const unsigned pair = static_cast<unsigned>(v % 100) * 2;
        v /= 100;
        q -= 2;
        std::memcpy(q, kPairs + pair, 2);
    }
    if (v >= 10) {
        q -= 2;
        std::memcpy(q, kPairs + v * 2, 2);
    } else {
        *--q = static_cast<char>('0' + v);
    }
    return end;
}

/// Shortest text that reads back as the same float (std::to_chars without a format: libstdc++'s
/// Ryu, about 20 ns a number here; a hand-written fast path measured slower).
inline char *writeFloat(char *p, float v) {
    return std::to_chars(p, p + kMaxFloatChars, v).ptr;
}

/// Shortest text that reads back as the same double.
inline char *writeDouble(char *p, double v) {
    return std::to_chars(p, p + kMaxDoubleChars, v).ptr;
}

/// Reserves capacity for a large output buffer and, on Linux, asks for transparent huge pages
/// before the memory is first touched: page faults otherwise dominate writing tens of megabytes.
void reserveLargeBuffer(std::string &buffer, std::size_t capacity);

} // namespace fourveo::detail
