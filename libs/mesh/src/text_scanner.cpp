#include <fourveo/mesh/text_scanner.h>

#include <fourveo/mesh/file_io.h>
#include <fourveo/mesh/message_text.h>

#include <algorithm>
#include <cerrno>

#include <charconv>
#include <cmath>
#include <cstring>

namespace fourveo {

NumberStatus parseDouble(std::string_view token, double &value) {
    const char *first = token.data();
    const char *last = first + token.size();
    // std::from_chars takes no '+', but writers of all these formats print one; a second sign
    // after it is no number in any of them.
    if (first != last && *first == '+') {
        ++first;
        if (first != last && (*first == '+' || *first == '-'))
            return NumberStatus::NotANumber;
    }
    if (first == last)
        return NumberStatus::NotANumber;
    const auto [ptr, ec] = std::from_chars(first, last, value);
    if (ec == std::errc::result_out_of_range)
        return NumberStatus::OutOfRange;
    if (ec != std::errc() || ptr != last)
        return NumberStatus::NotANumber;
    if (!std::isfinite(value))
        return NumberStatus::NotFinite;
    return NumberStatus::Ok;
}

namespace {

// The base as a template argument: std::from_chars is several times faster on a base it can see
// at compile time, and indices are most of what a large mesh file holds.
template <int Base, typename Integer>
NumberStatus parseInteger(std::string_view token, Integer &value) {
    const char *last = token.data() + token.size();
    const auto [ptr, ec] = std::from_chars(token.data(), last, value, Base);
    if (ec == std::errc::result_out_of_range)
        return NumberStatus::OutOfRange;
    if (ec != std::errc() || ptr != last)
        return NumberStatus::NotANumber;
    return NumberStatus::Ok;
}

} // namespace

NumberStatus detail::parseUInt64Slow(std::string_view token, std::uint64_t &value, int base) {
    return base == 16 ? parseInteger<16>(token, value) : parseInteger<10>(token, value);
}

NumberStatus detail::parseInt64Slow(std::string_view token, std::int64_t &value) {
    return parseInteger<10>(token, value);
}

std::string numberProblem(NumberStatus status, std::string_view what, std::string_view token) {
    // `what` comes in the reader's words (already translated); the sentence is the engine's.
    const bool named = !what.empty();
    const char *pattern = nullptr;
    switch (status) {
    case NumberStatus::Ok:
        return {};
    case NumberStatus::NotANumber:
        pattern = named ? QT_TRANSLATE_NOOP("fourveo::mesh", "%1 '%2' is not a number")
                        : QT_TRANSLATE_NOOP("fourveo::mesh", "'%2' is not a number");
        break;
    case NumberStatus::OutOfRange:
        pattern = named ? QT_TRANSLATE_NOOP("fourveo::mesh", "%1 '%2' is out of range")
                        : QT_TRANSLATE_NOOP("fourveo::mesh", "'%2' is out of range");
        break;
    case NumberStatus::NotFinite:
        pattern = named ? QT_TRANSLATE_NOOP("fourveo::mesh",
                                            "%1 '%2' is not finite (NaN and infinity are invalid)")
                        : QT_TRANSLATE_NOOP("fourveo::mesh",
                                            "'%2' is not finite (NaN and infinity are invalid)");
        break;
    }
    return pattern ? meshText(pattern, {what, token}) : std::string();
}

namespace {

constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";
constexpr std::size_t kPiece = std::size_t(1) << 20;

// countLineKeywords over a text given in pieces.
class KeywordCounter {
public:
    explicit KeywordCounter(std::initializer_list<std::string_view> keywords)
        : m_keywords(keywords)
        , m_counts(keywords.size(), 0) {}

    /// The longest word kept for the next piece when a piece ends inside it: a longer one is no
    /// keyword of any format.
    static constexpr std::size_t kMaxCarry = 64;

    /// Counts the lines that start in `text`; `final`: nothing follows it. Returns how many bytes
    /// at its end are a line's first word that the text cuts off: the caller gives them again in
    /// front of the next piece.
    std::size_t feed(std::string_view text, bool final) {
        const std::size_t n = text.size();
        std::size_t i = 0;
        while (i < n) {
            if (m_atLineStart) {
                std::size_t first = i;
                while (first < n && (text[first] == ' ' || text[first] == '\t'))
                    ++first;
                if (first == n && !final)
                    return 0; // still before the keyword, however long the blanks
                std::size_t last = first;
                while (last < n && !endsKeyword(text[last]))
                    ++last;
                if (last == n && !final && last - first <= kMaxCarry)
                    return n - first;
                classify(text.substr(first, last - first));
                m_atLineStart = false;
                i = last;
            }
            const void *newline = std::memchr(text.data() + i, '\n', n - i);
            if (!newline)
                return 0;
            i = static_cast<std::size_t>(static_cast<const char *>(newline) - text.data()) + 1;
            m_atLineStart = true;
        }
        return 0;
    }
    std::vector<std::size_t> counts() && { return std::move(m_counts); }

private:
    static bool endsKeyword(char c) {
        return c == ' ' || static_cast<unsigned char>(c - '\t') <= '\r' - '\t';
    }
    void classify(std::string_view word) {
        std::size_t k = 0;
        for (const std::string_view keyword : m_keywords) {
            if (keyword.size() == word.size()) {
                bool same = true;
                for (std::size_t c = 0; c < word.size() && same; ++c)
                    same = (word[c] | 0x20) == keyword[c];
                if (same) {
                    ++m_counts[k];
                    return;
                }
            }
            ++k;
        }
    }

    std::initializer_list<std::string_view> m_keywords;
    std::vector<std::size_t> m_counts;
    bool m_atLineStart = true;
};

} // namespace

std::vector<std::size_t> countLineKeywords(InputFile &file,
                                           std::initializer_list<std::string_view> keywords) {
    KeywordCounter counter(keywords);
    std::unique_ptr<char[]> buffer(new char[KeywordCounter::kMaxCarry + kPiece]);
    std::size_t carried = 0;
    std::uint64_t offset = 0;
    for (;;) {
        const std::ptrdiff_t n = file.readAt(buffer.get() + carried, kPiece, offset);
        if (n <= 0) {
            counter.feed(std::string_view(buffer.get(), carried), true);
            break;
        }
        offset += static_cast<std::uint64_t>(n);
        std::string_view piece(buffer.get(), carried + static_cast<std::size_t>(n));
        const void *nul = std::memchr(buffer.get() + carried, '\0', static_cast<std::size_t>(n));
        if (nul)
            piece = piece.substr(
                0, static_cast<std::size_t>(static_cast<const char *>(nul) - buffer.get()));
        const std::size_t kept = counter.feed(piece, nul != nullptr);
        if (nul)
            break;
        std::memmove(buffer.get(), piece.data() + piece.size() - kept, kept);
        carried = kept;
    }
    return std::move(counter).counts();
}

std::vector<std::size_t> countLineKeywords(std::string_view text,
                                           std::initializer_list<std::string_view> keywords) {
    KeywordCounter counter(keywords);
    const void *nul = text.empty() ? nullptr : std::memchr(text.data(), '\0', text.size());
    if (nul)
        text =
            text.substr(0, static_cast<std::size_t>(static_cast<const char *>(nul) - text.data()));
    counter.feed(text, true);
    return std::move(counter).counts();
}

TextScanner::TextScanner(std::string_view text, std::string sourceName,
                         std::string_view commentPrefix)
    : m_text(text)
    , m_atEnd(true)
    , m_sourceName(std::move(sourceName))
    , m_commentPrefix(commentPrefix) {
    // Windows editors start UTF-8 with a byte-order mark; it belongs to no line.
    if (m_text.substr(0, 3) == kByteOrderMark)
        m_text.remove_prefix(3);
    m_textSize = m_text.size();
    m_nul = m_text.empty()
                ? nullptr
                : static_cast<const char *>(std::memchr(m_text.data(), '\0', m_text.size()));
}

TextScanner::TextScanner(InputFile &file, std::string sourceName, std::string_view commentPrefix)
    : m_textSize(static_cast<std::size_t>(file.size()))
    , m_file(&file)
    , m_sourceName(std::move(sourceName))
    , m_commentPrefix(commentPrefix) {}

TextScanner::~TextScanner() = default;

void TextScanner::failNul() {
    fail(meshText(
        QT_TRANSLATE_NOOP("fourveo::mesh", "the file contains a NUL byte (not a text file?)")));
}

void TextScanner::refill() {
    const bool first = m_buffer == nullptr;
    const std::size_t kept = m_text.size() - m_offset;
    if (kept == m_capacity) {
        // The line does not fit: a buffer twice as large (a file holds few such lines).
        const std::size_t capacity = std::max(kPiece, 2 * m_capacity);
        std::unique_ptr<char[]> larger(new char[capacity]);
        if (kept > 0)
            std::memcpy(larger.get(), m_text.data() + m_offset, kept);
        m_buffer = std::move(larger);
        m_capacity = capacity;
    } else if (kept > 0) {
        std::memmove(m_buffer.get(), m_text.data() + m_offset, kept);
    }
    char *buffer = m_buffer.get();
    m_offset = 0;
    std::size_t filled = kept;
    while (filled < m_capacity) {
        const std::ptrdiff_t n = m_file->read(buffer + filled, m_capacity - filled);
        if (n < 0)
            fail(m_file->readError(errno));
        if (n == 0) {
            m_atEnd = true;
            break;
        }
        filled += static_cast<std::size_t>(n);
    }
    // Only the part before the first NUL is ever read, so the NUL is looked for once.
    m_nul = static_cast<const char *>(std::memchr(buffer, '\0', filled));
    m_text = std::string_view(buffer, filled);
    if (first && m_text.substr(0, 3) == kByteOrderMark)
        m_offset = 3;
}

bool TextScanner::nextLine() {
    const void *newline = nullptr;
    for (;;) {
        const std::size_t remaining = m_text.size() - m_offset;
        // Before the first piece is read the text has no storage (memchr must not see null).
        newline = remaining ? std::memchr(m_text.data() + m_offset, '\n', remaining) : nullptr;
        if (newline || m_atEnd)
            break;
        // The line goes on past what is read: unless it holds a NUL already, read on.
        if (m_nul && m_nul >= m_text.data() + m_offset) {
            ++m_lineNumber;
            failNul();
        }
        refill();
    }
    if (m_offset >= m_text.size()) {
        m_cursor = m_contentEnd; // the last line gives no more tokens
        return false;
    }
    ++m_lineNumber;
    const char *base = m_text.data() + m_offset;
    const std::size_t remaining = m_text.size() - m_offset;
    std::size_t length =
        newline ? static_cast<std::size_t>(static_cast<const char *>(newline) - base) : remaining;
    if (m_nul && m_nul < base + length)
        failNul();
    m_offset += newline ? length + 1 : length;
    if (length > 0 && base[length - 1] == '\r')
        --length;
    m_lineBegin = base;
    m_lineEnd = base + length;
    m_contentEnd = m_lineEnd;
    if (m_commentPrefix.size() == 1) {
        if (const void *comment = std::memchr(base, m_commentPrefix[0], length))
            m_contentEnd = static_cast<const char *>(comment);
    } else if (!m_commentPrefix.empty()) {
        const std::size_t comment = std::string_view(base, length).find(m_commentPrefix);
        if (comment != std::string_view::npos)
            m_contentEnd = base + comment;
    }
    m_cursor = m_lineBegin;
    return true;
}

bool TextScanner::nextContentLine() {
    while (nextLine()) {
        while (m_cursor < m_contentEnd && isSpace(*m_cursor))
            ++m_cursor;
        if (m_cursor < m_contentEnd)
            return true;
    }
    return false;
}

std::size_t TextScanner::countRemainingTokens() const {
    std::size_t count = 0;
    const char *p = m_cursor;
    while (p < m_contentEnd) {
        while (p < m_contentEnd && isSpace(*p))
            ++p;
        if (p == m_contentEnd)
            break;
        ++count;
        while (p < m_contentEnd && !isSpace(*p))
            ++p;
    }
    return count;
}

void TextScanner::remainingTokens(std::vector<std::string_view> &out) {
    out.clear();
    std::string_view token;
    while (nextToken(token))
        out.push_back(token);
}

std::string_view TextScanner::restOfLine() {
    const char *first = m_cursor;
    const char *last = m_contentEnd;
    while (first < last && isSpace(*first))
        ++first;
    while (last > first && isSpace(last[-1]))
        --last;
    m_cursor = m_contentEnd;
    return std::string_view(first, static_cast<std::size_t>(last - first));
}

void TextScanner::fail(std::string what) {
    throw TextError{std::move(what)};
}

std::string TextScanner::located(std::string_view what) const {
    std::string message = m_sourceName;
    message += ':';
    message += std::to_string(lineNumber());
    message += ": ";
    message += what;
    return message;
}

void TextScanner::setError(std::string *error, std::string_view what) const {
    if (error)
        *error = located(what);
}

void TextScanner::setOutOfMemory(std::string *error) const {
    setError(error, meshText(QT_TRANSLATE_NOOP("fourveo::mesh", "out of memory")));
}

} // namespace fourveo
