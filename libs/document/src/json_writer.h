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

    /// What the values written next belong to ("node 'Cube', channel tx"), for refused().
    void setSubject(std::string subject) { m_subject = std::move(subject); }
    /// A number the text cannot hold: what it belongs to and what it is ("inf").
    struct Refusal {
        std::string subject;
        std::string what;
    };
    /// JSON has no NaN or infinity: value(double) writes 0 in their place and remembers the
    /// first one here, so the caller refuses the whole text. Its subject is empty when every
    /// number was finite.
    const Refusal &refused() const { return m_refused; }
    /// Records a refusal of the caller's own (a mesh that cannot be written), unless one is.
    void refuse(std::string subject, std::string what) {
        if (m_refused.subject.empty())
            m_refused = {std::move(subject), std::move(what)};
    }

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
    std::string m_subject;
    Refusal m_refused;
};

} // namespace fourveo::doc::detail
