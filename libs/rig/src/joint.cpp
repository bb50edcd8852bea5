#include <fourveo/rig/joint.h>

#include "rig_text.h"

#include <fourveo/math/transform.h>

namespace fourveo::rig {

Mat5 jointLocalMatrix(const JointPose &pose) {
    Mat5 m = Mat5::Identity();
    m.topLeftCorner<4, 4>() =
        (pose.orient * pose.rotate).toMatrix() * pose.scale.asDiagonal().toDenseMatrix();
    m.topRightCorner<4, 1>() = pose.translate;
    return m;
}

Mat5 jointLocalMatrix(const Vec4 &translate, const Rotor4 &orient, const PlaneAngles &rotate,
                      const Vec4 &scale) {
    return jointLocalMatrix(JointPose{translate, orient, Rotor4::fromPlaneAngles(rotate), scale});
}

bool jointWorldMatrices(std::span<const std::int32_t> parents, std::span<const Mat5> local,
                        std::vector<Mat5> &world, std::string *error) {
    if (parents.size() != local.size()) {
        detail::setRigError(error,
                            QT_TRANSLATE_NOOP("fourveo::rig", "%1 parents for %2 local matrices"),
                            {std::to_string(parents.size()), std::to_string(local.size())});
        return false;
    }
    for (std::size_t j = 0; j < parents.size(); ++j) {
        if (parents[j] < -1 || parents[j] >= static_cast<std::int32_t>(j)) {
            detail::setRigError(
                error,
                QT_TRANSLATE_NOOP("fourveo::rig", "joint %1: parent %2 does not come before it"),
                {std::to_string(j), std::to_string(parents[j])});
            return false;
        }
    }
    world.resize(local.size());
    for (std::size_t j = 0; j < local.size(); ++j)
        world[j] =
            parents[j] < 0 ? local[j] : world[static_cast<std::size_t>(parents[j])] * local[j];
    return true;
}

} // namespace fourveo::rig
