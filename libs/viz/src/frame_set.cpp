#include <fourveo/viz/frame_set.h>

#include <charconv>
#include <cstdlib>
#include <unordered_set>

namespace fourveo::viz {

namespace {

// One comma-separated entry, read left to right. Every failure names the entry.
class EntryParser {
public:
    EntryParser(std::string_view entry, long long maxFrames)
        : m_entry(entry)
        , m_maxFrames(maxFrames) {}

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
            return expand(start, end, end >= start ? 1 : -1, frames, error);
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
                                   " range (" + std::to_string(start) + " to " +
                                   std::to_string(end) + ")");
        if (kind == 'x')
            return expand(start, end, step, frames, error);
        if (kind == 'y')
            return inverted(start, end, step, frames, error);
        return staggered(start, end, step, frames, error);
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

bool parseFrameSet(std::string_view spec, std::vector<int> &frames, std::string *error,
                   long long maxFrames) {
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
        if (!EntryParser(entry, maxFrames).parse(all, error))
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
    std::vector<int> result;
    result.reserve(all.size());
    std::unordered_set<long long> seen;
    seen.reserve(all.size());
    for (const long long f : all) {
        if (seen.insert(f).second)
            result.push_back(static_cast<int>(f));
    }
    frames = std::move(result);
    return true;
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
