#pragma once
// Channel angles that follow a rotation continuously. rotationAngles() returns one of several
// angle sets that give the same matrix, and the one it picks can jump between keys (a 120° turn
// in xw comes back as 60° in xw with three half turns elsewhere). Keying channels from
// orientations (converting a rotor track to Euler curves) needs the set that continues from the
// previous key, so the curves turn the way the orientations do.
#include <fourveo/math/rotor4.h>
#include <fourveo/math/transform.h>

namespace fourveo {

/// The channel angles (radians) of `target` reached from `start` by following the shortest
/// rotor path from rotationMatrix(start) to target (Rotor4::slerp), so that
/// rotationMatrix(result) == target.toMatrix() and the angles change continuously along the
/// way. Where the path meets a gimbal singularity the set rotationAngles() gives is taken,
/// brought within 180° of the last angles reached.
PlaneAngles rotationAnglesAlong(const PlaneAngles &start, const Rotor4 &target);

} // namespace fourveo
