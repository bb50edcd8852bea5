#pragma once
// A rotation keyed as orientations: (frame, Rotor4) keys, interpolated by rotor slerp along the
// shorter path (Rotor4::slerp chooses the sign of the double cover, so a key and its negated
// quaternion pair give the same track). Before the first and after the last key the track holds.
#include <fourveo/math/rotor4.h>

#include <cstddef>
#include <optional>
#include <vector>

namespace fourveo::anim {

struct RotorKey {
    double frame = 0.0;
    Rotor4 rotor;
};

class RotorTrack {
public:
    const std::vector<RotorKey> &keys() const { return m_keys; }
    std::size_t size() const { return m_keys.size(); }
    bool empty() const { return m_keys.empty(); }

    /// Inserts a key, or replaces the rotor of the key at `frame` (within 1e-10). Returns its
    /// index, or nothing for a non-finite frame or rotor.
    std::optional<std::size_t> setKey(double frame, const Rotor4 &rotor);
    bool removeKey(std::size_t index);

    /// The orientation at `frame`: identity without keys, the end keys' rotors outside them,
    /// and slerp between the two keys around `frame` otherwise (parameter linear in time).
    Rotor4 evaluate(double frame) const;

private:
    std::vector<RotorKey> m_keys;
};

} // namespace fourveo::anim
