#include "json_writer.h"

#include <charconv>
#include <cmath>

namespace fourveo::doc::detail {

void JsonWriter::newline() {
    m_out += '\n';
    m_out.append(2 * m_levels.size(), ' ');
}

void JsonWriter::beforeValue() {
    if (m_afterKey) {
        m_afterKey = false;
        return;
    }
    if (m_levels.empty())
        return;
    Level &level = m_levels.back();
    if (level.count++ > 0)
        m_out += level.inlined ? ", " : ",";
    if (!level.inlined)
        newline();
}

void JsonWriter::beginObject(bool inlined) {
    beforeValue();
    const bool parentInlined = !m_levels.empty() && m_levels.back().inlined;
    m_out += '{';
    m_levels.push_back({true, inlined || parentInlined});
}

void JsonWriter::endObject() {
    const Level level = m_levels.back();
    m_levels.pop_back();
    if (level.count > 0 && !level.inlined)
        newline();
    m_out += '}';
}

void JsonWriter::beginArray(bool inlined) {
    beforeValue();
    const bool parentInlined = !m_levels.empty() && m_levels.back().inlined;
    m_out += '[';
    m_levels.push_back({false, inlined || parentInlined});
}

void JsonWriter::endArray() {
    const Level level = m_levels.back();
    m_levels.pop_back();
    if (level.count > 0 && !level.inlined)
        newline();
    m_out += ']';
}

void JsonWriter::key(std::string_view name) {
    Level &level = m_levels.back();
    if (level.count++ > 0)
        m_out += level.inlined ? ", " : ",";
    if (!level.inlined)
        newline();
    writeString(name);
    m_out += ": ";
    m_afterKey = true;
}

void JsonWriter::value(double number) {
    beforeValue();
    // JSON has no NaN or infinity; the document should never hold them (values are checked),
    // and if one gets through, the caller refuses the text (refusedValue()).
    if (!std::isfinite(number) && m_refused.subject.empty())
        m_refused = {m_subject, std::isnan(number) ? "nan" : number > 0 ? "inf" : "-inf"};
    if (!std::isfinite(number) || number == 0.0)
        number = 0.0; // also turns −0 into 0, which is how a reader gives it back
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, number);
    m_out.append(buffer, result.ptr);
}

void JsonWriter::value(std::uint64_t number) {
    beforeValue();
    char buffer[24];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, number);
    m_out.append(buffer, result.ptr);
}

void JsonWriter::value(bool flag) {
    beforeValue();
    m_out += flag ? "true" : "false";
}

void JsonWriter::value(std::string_view text) {
    beforeValue();
    writeString(text);
}

void JsonWriter::null() {
    beforeValue();
    m_out += "null";
}

void JsonWriter::writeString(std::string_view text) {
    static constexpr char kHex[] = "0123456789abcdef";
    m_out += '"';
    for (const char ch : text) {
        const auto c = static_cast<unsigned char>(ch);
        switch (c) {
        case '"':
            m_out += "\\\"";
            break;
        case '\\':
            m_out += "\\\\";
            break;
        case '\n':
            m_out += "\\n";
            break;
        case '\t':
            m_out += "\\t";
            break;
        case '\r':
            m_out += "\\r";
            break;
        default:
            if (c < 0x20) {
                m_out += "\\u00";
                m_out += kHex[c >> 4];
                m_out += kHex[c & 15];
            } else {
                m_out += ch; // UTF-8 passes through
            }
        }
    }
    m_out += '"';
}

std::string JsonWriter::take() {
    m_out += '\n';
    return std::move(m_out);
}

} // namespace fourveo::doc::detail
