#pragma once
// Private: a small streaming JSON writer with a fixed layout, so the same data always gives the
// same bytes: two-space indentation, one member per line, "inline" containers on one line,
// doubles in shortest round-trip form (std::to_chars), −0 written as 0.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace fourveo::doc::detail {

class JsonWriter {
public:
    void beginObject(bool inlined = false);
    void endObject();
    void beginArray(bool inlined = false);
    void endArray();
    void key(std::string_view name);

    void value(double number);
    void value(std::uint64_t number);
    void value(bool flag);
    void value(std::string_view text);
    void value(const char *text) { value(std::string_view(text)); }
    void null();

    /// Finishes with a newline and hands over the text.
    std::string take();

private:
    struct Level {
        bool object;
        bool inlined;
        int count = 0;
    };
    void beforeValue();
    void newline();
    void writeString(std::string_view text);

    std::string m_out;
    std::vector<Level> m_levels;
    bool m_afterKey = false;
};

} // namespace fourveo::doc::detail
