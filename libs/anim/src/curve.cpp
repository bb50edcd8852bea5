// Curve edits: keep the keys sorted with distinct frames, validate input, and recompute the
// non-fixed tangents after every change (so auto and spline tangents follow their neighbours).
#include <fourveo/anim/curve.h>
#include <fourveo/anim/tangents.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace fourveo::anim {

namespace {

constexpr double kSameFrame = 1e-10;

bool finite(double a) {
    return std::isfinite(a);
}

bool validTangent(const Tangent &t) {
    return finite(t.x) && finite(t.y) && t.x >= 0.0;
}

bool validKey(const Key &k) {
    return finite(k.frame) && finite(k.value) && validTangent(k.in) && validTangent(k.out);
}

std::size_t insertSorted(std::vector<Key> &keys, const Key &key) {
    const auto at = std::lower_bound(keys.begin(), keys.end(), key.frame,
                                     [](const Key &k, double f) { return k.frame < f; });
    return static_cast<std::size_t>(keys.insert(at, key) - keys.begin());
}

} // namespace

std::optional<std::size_t> Curve::findKey(double frame) const {
    const auto at = std::lower_bound(m_keys.begin(), m_keys.end(), frame - kSameFrame,
                                     [](const Key &k, double f) { return k.frame < f; });
    if (at != m_keys.end() && std::abs(at->frame - frame) <= kSameFrame)
        return static_cast<std::size_t>(at - m_keys.begin());
    return std::nullopt;
}

std::optional<std::size_t> Curve::setKey(double frame, double value, TangentType in,
                                         TangentType out) {
    if (!finite(frame) || !finite(value))
        return std::nullopt;
    if (const auto index = findKey(frame)) {
        m_keys[*index].value = value;
        updateTangents(m_keys);
        return index;
    }
    Key key;
    key.frame = frame;
    key.value = value;
    key.in.type = in;
    key.out.type = out;
    const std::size_t index = insertSorted(m_keys, key);
    updateTangents(m_keys);
    return index;
}

std::optional<std::size_t> Curve::insertKey(const Key &key) {
    if (!validKey(key))
        return std::nullopt;
    std::size_t index = 0;
    if (const auto existing = findKey(key.frame)) {
        index = *existing;
        m_keys[index] = key;
    } else {
        index = insertSorted(m_keys, key);
    }
    updateTangents(m_keys);
    return index;
}

bool Curve::removeKey(std::size_t index) {
    if (index >= m_keys.size())
        return false;
    m_keys.erase(m_keys.begin() + static_cast<std::ptrdiff_t>(index));
    updateTangents(m_keys);
    return true;
}

std::optional<std::size_t> Curve::moveKey(std::size_t index, double frame, double value) {
    if (index >= m_keys.size() || !finite(frame) || !finite(value))
        return std::nullopt;
    const auto other = findKey(frame);
    if (other && *other != index)
        return std::nullopt;
    Key key = m_keys[index];
    key.frame = frame;
    key.value = value;
    m_keys.erase(m_keys.begin() + static_cast<std::ptrdiff_t>(index));
    const std::size_t newIndex = insertSorted(m_keys, key);
    updateTangents(m_keys);
    return newIndex;
}

bool Curve::setTangentTypes(std::size_t index, TangentType in, TangentType out) {
    if (index >= m_keys.size())
        return false;
    m_keys[index].in.type = in;
    m_keys[index].out.type = out;
    updateTangents(m_keys);
    return true;
}

bool Curve::setBroken(std::size_t index, bool broken) {
    if (index >= m_keys.size())
        return false;
    m_keys[index].broken = broken;
    return true;
}

bool Curve::setInTangent(std::size_t index, double x, double y) {
    const Tangent t{TangentType::Fixed, x, y};
    if (index >= m_keys.size() || !validTangent(t))
        return false;
    m_keys[index].in = t;
    updateTangents(m_keys);
    return true;
}

bool Curve::setOutTangent(std::size_t index, double x, double y) {
    const Tangent t{TangentType::Fixed, x, y};
    if (index >= m_keys.size() || !validTangent(t))
        return false;
    m_keys[index].out = t;
    updateTangents(m_keys);
    return true;
}

bool Curve::setKeys(std::vector<Key> keys, std::string *error) {
    for (std::size_t i = 0; i < keys.size(); ++i) {
        if (!validKey(keys[i])) {
            if (error)
                *error = "key " + std::to_string(i) +
                         ": frame, value and tangents must be finite, tangent x must be >= 0";
            return false;
        }
    }
    std::stable_sort(keys.begin(), keys.end(),
                     [](const Key &a, const Key &b) { return a.frame < b.frame; });
    for (std::size_t i = 1; i < keys.size(); ++i) {
        if (keys[i].frame - keys[i - 1].frame <= kSameFrame) {
            if (error)
                *error = "two keys at frame " + std::to_string(keys[i].frame);
            return false;
        }
    }
    m_keys = std::move(keys);
    updateTangents(m_keys);
    return true;
}

} // namespace fourveo::anim
