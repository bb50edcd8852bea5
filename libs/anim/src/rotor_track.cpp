#include <fourveo/anim/rotor_track.h>

#include <algorithm>
#include <cmath>

namespace fourveo::anim {

namespace {

constexpr double kSameFrame = 1e-10;

bool finiteRotor(const Rotor4 &r) {
    return r.left().coeffs().allFinite() && r.right().coeffs().allFinite();
}

} // namespace

std::optional<std::size_t> RotorTrack::setKey(double frame, const Rotor4 &rotor) {
    if (!std::isfinite(frame) || !finiteRotor(rotor))
        return std::nullopt;
    const auto at = std::lower_bound(m_keys.begin(), m_keys.end(), frame - kSameFrame,
                                     [](const RotorKey &k, double f) { return k.frame < f; });
    if (at != m_keys.end() && std::abs(at->frame - frame) <= kSameFrame) {
        at->rotor = rotor;
        return static_cast<std::size_t>(at - m_keys.begin());
    }
    return static_cast<std::size_t>(m_keys.insert(at, RotorKey{frame, rotor}) - m_keys.begin());
}

bool RotorTrack::removeKey(std::size_t index) {
    if (index >= m_keys.size())
        return false;
    m_keys.erase(m_keys.begin() + static_cast<std::ptrdiff_t>(index));
    return true;
}

Rotor4 RotorTrack::evaluate(double frame) const {
    if (m_keys.empty())
        return Rotor4();
    if (!(frame > m_keys.front().frame)) // also catches NaN
        return m_keys.front().rotor;
    if (!(frame < m_keys.back().frame))
        return m_keys.back().rotor;
    const auto next = std::lower_bound(m_keys.begin() + 1, m_keys.end(), frame,
                                       [](const RotorKey &k, double f) { return k.frame < f; });
    const RotorKey &prev = *(next - 1);
    const double u = (frame - prev.frame) / (next->frame - prev.frame);
    return Rotor4::slerp(prev.rotor, next->rotor, u);
}

} // namespace fourveo::anim
