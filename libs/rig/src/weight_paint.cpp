#include <fourveo/rig/weight_paint.h>

#include "rig_text.h"

#include <algorithm>
#include <cmath>

namespace fourveo::rig {

namespace {

using detail::setRigError;

// Heaviest first; equal weights by joint index, as the table keeps them (skin_weights.cpp).
bool heavierFirst(const Influence &a, const Influence &b) {
    return a.weight > b.weight || (a.weight == b.weight && a.joint < b.joint);
}

bool inUnitRange(double x) {
    return std::isfinite(x) && x >= 0.0 && x <= 1.0;
}

double weightOf(std::span<const Influence> row, JointIndex joint) {
    for (const Influence &inf : row)
        if (inf.joint == joint)
            return inf.weight;
    return 0.0;
}

// The row with `joint` at `target` and the others rescaled to share 1 − target. When the row
// would exceed maxInfluences the lightest others go first; the painted joint always stays.
void setJointWeight(std::span<const Influence> row, JointIndex joint, double target,
                    int maxInfluences, std::vector<Influence> &out) {
    out.clear();
    for (const Influence &inf : row)
        if (inf.joint != joint)
            out.push_back(inf);
    std::sort(out.begin(), out.end(), heavierFirst);
    const std::size_t room = std::size_t(maxInfluences) - (target > 0.0 ? 1 : 0);
    if (out.size() > room)
        out.resize(room);
    double others = 0.0;
    for (const Influence &inf : out)
        others += inf.weight;
    if (others <= 0.0) {
        // No other joint can take the rest: the painted one holds the vertex alone.
        out.assign(1, Influence{joint, 1.0});
        return;
    }
    const double scale = (1.0 - target) / others;
    for (Influence &inf : out)
        inf.weight *= scale;
    std::erase_if(out, [](const Influence &inf) { return inf.weight == 0.0; });
    if (target > 0.0)
        out.push_back({joint, target});
    std::sort(out.begin(), out.end(), heavierFirst);
}

// Vertex v's weights moved toward the mean of its neighbours' (read from `in`), the heaviest
// maxInfluences kept and renormalised.
void smoothRow(const SkinWeights &in, std::size_t v, const VertexNeighbours &neighbours,
               double opacity, std::vector<Influence> &out) {
    const auto own = in.influences(v);
    const auto around = neighbours.of(v);
    out.assign(own.begin(), own.end());
    if (around.empty())
        return;
    // Sum over joints: own weights scaled by (1 − opacity), the neighbours' mean by opacity.
    std::vector<Influence> sum;
    for (const Influence &inf : own)
        sum.push_back({inf.joint, (1.0 - opacity) * inf.weight});
    const double share = opacity / double(around.size());
    for (const std::uint32_t n : around)
        for (const Influence &inf : in.influences(n)) {
            auto it = std::find_if(sum.begin(), sum.end(),
                                   [&](const Influence &s) { return s.joint == inf.joint; });
            if (it == sum.end())
                sum.push_back({inf.joint, share * inf.weight});
            else
                it->weight += share * inf.weight;
        }
    std::erase_if(sum, [](const Influence &inf) { return inf.weight <= 0.0; });
    std::sort(sum.begin(), sum.end(), heavierFirst);
    if (sum.size() > std::size_t(in.maxInfluences))
        sum.resize(std::size_t(in.maxInfluences));
    double total = 0.0;
    for (const Influence &inf : sum)
        total += inf.weight;
    if (total <= 0.0)
        return; // nothing positive (cannot happen with valid rows): keep the vertex as it was
    for (Influence &inf : sum)
        inf.weight /= total;
    out = std::move(sum);
}

} // namespace

VertexNeighbours vertexNeighbours(std::span<const Tet> tets, std::size_t vertexCount) {
    std::vector<std::vector<std::uint32_t>> lists(vertexCount);
    for (const Tet &t : tets) {
        if (t[0] >= vertexCount || t[1] >= vertexCount || t[2] >= vertexCount ||
            t[3] >= vertexCount)
            continue;
        for (int a = 0; a < 4; ++a)
            for (int b = 0; b < 4; ++b)
                if (a != b && t[a] != t[b])
                    lists[t[a]].push_back(t[b]);
    }
    VertexNeighbours out;
    out.offsets.reserve(vertexCount + 1);
    out.offsets.push_back(0);
    for (auto &list : lists) {
        std::sort(list.begin(), list.end());
        list.erase(std::unique(list.begin(), list.end()), list.end());
        out.indices.insert(out.indices.end(), list.begin(), list.end());
        out.offsets.push_back(std::uint32_t(out.indices.size()));
    }
    return out;
}

bool paintWeights(const SkinWeights &in, std::span<const std::uint32_t> vertices,
                  const PaintDab &dab, const VertexNeighbours &neighbours, std::size_t jointCount,
                  SkinWeights &out, std::string *error) {
    std::string why;
    if (!in.validate(in.vertexCount(), jointCount, &why)) {
        setRigError(error, QT_TRANSLATE_NOOP("fourveo::rig", "paint weights: %1"), {why});
        return false;
    }
    const bool smooth = dab.operation == PaintOperation::Smooth;
    if (!smooth && dab.joint >= jointCount) {
        setRigError(
            error,
            QT_TRANSLATE_NOOP("fourveo::rig", "paint weights: joint %1 is past the %2 joints"),
            {std::to_string(dab.joint), std::to_string(jointCount)});
        return false;
    }
    if (!smooth && !inUnitRange(dab.value)) {
        setRigError(error,
                    QT_TRANSLATE_NOOP("fourveo::rig", "paint weights: the value is not in [0, 1]"));
        return false;
    }
    if (!inUnitRange(dab.opacity)) {
        setRigError(error, QT_TRANSLATE_NOOP("fourveo::rig",
                                             "paint weights: the opacity is not in [0, 1]"));
        return false;
    }
    if (smooth && neighbours.vertexCount() != in.vertexCount()) {
        setRigError(error, QT_TRANSLATE_NOOP("fourveo::rig",
                                             "paint weights: the neighbours are of another mesh"));
        return false;
    }
    const std::size_t n = in.vertexCount();
    std::vector<char> painted(n, 0);
    for (const std::uint32_t v : vertices) {
        if (v >= n) {
            setRigError(error,
                        QT_TRANSLATE_NOOP("fourveo::rig",
                                          "paint weights: vertex %1 is past the %2 vertices"),
                        {std::to_string(v), std::to_string(n)});
            return false;
        }
        painted[v] = 1;
    }

    SkinWeights result;
    result.maxInfluences = in.maxInfluences;
    result.offsets.reserve(n + 1);
    result.entries.reserve(in.entries.size() + vertices.size());
    result.offsets.push_back(0);
    std::vector<Influence> row;
    for (std::size_t v = 0; v < n; ++v) {
        const auto old = in.influences(v);
        if (!painted[v]) {
            result.entries.insert(result.entries.end(), old.begin(), old.end());
        } else {
            if (smooth) {
                smoothRow(in, v, neighbours, dab.opacity, row);
            } else {
                const double before = weightOf(old, dab.joint);
                // Full opacity replaces with the value itself, not a sum that rounds near it.
                const double target = dab.operation == PaintOperation::Add
                                          ? std::min(1.0, before + dab.opacity * dab.value)
                                      : dab.opacity == 1.0
                                          ? dab.value
                                          : before + dab.opacity * (dab.value - before);
                setJointWeight(old, dab.joint, std::clamp(target, 0.0, 1.0), in.maxInfluences, row);
            }
            result.entries.insert(result.entries.end(), row.begin(), row.end());
        }
        result.offsets.push_back(std::uint32_t(result.entries.size()));
    }
    out = std::move(result);
    return true;
}

std::vector<double> jointWeights(const SkinWeights &weights, JointIndex joint) {
    std::vector<double> out(weights.vertexCount(), 0.0);
    for (std::size_t v = 0; v < out.size(); ++v)
        out[v] = weightOf(weights.influences(v), joint);
    return out;
}

} // namespace fourveo::rig
