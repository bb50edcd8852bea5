// lineOfPointer: a small walk over JSON text that QJsonDocument has already accepted. It follows
// the pointer's tokens through objects and arrays and skips everything else; QJsonDocument
// keeps no positions, so this is how a reader's error finds its line.
#include "json_lines.h"

#include <cstdint>
#include <string>
#include <unordered_set>

namespace fourveo::doc::detail {

namespace {

class Walker {
public:
    explicit Walker(std::string_view text)
        : m_text(text) {}

    /// The offset where the value at `pointer` (or its deepest existing ancestor) starts.
    std::size_t find(std::string_view pointer) {
        skipSpace();
        std::size_t found = m_at;
        while (!pointer.empty() && pointer.front() == '/') {
            pointer.remove_prefix(1);
            const std::size_t end = std::min(pointer.find('/'), pointer.size());
            const std::string token = unescapeToken(pointer.substr(0, end));
            pointer.remove_prefix(end);
            if (!enter(token))
                break;
            found = m_at;
        }
        return found;
    }

    /// Walks the value here. At the first object member whose key came before in that object,
    /// sets `pointer` to the member's pointer and returns where its second key starts.
    std::optional<std::size_t> findDuplicateKey(std::string &pointer) {
        skipSpace();
        const char c = peek();
        if (c != '{' && c != '[') {
            skipValue();
            return std::nullopt;
        }
        const char close = c == '{' ? '}' : ']';
        ++m_at;
        skipSpace();
        std::unordered_set<std::string> keys;
        for (std::size_t index = 0; m_at < m_text.size() && peek() != close; ++index) {
            const std::size_t length = pointer.size();
            pointer += '/';
            if (c == '{') {
                const std::size_t keyAt = m_at;
                std::string key = readString();
                pointer += escapeToken(key);
                if (!keys.insert(std::move(key)).second)
                    return keyAt;
                skipSpace();
                ++m_at; // ':'
            } else {
                pointer += std::to_string(index);
            }
            if (const auto found = findDuplicateKey(pointer))
                return found;
            pointer.resize(length);
            skipSpace();
            if (peek() == ',') {
                ++m_at;
                skipSpace();
            }
        }
        ++m_at;
        return std::nullopt;
    }

private:
    /// RFC 6901: '~' is written "~0", '/' "~1".
    static std::string escapeToken(std::string_view key) {
        std::string out;
        for (const char ch : key)
            out += ch == '~'   ? std::string("~0")
                   : ch == '/' ? std::string("~1")
                               : std::string(1, ch);
        return out;
    }

    char peek() const { return m_at < m_text.size() ? m_text[m_at] : '\0'; }

    void skipSpace() {
        while (m_at < m_text.size() &&
               (peek() == ' ' || peek() == '\t' || peek() == '\n' || peek() == '\r'))
            ++m_at;
    }

    /// RFC 6901: "~1" is '/', "~0" is '~'.
    static std::string unescapeToken(std::string_view token) {
        std::string out;
        for (std::size_t i = 0; i < token.size(); ++i) {
            if (token[i] == '~' && i + 1 < token.size() &&
                (token[i + 1] == '0' || token[i + 1] == '1')) {
                out += token[i + 1] == '0' ? '~' : '/';
                ++i;
            } else {
                out += token[i];
            }
        }
        return out;
    }

    static void appendUtf8(std::string &out, std::uint32_t c) {
        if (c < 0x80) {
            out += char(c);
        } else if (c < 0x800) {
            out += char(0xC0 | (c >> 6));
            out += char(0x80 | (c & 0x3F));
        } else if (c < 0x10000) {
            out += char(0xE0 | (c >> 12));
            out += char(0x80 | ((c >> 6) & 0x3F));
            out += char(0x80 | (c & 0x3F));
        } else {
            out += char(0xF0 | (c >> 18));
            out += char(0x80 | ((c >> 12) & 0x3F));
            out += char(0x80 | ((c >> 6) & 0x3F));
            out += char(0x80 | (c & 0x3F));
        }
    }

    std::uint32_t hex4() {
        std::uint32_t c = 0;
        for (int k = 0; k < 4 && m_at < m_text.size(); ++k, ++m_at) {
            const char h = peek();
            c = c * 16 + std::uint32_t(h <= '9' ? h - '0' : (h | 0x20) - 'a' + 10);
        }
        return c;
    }

    /// At a '"': the decoded string (UTF-8), the position after its closing quote.
    std::string readString() {
        std::string out;
        ++m_at;
        while (m_at < m_text.size() && peek() != '"') {
            if (peek() != '\\') {
                out += m_text[m_at++];
                continue;
            }
            ++m_at;
            const char e = peek();
            ++m_at;
            switch (e) {
            case 'b':
                out += '\b';
                break;
            case 'f':
                out += '\f';
                break;
            case 'n':
                out += '\n';
                break;
            case 'r':
                out += '\r';
                break;
            case 't':
                out += '\t';
                break;
            case 'u': {
                std::uint32_t c = hex4();
                if (c >= 0xD800 && c < 0xDC00 && peek() == '\\' && m_at + 1 < m_text.size() &&
                    m_text[m_at + 1] == 'u') {
                    m_at += 2;
                    c = 0x10000 + ((c - 0xD800) << 10) + (hex4() - 0xDC00);
                }
                appendUtf8(out, c);
                break;
            }
            default:
                out += e; // " \ /
            }
        }
        ++m_at;
        return out;
    }

    /// At a '"': past its closing quote, decoding nothing (a value may be a whole embedded mesh).
    void skipString() {
        for (++m_at; m_at < m_text.size() && peek() != '"'; ++m_at)
            if (peek() == '\\')
                ++m_at;
        ++m_at;
    }

    void skipValue() {
        skipSpace();
        const char c = peek();
        if (c == '"') {
            skipString();
        } else if (c == '{' || c == '[') {
            const char close = c == '{' ? '}' : ']';
            ++m_at;
            skipSpace();
            if (peek() == close) {
                ++m_at;
                return;
            }
            for (;;) {
                if (c == '{') {
                    skipSpace();
                    skipString();
                    skipSpace();
                    ++m_at; // ':'
                }
                skipValue();
                skipSpace();
                if (peek() != ',')
                    break;
                ++m_at;
            }
            ++m_at; // the closing bracket
        } else {
            while (m_at < m_text.size() && peek() != ',' && peek() != '}' && peek() != ']' &&
                   peek() != ' ' && peek() != '\t' && peek() != '\n' && peek() != '\r')
                ++m_at;
        }
    }

    /// From the start of a container to the start of its member `token`; false (and the position
    /// where it was) when there is none.
    bool enter(const std::string &token) {
        const std::size_t start = m_at;
        const char c = peek();
        if (c != '{' && c != '[')
            return false;
        ++m_at;
        skipSpace();
        std::size_t index = 0;
        std::size_t wanted = 0;
        if (c == '[') {
            if (token.empty() || token.find_first_not_of("0123456789") != std::string::npos)
                return (m_at = start, false);
            wanted = std::stoul(token);
        }
        std::size_t match = std::string::npos; // the last member of that name, as QJsonObject keeps
        while (peek() != (c == '{' ? '}' : ']') && m_at < m_text.size()) {
            if (c == '{') {
                const std::string key = readString();
                skipSpace();
                ++m_at; // ':'
                skipSpace();
                if (key == token)
                    match = m_at;
            } else if (index == wanted) {
                return true;
            }
            skipValue();
            skipSpace();
            ++index;
            if (peek() == ',') {
                ++m_at;
                skipSpace();
            }
        }
        m_at = match == std::string::npos ? start : match;
        return match != std::string::npos;
    }

    std::string_view m_text;
    std::size_t m_at = 0;
};

} // namespace

int lineOfOffset(std::string_view text, std::size_t offset) {
    int line = 1;
    for (std::size_t i = 0; i < offset && i < text.size(); ++i)
        if (text[i] == '\n')
            ++line;
    return line;
}

int lineOfPointer(std::string_view text, std::string_view pointer) {
    return lineOfOffset(text, Walker(text).find(pointer));
}

std::optional<DuplicateKey> firstDuplicateKey(std::string_view text) {
    std::string pointer;
    const auto at = Walker(text).findDuplicateKey(pointer);
    if (!at)
        return std::nullopt;
    return DuplicateKey{pointer, lineOfOffset(text, *at)};
}

} // namespace fourveo::doc::detail
