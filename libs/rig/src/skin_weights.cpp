#include <fourveo/rig/skin_weights.h>

#include "kd_tree.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace fourveo::rig {

namespace {

constexpr double kSumTolerance = 1e-9;

void setError(std::string *error, std::string message) {
    if (error)
        *error = std::move(message);
}

std::string vertexText(std::size_t v) {
    return "vertex " + std::to_string(v) + ": ";
}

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
    const std::string joint = "joint " + std::to_string(inf.joint);
    if (!std::isfinite(inf.weight)) {
        setError(error, vertexText(v) + "weight of " + joint + " is " + numberText(inf.weight));
        return false;
    }
    if (inf.weight < 0.0) {
        setError(error, vertexText(v) + "weight of " + joint + " is negative (" +
                            numberText(inf.weight) + ")");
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
        setError(error, "maximum influences " + std::to_string(w.maxInfluences) + " is below 1");
        return false;
    }
    if (w.offsets.empty()) {
        if (vertexCount != 0 || !w.entries.empty()) {
            setError(error, "the weights have no rows but the mesh has " +
                                std::to_string(vertexCount) + " vertices");
            return false;
        }
        return true;
    }
    if (w.offsets.front() != 0 || w.offsets.back() != w.entries.size()) {
        setError(error, "the offsets do not span the entries (first " +
                            std::to_string(w.offsets.front()) + ", last " +
                            std::to_string(w.offsets.back()) + ", entries " +
                            std::to_string(w.entries.size()) + ")");
        return false;
    }
    const std::size_t rows = w.offsets.size() - 1;
    for (std::size_t v = 0; v < rows; ++v) {
        if (w.offsets[v + 1] < w.offsets[v]) {
            setError(error, vertexText(v) + "offsets decrease");
            return false;
        }
    }
    if (rows > vertexCount) {
        setError(error, vertexText(vertexCount) + "has weights but the mesh has only " +
                            std::to_string(vertexCount) + " vertices");
        return false;
    }
    if (rows < vertexCount) {
        setError(error, vertexText(rows) + "has no weights (the table has " + std::to_string(rows) +
                            " rows)");
        return false;
    }
    for (std::size_t v = 0; v < rows; ++v) {
        const auto row = w.influences(v);
        if (row.empty()) {
            setError(error, vertexText(v) + "has no influences");
            return false;
        }
        if (row.size() > static_cast<std::size_t>(w.maxInfluences)) {
            setError(error, vertexText(v) + "has " + std::to_string(row.size()) +
                                " influences, more than the maximum " +
                                std::to_string(w.maxInfluences));
            return false;
        }
        double sum = 0.0;
        for (std::size_t k = 0; k < row.size(); ++k) {
            const Influence &inf = row[k];
            const std::string joint = "joint " + std::to_string(inf.joint);
            if (checkJoints && inf.joint >= jointCount) {
                setError(error, vertexText(v) + joint + " is unknown (the skeleton has " +
                                    std::to_string(jointCount) + " joints)");
                return false;
            }
            if (!checkWeight(v, inf, error))
                return false;
            for (std::size_t k2 = 0; k2 < k; ++k2) {
                if (row[k2].joint == inf.joint) {
                    setError(error, vertexText(v) + joint + " is listed twice");
                    return false;
                }
            }
            sum += inf.weight;
        }
        if (!(sum > 0.0)) {
            setError(error, vertexText(v) + "weights sum to 0");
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
                setError(error, vertexText(v) + "weights are not sorted heaviest first (joint " +
                                    std::to_string(row[k].joint) + " after joint " +
                                    std::to_string(row[k - 1].joint) + ")");
                return false;
            }
        }
        if (std::abs(sum - 1.0) > kSumTolerance) {
            setError(error, vertexText(v) + "weights sum to " + numberText(sum) + ", not 1");
            return false;
        }
    }
    return true;
}

bool buildSkinWeights(const std::vector<std::vector<Influence>> &perVertex, int maxInfluences,
                      SkinWeights &out, std::string *error) {
    if (maxInfluences < 1) {
        setError(error, "maximum influences " + std::to_string(maxInfluences) + " is below 1");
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
            setError(error, vertexText(v) + "has no positive weight");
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
        setError(error, "prune threshold " + numberText(threshold) + " is negative or NaN");
        return false;
    }
    if (!validateStructure(weights, weights.vertexCount(), 0, false, error))
        return false;
    weights = retidied(weights, threshold);
    return true;
}

bool mirrorWeights(const SkinWeights &weights, std::span<const Vec4> positions, const Vec4 &normal,
                   double offset, std::span<const JointIndex> jointMirror, SkinWeights &out,
                   std::string *error) {
    const double n2 = normal.squaredNorm();
    if (!(n2 > 0.0) || !std::isfinite(n2) || !std::isfinite(offset)) {
        setError(error, "the mirror plane's normal is zero or not finite");
        return false;
    }
    if (!weights.validate(positions.size(), jointMirror.size(), error))
        return false;
    for (std::size_t j = 0; j < jointMirror.size(); ++j) {
        if (jointMirror[j] >= jointMirror.size()) {
            setError(error, "joint " + std::to_string(j) + " mirrors to joint " +
                                std::to_string(jointMirror[j]) + ", past the " +
                                std::to_string(jointMirror.size()) + " joints");
            return false;
        }
    }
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
