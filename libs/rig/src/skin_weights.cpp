#include <fourveo/rig/skin_weights.h>

#include "kd_tree.h"
#include "rig_text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace fourveo::rig {

namespace {

constexpr double kSumTolerance = 1e-9;

using detail::setRigError;

std::string numberText(double x) {
    if (std::isnan(x))
        return "NaN";
    if (std::isinf(x))
        return x > 0 ? "inf" : "-inf";
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", x);
    return buffer;
}

// The checks every weight passes, whether the table is validated or built: finite, not
// negative. Says which vertex and joint when it fails.
bool checkWeight(std::size_t v, const Influence &inf, std::string *error) {
    if (!std::isfinite(inf.weight)) {
        setRigError(error, QT_TRANSLATE_NOOP("fourveo::rig", "vertex %1: weight of joint %2 is %3"),
                    {std::to_string(v), std::to_string(inf.joint), numberText(inf.weight)});
        return false;
    }
    if (inf.weight < 0.0) {
        setRigError(
            error,
            QT_TRANSLATE_NOOP("fourveo::rig", "vertex %1: weight of joint %2 is negative (%3)"),
            {std::to_string(v), std::to_string(inf.joint), numberText(inf.weight)});
        return false;
    }
    return true;
}

// Heaviest first; equal weights by joint index, so the order is a function of the set.
bool heavierFirst(const Influence &a, const Influence &b) {
    return a.weight > b.weight || (a.weight == b.weight && a.joint < b.joint);
}

// Merges repeated joints of one vertex, sorts heaviest first, keeps `keep` and rescales to sum 1.
// The caller guarantees finite non-negative weights with a positive sum among the kept ones.
void tidyRow(std::vector<Influence> &row, std::size_t keep) {
    std::sort(row.begin(), row.end(),
              [](const Influence &a, const Influence &b) { return a.joint < b.joint; });
    std::size_t n = 0;
    for (const Influence &inf : row) {
        if (n > 0 && row[n - 1].joint == inf.joint)
            row[n - 1].weight += inf.weight;
        else
            row[n++] = inf;
    }
    row.resize(n);
    std::erase_if(row, [](const Influence &inf) { return inf.weight == 0.0; });
    std::sort(row.begin(), row.end(), heavierFirst);
    if (row.size() > keep)
        row.resize(keep);
    double sum = 0.0;
    for (const Influence &inf : row)
        sum += inf.weight;
    for (Influence &inf : row)
        inf.weight /= sum;
}

// Checks everything validate() checks except the sum being 1 and the order (normalize repairs
// those). `jointCount` 0 means: any joint index.
bool validateStructure(const SkinWeights &w, std::size_t vertexCount, std::size_t jointCount,
                       bool checkJoints, std::string *error) {
    if (w.maxInfluences < 1) {
        setRigError(error, QT_TRANSLATE_NOOP("fourveo::rig", "maximum influences %1 is below 1"),
                    {std::to_string(w.maxInfluences)});
        return false;
    }
    if (w.offsets.empty()) {
        if (vertexCount != 0 || !w.entries.empty()) {
            setRigError(error,
                        QT_TRANSLATE_NOOP("fourveo::rig",
                                          "the weights have no rows but the mesh has %1 vertices"),
                        {std::to_string(vertexCount)});
            return false;
        }
        return true;
    }
    if (w.offsets.front() != 0 || w.offsets.back() != w.entries.size()) {
        setRigError(error,
                    QT_TRANSLATE_NOOP("fourveo::rig",
                                      "the offsets do not span the entries (first %1, last %2, "
                                      "entries %3)"),
                    {std::to_string(w.offsets.front()), std::to_string(w.offsets.back()),
                     std::to_string(w.entries.size())});
        return false;
    }
    const std::size_t rows = w.offsets.size() - 1;
    for (std::size_t v = 0; v < rows; ++v) {
        if (w.offsets[v + 1] < w.offsets[v]) {
            setRigError(error, QT_TRANSLATE_NOOP("fourveo::rig", "vertex %1: offsets decrease"),
                        {std::to_string(v)});
            return false;
        }
    }
    if (rows > vertexCount) {
        setRigError(error,
                    QT_TRANSLATE_NOOP("fourveo::rig",
                                      "vertex %1: has weights but the mesh has only %1 vertices"),
                    {std::to_string(vertexCount)});
        return false;
    }
    if (rows < vertexCount) {
        setRigError(
            error,
            QT_TRANSLATE_NOOP("fourveo::rig", "vertex %1: has no weights (the table has %1 rows)"),
            {std::to_string(rows)});
        return false;
    }
    for (std::size_t v = 0; v < rows; ++v) {
        const auto row = w.influences(v);
        if (row.empty()) {
            setRigError(error, QT_TRANSLATE_NOOP("fourveo::rig", "vertex %1: has no influences"),
                        {std::to_string(v)});
            return false;
        }
        if (row.size() > static_cast<std::size_t>(w.maxInfluences)) {
            setRigError(
                error,
                QT_TRANSLATE_NOOP("fourveo::rig",
                                  "vertex %1: has %2 influences, more than the maximum %3"),
                {std::to_string(v), std::to_string(row.size()), std::to_string(w.maxInfluences)});
            return false;
        }
        double sum = 0.0;
        for (std::size_t k = 0; k < row.size(); ++k) {
            const Influence &inf = row[k];
            if (checkJoints && inf.joint >= jointCount) {
                setRigError(
                    error,
                    QT_TRANSLATE_NOOP(
                        "fourveo::rig",
                        "vertex %1: joint %2 is unknown (the skeleton has %3 joints)"),
                    {std::to_string(v), std::to_string(inf.joint), std::to_string(jointCount)});
                return false;
            }
            if (!checkWeight(v, inf, error))
                return false;
            for (std::size_t k2 = 0; k2 < k; ++k2) {
                if (row[k2].joint == inf.joint) {
                    setRigError(
                        error,
                        QT_TRANSLATE_NOOP("fourveo::rig", "vertex %1: joint %2 is listed twice"),
                        {std::to_string(v), std::to_string(inf.joint)});
                    return false;
                }
            }
            sum += inf.weight;
        }
        if (!(sum > 0.0)) {
            setRigError(error, QT_TRANSLATE_NOOP("fourveo::rig", "vertex %1: weights sum to 0"),
                        {std::to_string(v)});
            return false;
        }
    }
    return true;
}

} // namespace

bool SkinWeights::validate(std::size_t vertexCount, std::size_t jointCount,
                           std::string *error) const {
    if (!validateStructure(*this, vertexCount, jointCount, true, error))
        return false;
    for (std::size_t v = 0; v < this->vertexCount(); ++v) {
        const auto row = influences(v);
        double sum = 0.0;
        for (std::size_t k = 0; k < row.size(); ++k) {
            sum += row[k].weight;
            if (k > 0 && row[k].weight > row[k - 1].weight) {
                setRigError(
                    error,
                    QT_TRANSLATE_NOOP("fourveo::rig",
                                      "vertex %1: weights are not sorted heaviest first (joint "
                                      "%2 after joint %3)"),
                    {std::to_string(v), std::to_string(row[k].joint),
                     std::to_string(row[k - 1].joint)});
                return false;
            }
        }
        if (std::abs(sum - 1.0) > kSumTolerance) {
            setRigError(error,
                        QT_TRANSLATE_NOOP("fourveo::rig", "vertex %1: weights sum to %2, not 1"),
                        {std::to_string(v), numberText(sum)});
            return false;
        }
    }
    return true;
}

bool buildSkinWeights(const std::vector<std::vector<Influence>> &perVertex, int maxInfluences,
                      SkinWeights &out, std::string *error) {
    if (maxInfluences < 1) {
        setRigError(error, QT_TRANSLATE_NOOP("fourveo::rig", "maximum influences %1 is below 1"),
                    {std::to_string(maxInfluences)});
        return false;
    }
    SkinWeights result;
    result.maxInfluences = maxInfluences;
    result.offsets.reserve(perVertex.size() + 1);
    result.offsets.push_back(0);
    std::vector<Influence> row;
    for (std::size_t v = 0; v < perVertex.size(); ++v) {
        row = perVertex[v];
        bool positive = false;
        for (const Influence &inf : row) {
            if (!checkWeight(v, inf, error))
                return false;
            positive = positive || inf.weight > 0.0;
        }
        if (!positive) {
            setRigError(error,
                        QT_TRANSLATE_NOOP("fourveo::rig", "vertex %1: has no positive weight"),
                        {std::to_string(v)});
            return false;
        }
        tidyRow(row, static_cast<std::size_t>(maxInfluences));
        result.entries.insert(result.entries.end(), row.begin(), row.end());
        result.offsets.push_back(static_cast<std::uint32_t>(result.entries.size()));
    }
    if (perVertex.empty())
        result.offsets.clear();
    out = std::move(result);
    return true;
}

namespace {

// Rebuilds every row through tidyRow: sorted heaviest first, summing to 1, zeros dropped, and
// only the influences of weight ≥ threshold after the heaviest (which always stays).
SkinWeights retidied(const SkinWeights &weights, double threshold) {
    SkinWeights result;
    result.maxInfluences = weights.maxInfluences;
    result.offsets.reserve(weights.offsets.size());
    result.entries.reserve(weights.entries.size());
    if (!weights.offsets.empty())
        result.offsets.push_back(0);
    std::vector<Influence> row;
    for (std::size_t v = 0; v < weights.vertexCount(); ++v) {
        const auto span = weights.influences(v);
        row.assign(span.begin(), span.end());
        tidyRow(row, row.size());
        std::size_t keep = 1;
        while (keep < row.size() && row[keep].weight >= threshold)
            ++keep;
        tidyRow(row, keep);
        result.entries.insert(result.entries.end(), row.begin(), row.end());
        result.offsets.push_back(static_cast<std::uint32_t>(result.entries.size()));
    }
    return result;
}

} // namespace

bool normalizeWeights(SkinWeights &weights, std::string *error) {
    if (!validateStructure(weights, weights.vertexCount(), 0, false, error))
        return false;
    weights = retidied(weights, 0.0);
    return true;
}

bool pruneWeights(SkinWeights &weights, double threshold, std::string *error) {
    if (!(threshold >= 0.0)) {
        setRigError(error,
                    QT_TRANSLATE_NOOP("fourveo::rig", "prune threshold %1 is negative or NaN"),
                    {numberText(threshold)});
        return false;
    }
    if (!validateStructure(weights, weights.vertexCount(), 0, false, error))
        return false;
    weights = retidied(weights, threshold);
    return true;
}

namespace {

bool checkVertices(const SkinWeights &weights, std::span<const std::uint32_t> vertices,
                   std::string *error) {
    for (std::uint32_t v : vertices) {
        if (v >= weights.vertexCount()) {
            setRigError(
                error,
                QT_TRANSLATE_NOOP("fourveo::rig", "vertex %1: is past the table's %2 vertices"),
                {std::to_string(v), std::to_string(weights.vertexCount())});
            return false;
        }
    }
    return true;
}

// `weights` with the rows of `vertices` taken from `edited` (same vertex count).
SkinWeights withRowsFrom(const SkinWeights &weights, const SkinWeights &edited,
                         std::span<const std::uint32_t> vertices) {
    std::vector<bool> take(weights.vertexCount(), false);
    for (std::uint32_t v : vertices)
        take[v] = true;
    SkinWeights result;
    result.maxInfluences = weights.maxInfluences;
    if (weights.offsets.empty())
        return result;
    result.offsets.reserve(weights.offsets.size());
    result.entries.reserve(weights.entries.size());
    result.offsets.push_back(0);
    for (std::size_t v = 0; v < weights.vertexCount(); ++v) {
        const auto row = take[v] ? edited.influences(v) : weights.influences(v);
        result.entries.insert(result.entries.end(), row.begin(), row.end());
        result.offsets.push_back(static_cast<std::uint32_t>(result.entries.size()));
    }
    return result;
}

bool checkMirror(const SkinWeights &weights, std::span<const Vec4> positions, const Vec4 &normal,
                 double offset, std::span<const JointIndex> jointMirror, std::string *error) {
    const double n2 = normal.squaredNorm();
    if (!(n2 > 0.0) || !std::isfinite(n2) || !std::isfinite(offset)) {
        setRigError(error, QT_TRANSLATE_NOOP("fourveo::rig",
                                             "the mirror plane's normal is zero or not finite"));
        return false;
    }
    if (!weights.validate(positions.size(), jointMirror.size(), error))
        return false;
    for (std::size_t j = 0; j < jointMirror.size(); ++j) {
        if (jointMirror[j] >= jointMirror.size()) {
            setRigError(error,
                        QT_TRANSLATE_NOOP("fourveo::rig",
                                          "joint %1 mirrors to joint %2, past the %3 joints"),
                        {std::to_string(j), std::to_string(jointMirror[j]),
                         std::to_string(jointMirror.size())});
            return false;
        }
    }
    return true;
}

Vec4 mirrorImage(const Vec4 &x, const Vec4 &normal, double offset) {
    return x - (2.0 * (normal.dot(x) - offset) / normal.squaredNorm()) * normal;
}

// Vertex `source`'s influences with each joint mapped through jointMirror, tidied.
void mirroredRow(const SkinWeights &weights, std::size_t source,
                 std::span<const JointIndex> jointMirror, std::vector<Influence> &row) {
    row.clear();
    for (const Influence &inf : weights.influences(source))
        row.push_back({jointMirror[inf.joint], inf.weight});
    tidyRow(row, static_cast<std::size_t>(weights.maxInfluences));
}

} // namespace

bool normalizeWeights(SkinWeights &weights, std::span<const std::uint32_t> vertices,
                      std::string *error) {
    if (!validateStructure(weights, weights.vertexCount(), 0, false, error) ||
        !checkVertices(weights, vertices, error))
        return false;
    weights = withRowsFrom(weights, retidied(weights, 0.0), vertices);
    return true;
}

bool pruneWeights(SkinWeights &weights, double threshold, std::span<const std::uint32_t> vertices,
                  std::string *error) {
    if (!(threshold >= 0.0)) {
        setRigError(error,
                    QT_TRANSLATE_NOOP("fourveo::rig", "prune threshold %1 is negative or NaN"),
                    {numberText(threshold)});
        return false;
    }
    if (!validateStructure(weights, weights.vertexCount(), 0, false, error) ||
        !checkVertices(weights, vertices, error))
        return false;
    weights = withRowsFrom(weights, retidied(weights, threshold), vertices);
    return true;
}

bool setInfluenceWeight(SkinWeights &weights, std::size_t jointCount, std::size_t vertex,
                        JointIndex joint, double weight, std::string *error) {
    if (!weights.validate(weights.vertexCount(), jointCount, error))
        return false;
    if (vertex >= weights.vertexCount()) {
        setRigError(error,
                    QT_TRANSLATE_NOOP("fourveo::rig", "vertex %1: is past the table's %2 vertices"),
                    {std::to_string(vertex), std::to_string(weights.vertexCount())});
        return false;
    }
    if (joint >= jointCount) {
        setRigError(
            error,
            QT_TRANSLATE_NOOP("fourveo::rig",
                              "vertex %1: joint %2 is unknown (the skeleton has %3 joints)"),
            {std::to_string(vertex), std::to_string(joint), std::to_string(jointCount)});
        return false;
    }
    if (!(weight >= 0.0 && weight <= 1.0)) {
        setRigError(error,
                    QT_TRANSLATE_NOOP("fourveo::rig", "vertex %1: weight %2 is outside 0 to 1"),
                    {std::to_string(vertex), numberText(weight)});
        return false;
    }
    // The others, heaviest first, lose their lightest when the new joint needs the room.
    std::vector<Influence> others;
    for (const Influence &inf : weights.influences(vertex))
        if (inf.joint != joint)
            others.push_back(inf);
    const std::size_t room = static_cast<std::size_t>(weights.maxInfluences) - 1;
    if (weight > 0.0 && others.size() > room)
        others.resize(room);
    double othersSum = 0.0;
    for (const Influence &inf : others)
        othersSum += inf.weight;
    if (weight < 1.0 && !(othersSum > 0.0)) {
        setRigError(
            error,
            QT_TRANSLATE_NOOP("fourveo::rig",
                              "vertex %1: joint %2 is its only influence: there is no other "
                              "joint to take the rest of the weight"),
            {std::to_string(vertex), std::to_string(joint)});
        return false;
    }
    std::vector<Influence> row;
    if (weight > 0.0)
        row.push_back({joint, weight});
    if (weight < 1.0)
        for (const Influence &inf : others)
            row.push_back({inf.joint, inf.weight * (1.0 - weight) / othersSum});
    std::sort(row.begin(), row.end(), heavierFirst);
    SkinWeights result;
    result.maxInfluences = weights.maxInfluences;
    result.offsets.reserve(weights.offsets.size());
    result.entries.reserve(weights.entries.size() + 1);
    result.offsets.push_back(0);
    for (std::size_t v = 0; v < weights.vertexCount(); ++v) {
        if (v == vertex) {
            result.entries.insert(result.entries.end(), row.begin(), row.end());
        } else {
            const auto kept = weights.influences(v);
            result.entries.insert(result.entries.end(), kept.begin(), kept.end());
        }
        result.offsets.push_back(static_cast<std::uint32_t>(result.entries.size()));
    }
    weights = std::move(result);
    return true;
}

bool mirrorWeights(const SkinWeights &weights, std::span<const Vec4> positions, const Vec4 &normal,
                   double offset, std::span<const JointIndex> jointMirror,
                   MirrorDirection direction, std::span<const std::uint32_t> targets,
                   SkinWeights &out, std::size_t *mirrored, std::string *error) {
    if (!checkMirror(weights, positions, normal, offset, jointMirror, error))
        return false;
    for (std::uint32_t v : targets) {
        if (v >= positions.size()) {
            setRigError(
                error,
                QT_TRANSLATE_NOOP("fourveo::rig", "vertex %1: is past the mesh's %2 vertices"),
                {std::to_string(v), std::to_string(positions.size())});
            return false;
        }
    }
    // Signed distance to the plane, positive on the giving side.
    const double sign = direction == MirrorDirection::PositiveToNegative ? 1.0 : -1.0;
    const double length = std::sqrt(normal.squaredNorm());
    constexpr double kOnPlane = 1e-9;
    auto side = [&](const Vec4 &x) { return sign * (normal.dot(x) - offset) / length; };
    std::vector<Vec4> sources;
    std::vector<std::uint32_t> sourceIndex;
    for (std::size_t v = 0; v < positions.size(); ++v) {
        if (side(positions[v]) >= -kOnPlane) {
            sources.push_back(positions[v]);
            sourceIndex.push_back(static_cast<std::uint32_t>(v));
        }
    }
    std::vector<std::uint32_t> receivers;
    for (std::uint32_t v : targets)
        if (side(positions[v]) < -kOnPlane)
            receivers.push_back(v);
    std::sort(receivers.begin(), receivers.end());
    receivers.erase(std::unique(receivers.begin(), receivers.end()), receivers.end());
    if (receivers.empty()) {
        setRigError(
            error,
            sign > 0 ? QT_TRANSLATE_NOOP("fourveo::rig",
                                         "mirror: no vertex on the negative side to mirror onto")
                     : QT_TRANSLATE_NOOP("fourveo::rig",
                                         "mirror: no vertex on the positive side to mirror onto"));
        return false;
    }
    if (sources.empty()) {
        setRigError(error, sign > 0 ? QT_TRANSLATE_NOOP("fourveo::rig",
                                                        "mirror: no vertex on the positive side to "
                                                        "take the weights from")
                                    : QT_TRANSLATE_NOOP("fourveo::rig",
                                                        "mirror: no vertex on the negative side to "
                                                        "take the weights from"));
        return false;
    }
    const detail::KdTree4 tree(sources);
    std::vector<std::vector<Influence>> rows(receivers.size());
    for (std::size_t k = 0; k < receivers.size(); ++k) {
        const std::uint32_t source =
            sourceIndex[tree.nearest(mirrorImage(positions[receivers[k]], normal, offset))];
        mirroredRow(weights, source, jointMirror, rows[k]);
    }
    SkinWeights result;
    result.maxInfluences = weights.maxInfluences;
    result.offsets.reserve(weights.offsets.size());
    result.entries.reserve(weights.entries.size());
    result.offsets.push_back(0);
    std::size_t next = 0;
    for (std::size_t v = 0; v < weights.vertexCount(); ++v) {
        if (next < receivers.size() && receivers[next] == v) {
            result.entries.insert(result.entries.end(), rows[next].begin(), rows[next].end());
            ++next;
        } else {
            const auto kept = weights.influences(v);
            result.entries.insert(result.entries.end(), kept.begin(), kept.end());
        }
        result.offsets.push_back(static_cast<std::uint32_t>(result.entries.size()));
    }
    if (mirrored)
        *mirrored = receivers.size();
    out = std::move(result);
    return true;
}

std::vector<JointIndex> mirrorJointMap(std::span<const Vec4> jointPositions, const Vec4 &normal,
                                       double offset, double tolerance) {
    std::vector<JointIndex> map(jointPositions.size());
    for (std::size_t j = 0; j < map.size(); ++j)
        map[j] = static_cast<JointIndex>(j);
    const double n2 = normal.squaredNorm();
    if (!(n2 > 0.0) || !std::isfinite(n2) || !std::isfinite(offset))
        return map;
    for (std::size_t j = 0; j < map.size(); ++j) {
        const Vec4 image = mirrorImage(jointPositions[j], normal, offset);
        double best = tolerance;
        for (std::size_t k = 0; k < map.size(); ++k) {
            const double d = (jointPositions[k] - image).norm();
            if (d <= best && (d < best || k == j)) {
                best = d;
                map[j] = static_cast<JointIndex>(k);
            }
        }
    }
    return map;
}

bool mirrorWeights(const SkinWeights &weights, std::span<const Vec4> positions, const Vec4 &normal,
                   double offset, std::span<const JointIndex> jointMirror, SkinWeights &out,
                   std::string *error) {
    if (!checkMirror(weights, positions, normal, offset, jointMirror, error))
        return false;
    const double n2 = normal.squaredNorm();
    SkinWeights result;
    result.maxInfluences = weights.maxInfluences;
    if (!positions.empty()) {
        const detail::KdTree4 tree(positions);
        result.offsets.reserve(positions.size() + 1);
        result.entries.reserve(weights.entries.size());
        result.offsets.push_back(0);
        std::vector<Influence> row;
        for (std::size_t v = 0; v < positions.size(); ++v) {
            const Vec4 image =
                positions[v] - (2.0 * (normal.dot(positions[v]) - offset) / n2) * normal;
            const auto source = weights.influences(tree.nearest(image));
            row.clear();
            for (const Influence &inf : source)
                row.push_back({jointMirror[inf.joint], inf.weight});
            tidyRow(row, static_cast<std::size_t>(weights.maxInfluences));
            result.entries.insert(result.entries.end(), row.begin(), row.end());
            result.offsets.push_back(static_cast<std::uint32_t>(result.entries.size()));
        }
    }
    out = std::move(result);
    return true;
}

} // namespace fourveo::rig
