#pragma once
// An animation curve: keys sorted by frame (no two at the same frame), a weighted flag and pre
// and post infinity. Every edit goes through a member function that keeps the keys sorted and
// then recomputes the tangent vectors of all non-fixed tangents (updateTangents), so auto and
// spline tangents follow their neighbours while fixed ones stay put.
#include <fourveo/anim/key.h>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace fourveo::anim {

class Curve {
public:
    const std::vector<Key> &keys() const { return m_keys; }
    std::size_t size() const { return m_keys.size(); }
    bool empty() const { return m_keys.empty(); }
    const Key &key(std::size_t index) const { return m_keys[index]; }

    /// Weighted curves evaluate each span as a 2-D Bezier (tangent lengths matter); non-weighted
    /// ones as a cubic Hermite on the tangent slopes.
    bool isWeighted() const { return m_weighted; }
    void setWeighted(bool weighted) { m_weighted = weighted; }
    InfinityType preInfinity() const { return m_pre; }
    InfinityType postInfinity() const { return m_post; }
    void setPreInfinity(InfinityType type) { m_pre = type; }
    void setPostInfinity(InfinityType type) { m_post = type; }

    /// The index of the key at `frame` (within 1e-10 frames), if any.
    std::optional<std::size_t> findKey(double frame) const;

    /// Sets a key: a new key gets the given tangent types; a key already at `frame` keeps its
    /// types and only takes the value. Returns its index, or nothing for a non-finite input.
    std::optional<std::size_t> setKey(double frame, double value,
                                      TangentType in = TangentType::Auto,
                                      TangentType out = TangentType::Auto);
    /// Inserts `key` with its tangents (a Fixed vector is kept as given), replacing a key at the
    /// same frame. Nothing happens (and nothing is returned) for non-finite numbers or a
    /// negative tangent x.
    std::optional<std::size_t> insertKey(const Key &key);
    bool removeKey(std::size_t index);
    /// Moves a key to (frame, value); the keys re-sort. Fails, changing nothing, when another key
    /// sits at `frame` or the input is not finite. Returns the key's new index.
    std::optional<std::size_t> moveKey(std::size_t index, double frame, double value);
    bool setTangentTypes(std::size_t index, TangentType in, TangentType out);
    /// Sets a tangent vector by hand, which makes that tangent Fixed. x must be ≥ 0 and finite.
    bool setInTangent(std::size_t index, double x, double y);
    bool setOutTangent(std::size_t index, double x, double y);
    bool setBroken(std::size_t index, bool broken);
    /// Replaces every key (e.g. from a file), then sorts them. On bad input (non-finite numbers,
    /// negative tangent x, two keys at one frame) nothing changes and, when `error` is given, it
    /// receives what is wrong, naming the key index.
    bool setKeys(std::vector<Key> keys, std::string *error = nullptr);

private:
    std::vector<Key> m_keys;
    bool m_weighted = false;
    InfinityType m_pre = InfinityType::Constant;
    InfinityType m_post = InfinityType::Constant;
};

/// The curve's value at `frame`, as Maya computes it (see curve_evaluate.cpp). An empty curve
/// is 0. Allocation-free; O(log n) in the number of keys.
double evaluateCurve(const Curve &curve, double frame);

} // namespace fourveo::anim
