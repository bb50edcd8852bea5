#include <fourveo/viz/sequence_path.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <cstdio>

namespace fourveo::viz {

bool SequencePattern::parse(const std::string &pattern, SequencePattern &out, std::string *error) {
    const auto slash = pattern.rfind('/');
    const std::size_t nameStart = slash == std::string::npos ? 0 : slash + 1;
    const std::string folder = pattern.substr(0, nameStart);
    const std::string name = pattern.substr(nameStart);
    if (name.empty()) {
        if (error)
            *error = "'" + pattern + "' names a folder, not a file";
        return false;
    }
    SequencePattern result;
    result.m_folder = folder;
    const auto first = name.find('#');
    if (first == std::string::npos) {
        result.m_prefix = name;
        out = std::move(result);
        return true;
    }
    const auto afterRun = name.find_first_not_of('#', first);
    const std::size_t runEnd = afterRun == std::string::npos ? name.size() : afterRun;
    if (name.find('#', runEnd) != std::string::npos) {
        if (error)
            *error = "'" + pattern + "' has more than one run of '#' (one run is the frame number)";
        return false;
    }
    result.m_prefix = name.substr(0, first);
    result.m_suffix = name.substr(runEnd);
    result.m_width = static_cast<int>(runEnd - first);
    out = std::move(result);
    return true;
}

std::string SequencePattern::path(double frame, bool decimals) const {
    if (m_width == 0)
        return m_folder + m_prefix;
    // Sub-frames come in thousandths (parseFrameSamples): the whole part padded as a whole
    // frame is (the sign inside the width, as printf's %04d puts it), then the fraction.
    const long long milli = std::llround(frame * 1000.0);
    const long long fraction = std::llabs(milli % 1000);
    const bool negative = milli < 0;
    std::string digits = std::to_string(std::llabs(milli / 1000));
    const std::size_t width = static_cast<std::size_t>(m_width) - (negative ? 1 : 0);
    if (digits.size() < width)
        digits.insert(0, width - digits.size(), '0');
    if (negative)
        digits.insert(0, 1, '-');
    if (fraction != 0 || decimals) {
        const std::string decimals = std::to_string(fraction);
        digits += '.' + std::string(3 - decimals.size(), '0') + decimals;
    }
    return m_folder + m_prefix + digits + m_suffix;
}

std::string SequencePattern::materialLibraryName() const {
    std::string before = m_prefix;
    std::string after = m_suffix;
    if (m_width == 0) {
        // A single file: its own name with the extension replaced.
        const auto dot = before.rfind('.');
        if (dot != std::string::npos && dot > 0)
            before.erase(dot);
    } else {
        while (!before.empty() &&
               (before.back() == '.' || before.back() == '_' || before.back() == '-'))
            before.pop_back();
        const auto dot = after.rfind('.');
        if (dot != std::string::npos)
            after.erase(dot);
        if (before.empty())
            while (!after.empty() &&
                   (after.front() == '.' || after.front() == '_' || after.front() == '-'))
                after.erase(0, 1);
    }
    std::string stem = before + after;
    return (stem.empty() ? std::string("materials") : stem) + ".mtl";
}

std::string SequencePattern::materialLibraryPath() const {
    return m_folder + materialLibraryName();
}

} // namespace fourveo::viz
