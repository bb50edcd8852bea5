// The p,q-duoprism: a p-gon in xy times a q-gon in zw, built as faces and cells for the shared
// convex-polytope tetrahedraliser.
#include "arguments.h"
#include "convex_polytope.h"

#include <fourveo/math/types.h>
#include <fourveo/shapes/polytopes.h>

#include <cmath>

namespace fourveo::shapes {

TetMesh4 makeDuoprism(int p, int q, double radiusP, double radiusQ) {
    const char *function = "makeDuoprism";
    detail::requireRange(function, "p", p, 3, kMaxDuoprismSides);
    detail::requireRange(function, "q", q, 3, kMaxDuoprismSides);
    detail::requirePositive(function, "radiusP", radiusP);
    detail::requirePositive(function, "radiusQ", radiusQ);

    const auto up = static_cast<Index>(p), uq = static_cast<Index>(q);
    auto vertex = [uq](Index i, Index j) { return i * uq + j; };
    Polytope4 polytope;
    polytope.vertices.reserve(std::size_t(up) * uq);
    for (Index i = 0; i < up; ++i) {
        const double a = 2.0 * kPi * i / p;
        for (Index j = 0; j < uq; ++j) {
            const double b = 2.0 * kPi * j / q;
            polytope.vertices.emplace_back(radiusP * std::cos(a), radiusP * std::sin(a),
                                           radiusQ * std::cos(b), radiusQ * std::sin(b));
        }
    }

    // The faces are known by construction, so they are listed directly (detail::addFace
    // searches the faces linearly, which is quadratic in the p·q squares). Square (i, j) is
    // edge i of the p-gon times edge j of the q-gon; then the q copies of the p-gon (one per
    // q-gon vertex j), then the p copies of the q-gon.
    auto square = [uq](Index i, Index j) { return i * uq + j; };
    const Index pGonBase = up * uq, qGonBase = pGonBase + uq;
    polytope.faces.reserve(std::size_t(up) * uq + up + uq);
    for (Index i = 0; i < up; ++i) {
        for (Index j = 0; j < uq; ++j) {
            const Index i1 = (i + 1) % up, j1 = (j + 1) % uq;
            polytope.faces.push_back({vertex(i, j), vertex(i1, j), vertex(i1, j1), vertex(i, j1)});
        }
    }
    for (Index j = 0; j < uq; ++j) {
        std::vector<Index> loop;
        for (Index i = 0; i < up; ++i)
            loop.push_back(vertex(i, j));
        polytope.faces.push_back(std::move(loop));
    }
    for (Index i = 0; i < up; ++i) {
        std::vector<Index> loop;
        for (Index j = 0; j < uq; ++j)
            loop.push_back(vertex(i, j));
        polytope.faces.push_back(std::move(loop));
    }

    // Cells: the p q-gonal prisms (edge i of the p-gon times the q-gon), then the q p-gonal
    // prisms (the p-gon times edge j of the q-gon).
    for (Index i = 0; i < up; ++i) {
        std::vector<Index> cell{qGonBase + i, qGonBase + (i + 1) % up};
        for (Index j = 0; j < uq; ++j)
            cell.push_back(square(i, j));
        polytope.cells.push_back(std::move(cell));
    }
    for (Index j = 0; j < uq; ++j) {
        std::vector<Index> cell{pGonBase + j, pGonBase + (j + 1) % uq};
        for (Index i = 0; i < up; ++i)
            cell.push_back(square(i, j));
        polytope.cells.push_back(std::move(cell));
    }
    return detail::tetrahedralise(polytope, function);
}

} // namespace fourveo::shapes
