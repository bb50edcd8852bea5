#include <fourveo/document/skin.h>

#include "message.h"

#include <QCoreApplication>

#include <fourveo/rig/centres_of_rotation.h>

#include <algorithm>
#include <cmath>

namespace fourveo::doc {

namespace {

bool isAffineInvertible(const Mat5 &m) {
    if (!m.allFinite())
        return false;
    for (int c = 0; c < 4; ++c)
        if (m(4, c) != 0.0)
            return false;
    if (m(4, 4) != 1.0)
        return false;
    const double det = m.topLeftCorner<4, 4>().determinant();
    return std::isfinite(det) && std::abs(det) > 1e-12;
}

} // namespace

bool makeSkin(SkinData data, const TetMesh4 *mesh, SkinPtr &out, std::string *error) {
    auto refuse = [&](std::string what) {
        if (error)
            *error = std::move(what);
        return false;
    };
    const std::size_t jointCount = data.joints.size();
    if (jointCount == 0)
        return refuse(
            message(QT_TRANSLATE_NOOP("fourveo::doc", "a skin needs at least one joint")));
    for (std::size_t j = 0; j < jointCount; ++j)
        for (std::size_t k = 0; k < j; ++k)
            if (data.joints[j] == data.joints[k])
                return refuse(message(QT_TRANSLATE_NOOP("fourveo::doc", "joint %1 is listed twice"),
                                      {std::to_string(data.joints[j])}));
    if (data.bindMatrices.size() != jointCount)
        return refuse(
            message(QT_TRANSLATE_NOOP("fourveo::doc", "%1 bind matrices for %2 joints"),
                    {std::to_string(data.bindMatrices.size()), std::to_string(jointCount)}));
    if (data.bindPose.size() != jointCount)
        return refuse(message(QT_TRANSLATE_NOOP("fourveo::doc", "%1 bind poses for %2 joints"),
                              {std::to_string(data.bindPose.size()), std::to_string(jointCount)}));
    for (std::size_t j = 0; j < jointCount; ++j) {
        if (!isAffineInvertible(data.bindMatrices[j]))
            return refuse(message(QT_TRANSLATE_NOOP("fourveo::doc",
                                                    "joint %1: the bind matrix is not a finite, "
                                                    "invertible affine matrix"),
                                  {std::to_string(j)}));
        for (double v : data.bindPose[j].values)
            if (!std::isfinite(v))
                return refuse(message(
                    QT_TRANSLATE_NOOP("fourveo::doc", "joint %1: a bind pose value is not finite"),
                    {std::to_string(j)}));
    }
    if (!isAffineInvertible(data.geomBindMatrix))
        return refuse(
            message(QT_TRANSLATE_NOOP("fourveo::doc", "the shape's bind matrix is not a finite, "
                                                      "invertible affine matrix")));
    const std::size_t vertexCount = mesh ? mesh->vertexCount() : data.weights.vertexCount();
    std::string why;
    if (!data.weights.validate(vertexCount, jointCount, &why))
        return refuse(why);

    auto skin = std::make_shared<Skin>();
    if (mesh) {
        // The rest pose in world space: the skinning matrices W·B⁻¹ act there.
        TetMesh4 world;
        world.positions.resize(vertexCount);
        const Mat5 &g = data.geomBindMatrix;
        for (std::size_t v = 0; v < vertexCount; ++v)
            world.positions[v] =
                g.topLeftCorner<4, 4>() * mesh->positions[v] + g.topRightCorner<4, 1>();
        world.tets = mesh->tets;
        std::vector<Vec4> centres;
        // Without centres rotor blend uses each vertex's rest position (the paper's fallback);
        // a mesh they cannot be computed for (tetrahedra past the vertices) still skins.
        if (!rig::computeCentresOfRotation(world, data.weights, centres))
            centres.clear();
        if (!rig::bindSkin(data.weights, data.bindMatrices, vertexCount, centres, skin->m_binding,
                           &why))
            return refuse(why);
        skin->m_rest = std::move(world.positions);
        skin->m_prepared = true;
    }
    skin->m_data = std::move(data);
    out = std::move(skin);
    return true;
}

bool sameSkinData(const SkinData &a, const SkinData &b) {
    if (a.joints != b.joints || a.bindMatrices.size() != b.bindMatrices.size() ||
        a.geomBindMatrix != b.geomBindMatrix || !(a.weights == b.weights) || a.method != b.method ||
        a.bindPose.size() != b.bindPose.size())
        return false;
    for (std::size_t j = 0; j < a.bindMatrices.size(); ++j)
        if (a.bindMatrices[j] != b.bindMatrices[j])
            return false;
    for (std::size_t j = 0; j < a.bindPose.size(); ++j) {
        const JointBindPose &p = a.bindPose[j];
        const JointBindPose &q = b.bindPose[j];
        if (p.values != q.values || p.rotor.has_value() != q.rotor.has_value())
            return false;
        if (p.rotor && (p.rotor->left().coeffs() != q.rotor->left().coeffs() ||
                        p.rotor->right().coeffs() != q.rotor->right().coeffs()))
            return false;
    }
    return true;
}

} // namespace fourveo::doc
