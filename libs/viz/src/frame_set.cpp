#include <fourveo/viz/frame_set.h>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <unordered_set>

namespace fourveo::viz {

namespace {

// One comma-separated entry, read left to right. Every failure names the entry.
class EntryParser {
public:
    /// `scale` 1: whole frames (OpenCue's grammar); 1000: frames in thousandths, so a number
    /// may have up to three decimals (parseFrameSamples).
    EntryParser(std::string_view entry, long long maxFrames, long long scale = 1)
        : m_entry(entry)
        , m_maxFrames(maxFrames)
        , m_scale(scale) {}

    bool parse(std::vector<long long> &frames, std::string *error) {
        long long start = 0;
        if (!number(start, "a frame number", error))
            return false;
        if (atEnd()) {
            frames.push_back(start);
            return true;
        }
        if (!rangeSeparator())
            return fail(error, "expected '-' or '..' and an end frame after " +
                                   std::string(m_entry.substr(0, m_pos)));
        long long end = 0;
        if (!number(end, "an end frame", error))
            return false;
        if (atEnd())
            return expand(start, end, end >= start ? m_scale : -m_scale, frames, error);
        const char kind = m_entry[m_pos++];
        if (kind != 'x' && kind != 'y' && kind != ':')
            return fail(error,
                        std::string("unexpected '") + kind + "' (a step is written x3, y3 or :3)");
        long long step = 0;
        if (!number(step, std::string("a step after '") + kind + "'", error))
            return false;
        if (!atEnd())
            return fail(error,
                        "unexpected '" + std::string(m_entry.substr(m_pos)) + "' after the step");
        if (step == 0)
            return fail(error, "the step must not be 0");
        if (start != end && (step > 0) != (end > start))
            return fail(error, std::string(step > 0 ? "a positive" : "a negative") +
                                   " step needs a " + (step > 0 ? "rising" : "falling") +
                                   " range (" + text(start) + " to " + text(end) + ")");
        if (kind == 'x')
            return expand(start, end, step, frames, error);
        // y and : are defined on whole frames: worked out in frames, then scaled back.
        if (start % m_scale != 0 || end % m_scale != 0 || step % m_scale != 0)
            return fail(error, std::string("a ") + kind +
                                   " step and its range take whole frames (sub-frames go with x)");
        std::vector<long long> whole;
        const bool ok =
            kind == 'y' ? inverted(start / m_scale, end / m_scale, step / m_scale, whole, error)
                        : staggered(start / m_scale, end / m_scale, step / m_scale, whole, error);
        for (const long long f : whole)
            frames.push_back(f * m_scale);
        return ok;
    }

private:
    bool atEnd() const { return m_pos == m_entry.size(); }

    bool rangeSeparator() {
        if (m_entry.substr(m_pos, 2) == "..") {
            m_pos += 2;
            return true;
        }
        if (m_entry[m_pos] == '-') {
            ++m_pos;
            return true;
        }
        return false;
    }

    /// A frame as the message shows it: 12, or 12.25 in thousandths.
    std::string text(long long value) const {
        return m_scale == 1 ? std::to_string(value) : frameText(double(value) / double(m_scale));
    }

    bool number(long long &out, const std::string &what, std::string *error) {
        const char *begin = m_entry.data() + m_pos;
        const char *end = m_entry.data() + m_entry.size();
        // from_chars takes a leading '-' but no '+'; a '+' is no frame syntax either.
        const auto [ptr, ec] = std::from_chars(begin, end, out);
        if (ec == std::errc::result_out_of_range || (ec == std::errc() && std::llabs(out) > kLimit))
            return fail(error, "the number " + std::string(begin, ptr) + " is too large");
        if (ec != std::errc() || ptr == begin) {
            if (begin == end)
                return fail(error, "expected " + what + " at the end");
            return fail(error, "expected " + what + " at '" + std::string(begin, end) + "'");
        }
        m_pos += static_cast<std::size_t>(ptr - begin);
        if (m_scale == 1)
            return true;
        // Thousandths: the whole part scaled, then up to three decimals. "-0.5" is negative
        // though its whole part is 0, so the sign is taken from the text.
        const bool negative = *begin == '-';
        long long fraction = 0, digits = 0;
        // A '.' followed by a digit starts decimals; ".." is the range separator (1..5).
        if (m_pos + 1 < m_entry.size() && m_entry[m_pos] == '.' && m_entry[m_pos + 1] >= '0' &&
            m_entry[m_pos + 1] <= '9') {
            ++m_pos;
            while (m_pos < m_entry.size() && m_entry[m_pos] >= '0' && m_entry[m_pos] <= '9') {
                if (++digits > 3)
                    return fail(error, "sub-frames go down to thousandths (three decimals), "
                                       "not '" +
                                           std::string(begin, m_entry.data() + m_pos + 1) + "'");
                fraction = fraction * 10 + (m_entry[m_pos++] - '0');
            }
            for (long long d = digits; d < 3; ++d)
                fraction *= 10;
        }
        out = out * m_scale + (negative ? -fraction : fraction);
        return true;
    }

    bool checkSize(long long count, std::string *error) {
        if (count > m_maxFrames)
            return fail(error, "more than " + std::to_string(m_maxFrames) + " frames");
        return true;
    }

    // start, start + step, ... up to end (the step's sign matches the direction).
    bool expand(long long start, long long end, long long step, std::vector<long long> &frames,
                std::string *error) {
        if (!checkSize(std::llabs(end - start) / std::llabs(step) + 1, error))
            return false;
        for (long long f = start; step > 0 ? f <= end : f >= end; f += step)
            frames.push_back(f);
        return true;
    }

    bool onStep(long long frame, long long start, long long step) const {
        return (frame - start) % step == 0;
    }

    bool inverted(long long start, long long end, long long step, std::vector<long long> &frames,
                  std::string *error) {
        const long long unit = step > 0 ? 1 : -1;
        if (!checkSize(std::llabs(end - start) + 1, error))
            return false;
        const std::size_t before = frames.size();
        for (long long f = start; unit > 0 ? f <= end : f >= end; f += unit) {
            if (!onStep(f, start, step))
                frames.push_back(f);
        }
        if (frames.size() == before)
            return fail(error, "selects no frames (y" + std::to_string(step) +
                                   " drops every frame x" + std::to_string(step) + " keeps)");
        return true;
    }

    // The frames of step, then of step/2, step/4, ... down to 1, each frame once.
    bool staggered(long long start, long long end, long long step, std::vector<long long> &frames,
                   std::string *error) {
        if (!checkSize(std::llabs(end - start) + 1, error))
            return false;
        const long long count = std::llabs(end - start) + 1;
        std::vector<bool> taken(static_cast<std::size_t>(count), false);
        const long long unit = step > 0 ? 1 : -1;
        for (long long s = step; s != 0; s /= 2) {
            for (long long f = start; unit > 0 ? f <= end : f >= end; f += s) {
                const auto index = static_cast<std::size_t>(std::llabs(f - start));
                if (!taken[index]) {
                    taken[index] = true;
                    frames.push_back(f);
                }
            }
        }
        return true;
    }

    bool fail(std::string *error, const std::string &what) const {
        if (error)
            *error = "'" + std::string(m_entry) + "': " + what;
        return false;
    }

    // Frames stay well inside int, so sums and differences never overflow.
    static constexpr long long kLimit = 1'000'000'000;
    std::string_view m_entry;
    long long m_maxFrames;
    long long m_scale = 1;
    std::size_t m_pos = 0;
};

std::string_view trimmed(std::string_view text) {
    const auto first = text.find_first_not_of(" \t");
    if (first == std::string_view::npos)
        return {};
    const auto last = text.find_last_not_of(" \t");
    return text.substr(first, last - first + 1);
}

} // namespace

namespace {

// Both grammars: every entry parsed in units of 1/scale frame, then each frame kept once.
bool parseScaled(std::string_view spec, long long scale, long long maxFrames,
                 std::vector<long long> &out, std::string *error) {
    if (trimmed(spec).empty()) {
        if (error)
            *error = "the frame set is empty";
        return false;
    }
    std::vector<long long> all;
    std::size_t start = 0;
    int index = 1;
    while (true) {
        const auto comma = spec.find(',', start);
        const std::string_view entry = trimmed(spec.substr(
            start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
        if (entry.empty()) {
            if (error)
                *error =
                    "'" + std::string(spec) + "': entry " + std::to_string(index) + " is empty";
            return false;
        }
        if (!EntryParser(entry, maxFrames, scale).parse(all, error))
            return false;
        if (static_cast<long long>(all.size()) > maxFrames) {
            if (error)
                *error = "'" + std::string(spec) + "': more than " + std::to_string(maxFrames) +
                         " frames";
            return false;
        }
        if (comma == std::string_view::npos)
            break;
        start = comma + 1;
        ++index;
    }
    out.clear();
    out.reserve(all.size());
    std::unordered_set<long long> seen;
    seen.reserve(all.size());
    for (const long long f : all) {
        if (seen.insert(f).second)
            out.push_back(f);
    }
    return true;
}

} // namespace

bool parseFrameSet(std::string_view spec, std::vector<int> &frames, std::string *error,
                   long long maxFrames) {
    std::vector<long long> all;
    if (!parseScaled(spec, 1, maxFrames, all, error))
        return false;
    frames.assign(all.begin(), all.end());
    return true;
}

bool parseFrameSamples(std::string_view spec, std::vector<double> &frames, std::string *error,
                       long long maxFrames) {
    std::vector<long long> all;
    if (!parseScaled(spec, 1000, maxFrames, all, error))
        return false;
    frames.clear();
    frames.reserve(all.size());
    for (const long long milli : all)
        frames.push_back(static_cast<double>(milli) / 1000.0);
    return true;
}

std::string frameText(double frame) {
    if (frame == std::floor(frame) && std::abs(frame) < 1e15)
        return std::to_string(static_cast<long long>(frame));
    char buffer[32];
    return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, frame).ptr);
}

std::vector<int> frameRange(int start, int end, int step) {
    std::vector<int> frames;
    if (step <= 0 || start > end)
        return frames;
    frames.reserve(static_cast<std::size_t>((static_cast<long long>(end) - start) / step + 1));
    for (long long f = start; f <= end; f += step)
        frames.push_back(static_cast<int>(f));
    return frames;
}

} // namespace fourveo::viz
