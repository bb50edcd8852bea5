#pragma once
// The one check that a TetMesh4 is a valid solid of a known 4-volume, shared by the mesh, shape
// and modelling tests (header only: put tests/mesh on the test's include path).
//
//     FOURVEO_VERIFY_SOLID(mesh, 16.0);          // relative tolerance 1e-12
//     FOURVEO_VERIFY_SOLID(mesh, volume, 1e-9);
//
// A macro, not a function, so that a failure ends the test function (QVERIFY returns from the
// function it is written in) instead of letting it run on with a broken mesh.
#include <fourveo/mesh/tetmesh4.h>
#include <fourveo/mesh/validate.h>

#include <QtTest>

#include <cmath>
#include <sstream>
#include <string>

namespace fourveo::test {

/// Empty when `mesh` is closed, consistently oriented, outward, has no degenerate tetrahedra and
/// no invalid indices, and its 4-volume is `volume` to a relative `tolerance`; else what is wrong.
/// Closed also means conforming: a 2-face that its two cells split differently leaves triangles
/// used by one tetrahedron only.
inline std::string solidProblems(const TetMesh4 &mesh, double volume, double tolerance = 1e-12) {
    const MeshReport r = validateMesh(mesh);
    std::ostringstream why;
    why.precision(17);
    if (!r.valid())
        why << "not a valid solid: closed " << r.closed << " (" << r.boundaryFaces << " boundary, "
            << r.nonManifoldFaces << " non-manifold faces), oriented " << r.oriented << " ("
            << r.misorientedFaces << " misoriented faces), outward " << r.outward << ", "
            << r.degenerateTets << " degenerate tetrahedra, " << r.invalidIndices
            << " invalid indices; ";
    if (!(std::abs(r.volume - volume) <= tolerance * std::abs(volume)))
        why << "4-volume " << r.volume << ", expected " << volume << " (relative tolerance "
            << tolerance << ")";
    return why.str();
}

} // namespace fourveo::test

#define FOURVEO_VERIFY_SOLID(mesh, ...)                                                            \
    do {                                                                                           \
        const std::string solidProblems_ = ::fourveo::test::solidProblems(mesh, __VA_ARGS__);      \
        QVERIFY2(solidProblems_.empty(), solidProblems_.c_str());                                  \
    } while (false)
