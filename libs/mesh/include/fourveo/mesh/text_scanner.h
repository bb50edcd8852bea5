#pragma once
// The one line and token scanner of the text readers (4DO, 4OFF, tesserxel's 4D OBJ, the OBJ
// check), so that all of them skip a UTF-8 byte-order mark, take CRLF line ends, split tokens on
// the same white space, spell numbers the same way and say where a file is wrong in the same
// words: "file:line: what is wrong". A NUL byte is refused at its line, before anything after it
// is read: no text format holds one, and a huge binary file must not be read to its end.
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <new>
#include <string>
#include <string_view>
#include <vector>

namespace fourveo {

class InputFile;

/// What a reader throws from inside TextScanner::run: the text after "file:line: ". The scanner
/// adds the location, so helpers that see only tokens can throw it too.
struct TextError {
    std::string what;
};

enum class NumberStatus { Ok, NotANumber, OutOfRange, NotFinite };

/// The whole token as a finite double, in any C-locale spelling std::from_chars reads (1, -2.5,
/// .5, 1e-3, 2.5E+2) and with an optional leading '+'. No white space, no "+-1", no hexadecimal;
/// "nan" and "inf" are NotFinite. Independent of the locale.
NumberStatus parseDouble(std::string_view token, double &value);
namespace detail {
NumberStatus parseUInt64Slow(std::string_view token, std::uint64_t &value, int base);
NumberStatus parseInt64Slow(std::string_view token, std::int64_t &value);

/// Up to 18 decimal digits, which cannot overflow: the indices that fill a mesh file, read
/// inline (a call to std::from_chars costs as much as the digits).
inline bool shortDecimal(std::string_view digits, std::uint64_t &value) {
    if (digits.empty() || digits.size() > 18)
        return false;
    std::uint64_t v = 0;
    for (const char c : digits) {
        const unsigned d = static_cast<unsigned>(static_cast<unsigned char>(c)) - '0';
        if (d > 9)
            return false;
        v = v * 10 + d;
    }
    value = v;
    return true;
}
} // namespace detail

/// The whole token as digits in `base`, 10 or 16 (no sign, no "0x"); OutOfRange past 2^64 − 1.
inline NumberStatus parseUInt64(std::string_view token, std::uint64_t &value, int base = 10) {
    if (base == 10 && detail::shortDecimal(token, value))
        return NumberStatus::Ok;
    return detail::parseUInt64Slow(token, value, base);
}
/// The whole token as a decimal integer with an optional '-' (no '+').
inline NumberStatus parseInt64(std::string_view token, std::int64_t &value) {
    const bool negative = !token.empty() && token[0] == '-';
    std::uint64_t magnitude = 0;
    if (detail::shortDecimal(negative ? token.substr(1) : token, magnitude)) {
        value =
            negative ? -static_cast<std::int64_t>(magnitude) : static_cast<std::int64_t>(magnitude);
        return NumberStatus::Ok;
    }
    return detail::parseInt64Slow(token, value);
}
/// "<what> '<token>' is not a number" (is out of range, is not finite (NaN and infinity are
/// invalid)): the readers' words for a rejected double, through meshText() (message_text.h), so
/// in the user's language when a translator is installed; `what` is given already translated.
std::string numberProblem(NumberStatus status, std::string_view what, std::string_view token);

/// How many lines start with each of `keywords` (blanks before it; a blank or the line's end
/// after it; letters in any case), in their order: the first pass over a large file, so that a
/// reader can reserve its arrays once at their final size (reserve.h). Only a hint: it stops at a
/// NUL byte or a read error with what it has counted, and reads the file with
/// InputFile::readAt, leaving its reading position where it was.
/// The size of text from which the readers make that first pass: below it, growing the arrays
/// costs less than reading the file twice.
inline constexpr std::uint64_t kCountLinesFrom = std::uint64_t(1) << 20;
std::vector<std::size_t> countLineKeywords(InputFile &file,
                                           std::initializer_list<std::string_view> keywords);
std::vector<std::size_t> countLineKeywords(std::string_view text,
                                           std::initializer_list<std::string_view> keywords);

class TextScanner {
public:
    /// `commentPrefix` starts a comment anywhere on a line, up to its end; empty: no comments.
    /// `text` must outlive the scanner; a UTF-8 byte-order mark at its start is skipped.
    explicit TextScanner(std::string_view text, std::string sourceName,
                         std::string_view commentPrefix = "#");
    /// Reads `file` (which must outlive the scanner) in pieces as the lines are asked for, so the
    /// memory is one piece and the longest line, never the whole file. The views that line(),
    /// nextToken() and the others give stay valid until the next nextLine().
    TextScanner(InputFile &file, std::string sourceName, std::string_view commentPrefix = "#");
    ~TextScanner();

    /// Moves to the next line, blank or not; false at the end of the text. A final line break
    /// does not start another line.
    bool nextLine();
    /// Moves to the next line that has a token.
    bool nextContentLine();

    /// The current line without its line break ("\n" or "\r\n") and comment.
    std::string_view line() const { return std::string_view(m_lineBegin, lineLength()); }
    /// The current line without its line break, comment included.
    std::string_view wholeLine() const {
        return std::string_view(m_lineBegin, static_cast<std::size_t>(m_lineEnd - m_lineBegin));
    }
    /// 1-based; at the end of the text the last line, and 1 for an empty text, so that a message
    /// about the whole file still names a line.
    std::size_t lineNumber() const { return m_lineNumber > 0 ? m_lineNumber : 1; }
    /// 1-based byte column of a token of the current line.
    std::size_t column(std::string_view token) const {
        return static_cast<std::size_t>(token.data() - m_lineBegin) + 1;
    }
    /// The size of the text (of the file when it is read in pieces; to check counts in headers
    /// and cap reservations by what can fit).
    std::size_t textSize() const { return m_textSize; }

    /// The next token of the current line, split on spaces, tabs, \r, \v and \f.
    bool nextToken(std::string_view &token) {
        while (m_cursor < m_contentEnd && isSpace(*m_cursor))
            ++m_cursor;
        if (m_cursor == m_contentEnd)
            return false;
        const char *start = m_cursor;
        while (m_cursor < m_contentEnd && !isSpace(*m_cursor))
            ++m_cursor;
        token = std::string_view(start, static_cast<std::size_t>(m_cursor - start));
        return true;
    }
    /// How many tokens nextToken() has still to give on this line.
    std::size_t countRemainingTokens() const;
    /// The tokens left on this line, into `out` (cleared first).
    void remainingTokens(std::vector<std::string_view> &out);
    /// The rest of the line without surrounding white space, and the line is then used up (a
    /// name that may contain spaces).
    std::string_view restOfLine();

    /// Throws TextError{what}, which run() reports at the current line.
    [[noreturn]] static void fail(std::string what);
    /// parseDouble, or fail() with numberProblem(status, what, token).
    double number(std::string_view token, std::string_view what) const {
        double value = 0.0;
        const NumberStatus status = parseDouble(token, value);
        if (status != NumberStatus::Ok)
            fail(numberProblem(status, what, token));
        return value;
    }
    /// "<sourceName>:<lineNumber()>: <what>".
    std::string located(std::string_view what) const;

    /// Calls `parse`, which reads through this scanner. Returns true when it returns; when it
    /// throws TextError or std::bad_alloc, false and error (may be null) says where, as
    /// located(). Nothing else is caught, and nothing is thrown out of here.
    template <typename Parse>
    bool run(Parse &&parse, std::string *error) const {
        try {
            parse();
            return true;
        } catch (const TextError &e) {
            setError(error, e.what);
        } catch (const std::bad_alloc &) {
            setOutOfMemory(error);
        }
        return false;
    }

private:
    // \t \n \v \f \r are 9 to 13, and no line holds a \n: two comparisons for the hot loop.
    static bool isSpace(char c) {
        return c == ' ' || static_cast<unsigned char>(c - '\t') <= '\r' - '\t';
    }
    std::size_t lineLength() const { return static_cast<std::size_t>(m_contentEnd - m_lineBegin); }
    void setError(std::string *error, std::string_view what) const;
    void setOutOfMemory(std::string *error) const;
    /// Keeps the unread rest of the window and reads the next piece of the file after it (a
    /// larger buffer when one line fills the whole).
    void refill();
    [[noreturn]] static void failNul();

    std::string_view m_text; ///< all of it, or the window of the file read so far
    std::size_t m_textSize = 0;
    const char *m_nul = nullptr; ///< the first NUL byte of the window, if any
    InputFile *m_file = nullptr;
    std::unique_ptr<char[]> m_buffer;
    std::size_t m_capacity = 0;
    bool m_atEnd = false; ///< the file has been read to its end (always so for a text in memory)
    std::string m_sourceName;
    std::string m_commentPrefix;
    std::size_t m_offset = 0; ///< where the next line starts
    std::size_t m_lineNumber = 0;
    const char *m_lineBegin = nullptr;
    const char *m_lineEnd = nullptr;    ///< before the line break
    const char *m_contentEnd = nullptr; ///< before the comment
    const char *m_cursor = nullptr;
};

} // namespace fourveo
