// The operator table and the four constructions.
#include "star_kernel.h"
#include "surface_features.h"
#include "sweep.h"
#include "text.h"

#include <fourveo/modelling/operators.h>

// The labels and descriptions are marked for the studio's catalogue (context
// fourveo::modelling); the Make 4D dialog shows them translated.
#include <fourveo/mesh/message_text.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace fourveo::modelling {

using detail::fail;
using detail::Layer;
using detail::number;
using detail::SolidBuilder;

namespace {

double extentOf(const ClosedSurface &s) {
    Vec3 lo = s.positions[0], hi = lo;
    for (const Vec3 &p : s.positions) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    return (hi - lo).norm();
}

Vec4 lift(const Vec3 &p, double w) {
    return Vec4(p.x(), p.y(), p.z(), w);
}

Layer addLayer(SolidBuilder &b, const ClosedSurface &s, double w) {
    Layer layer(s.positions.size());
    for (std::size_t v = 0; v < layer.size(); ++v)
        layer[v] = b.addVertex(lift(s.positions[v], w));
    return layer;
}

// A cap's rim is the surface itself, a ridge of the 4D solid: its edges that are not flat.
void addRimEdges(SolidBuilder &b, const detail::SurfaceFeatures &f, const Layer &layer) {
    for (const auto &e : f.rimEdges)
        b.addEdge(layer[e[0]], layer[e[1]]);
}

// The caps of prism and pyramid are the solid coned from a point of its kernel, piece by piece:
// an input of several separate solids (a chair of boxes) needs each of them star-shaped, not the
// whole.
struct CapCentres {
    std::vector<Vec3> centres; ///< per piece
    std::vector<int> pieceOf;  ///< per triangle
};

Index findRoot(std::vector<Index> &parent, Index i) {
    while (parent[i] != i)
        i = parent[i] = parent[parent[i]];
    return i;
}

std::string kernelFailure(const char *what, const std::string &piece, const ClosedSurface &s,
                          const detail::KernelPoint &k) {
    const double scale = extentOf(s);
    return std::string(what) +
           " needs a star-shaped solid for its cap (a point inside that sees every face from "
           "inside), and " +
           piece + " has none: the best point, " + detail::roughPoint(k.point, scale) +
           (k.margin > 0.0
                ? ", is only " + detail::roughNumber(k.margin, scale) + " from a face's plane"
                : ", lies " + detail::roughNumber(-k.margin, scale) + " behind a face") +
           "; spin and product with a circle take any closed mesh";
}

bool capCentres(const char *what, const ClosedSurface &s, const detail::SurfaceFeatures &f,
                CapCentres &out, std::string *error) {
    // Pieces: the triangles connected through shared vertices, so each vertex is in one piece.
    std::vector<Index> parent(s.positions.size());
    for (Index v = 0; v < parent.size(); ++v)
        parent[v] = v;
    for (const auto &t : s.triangles)
        for (int i = 1; i < 3; ++i)
            parent[findRoot(parent, t[i])] = findRoot(parent, t[0]);
    std::vector<int> pieceOfRoot(s.positions.size(), -1);
    int pieceCount = 0;
    out.pieceOf.resize(s.triangles.size());
    for (std::size_t t = 0; t < s.triangles.size(); ++t) {
        int &piece = pieceOfRoot[findRoot(parent, s.triangles[t][0])];
        if (piece < 0)
            piece = pieceCount++;
        out.pieceOf[t] = piece;
    }
    if (pieceCount == 1) {
        const detail::KernelPoint k = detail::starCentre(s, f.faceNormals);
        if (!(k.margin > 1e-7 * extentOf(s)))
            return fail(error, kernelFailure(what, "this one", s, k));
        out.centres = {k.point};
        return true;
    }
    std::vector<ClosedSurface> pieces(pieceCount);
    std::vector<std::vector<Vec3>> normals(pieceCount);
    std::vector<Index> local(s.positions.size(), Index(-1)); // index within its own piece
    for (std::size_t t = 0; t < s.triangles.size(); ++t) {
        ClosedSurface &p = pieces[out.pieceOf[t]];
        std::array<Index, 3> tri;
        for (int i = 0; i < 3; ++i) {
            const Index v = s.triangles[t][i];
            if (local[v] == Index(-1)) {
                local[v] = Index(p.positions.size());
                p.positions.push_back(s.positions[v]);
            }
            tri[i] = local[v];
        }
        p.triangles.push_back(tri);
        normals[out.pieceOf[t]].push_back(f.faceNormals[t]);
    }
    for (int i = 0; i < pieceCount; ++i) {
        ClosedSurface &p = pieces[i];
        const std::string name =
            "piece " + std::to_string(i + 1) + " of " + std::to_string(pieceCount);
        // Each piece's own volume and centroid (the surface's are for all of them together).
        double volume = 0.0;
        Vec3 moment = Vec3::Zero();
        const Vec3 origin = p.positions[0];
        for (const auto &t : p.triangles) {
            const Vec3 a = p.positions[t[0]] - origin, b = p.positions[t[1]] - origin,
                       c = p.positions[t[2]] - origin;
            const double v = a.dot(b.cross(c)) / 6.0;
            volume += v;
            moment += v * (a + b + c) / 4.0;
        }
        if (!(volume > 0.0))
            return fail(error, std::string(what) +
                                   " needs solids without hollows for its cap, and " + name +
                                   " (at " + detail::point(origin) +
                                   ") faces inward: a cavity inside another piece; spin and "
                                   "product with a circle take any closed mesh");
        p.volume = volume;
        p.centroid = origin + moment / volume;
        const detail::KernelPoint k = detail::starCentre(p, normals[i]);
        if (!(k.margin > 1e-7 * extentOf(p)))
            return fail(error, kernelFailure(what, name, p, k));
        out.centres.push_back(k.point);
    }
    return true;
}

sdk::ParameterSpec numberSpec(const char *id, const char *label, const char *description,
                              double value, double minimum, double maximum) {
    sdk::ParameterSpec p;
    p.id = id;
    p.label = label;
    p.description = description;
    p.type = sdk::ParameterType::Double;
    p.defaultValue = value;
    p.minimum = minimum;
    p.maximum = maximum;
    return p;
}

sdk::ParameterSpec segmentsSpec() {
    sdk::ParameterSpec p =
        numberSpec("segments", QT_TRANSLATE_NOOP("fourveo::modelling", "Segments"),
                   QT_TRANSLATE_NOOP("fourveo::modelling",
                                     "steps around the full turn (more: rounder, heavier)"),
                   32, 3, 4096);
    p.type = sdk::ParameterType::Int;
    return p;
}

// The plane that stays fixed; the remaining axis turns into w.
sdk::ParameterSpec planeSpec(const char *description) {
    sdk::ParameterSpec p;
    p.id = "plane";
    p.label = QT_TRANSLATE_NOOP("fourveo::modelling", "Axis plane");
    p.description = description;
    p.type = sdk::ParameterType::Choice;
    p.choices = {"xy", "yz", "zx"};
    p.defaultText = "xy";
    return p;
}

struct Turning {
    int axis; // the coordinate that turns into w: z for xy, x for yz, y for zx
    const char *plane;
};

Turning turningOf(const sdk::ResolvedParameters &params) {
    const std::string &plane = params.text("plane");
    if (plane == "yz")
        return {0, "yz"};
    if (plane == "zx")
        return {1, "zx"};
    return {2, "xy"};
}

// A revolution makes three tetrahedra per triangle and step: refuse sizes no machine can hold
// rather than fail to allocate (or crash) halfway.
constexpr double kMaxTets = 2e7;

bool checkSize(const ClosedSurface &s, int segments, std::string *error) {
    const double tets = 3.0 * double(s.triangles.size()) * segments;
    if (tets <= kMaxTets)
        return true;
    return fail(error, "segments: " + std::to_string(segments) + " steps of " +
                           std::to_string(s.triangles.size()) + " triangles would make " +
                           number(tets) + " tetrahedra, more than " + number(kMaxTets) +
                           "; use fewer segments or a lighter mesh");
}

const char *axisName(int axis) {
    return axis == 0 ? "x" : axis == 1 ? "y" : "z";
}

// The solid turned a full circle around the plane where coordinate `axis` equals `centre`:
// a vertex at signed distance rho from that plane traces (..., centre + rho cos θ, ...,
// rho sin θ). Vertices with rho = 0 stay put (one vertex for every step).
void revolve(SolidBuilder &b, const ClosedSurface &s, const detail::SurfaceFeatures &f, int axis,
             double centre, const std::vector<double> &rho, int segments, bool positiveSide) {
    const std::size_t n = s.positions.size();
    std::vector<Layer> layers(segments, Layer(n));
    for (std::size_t v = 0; v < n; ++v) {
        if (rho[v] == 0.0) {
            Vec3 p = s.positions[v];
            p[axis] = centre; // within the tolerance of the plane: exactly on it
            const Index fixed = b.addVertex(lift(p, 0.0));
            for (auto &layer : layers)
                layer[v] = fixed;
        }
    }
    for (int k = 0; k < segments; ++k) {
        // Quarter turns exactly, so a layer at a half turn lies in w = 0 like layer 0.
        double c, sn;
        if ((4 * k) % segments == 0) {
            const int quarter = 4 * k / segments;
            c = quarter == 0 ? 1.0 : quarter == 2 ? -1.0 : 0.0;
            sn = quarter == 1 ? 1.0 : quarter == 3 ? -1.0 : 0.0;
        } else {
            const double angle = 2.0 * kPi * k / segments;
            c = std::cos(angle);
            sn = std::sin(angle);
        }
        for (std::size_t v = 0; v < n; ++v) {
            if (rho[v] == 0.0)
                continue;
            Vec3 p = s.positions[v];
            p[axis] = centre + rho[v] * c;
            layers[k][v] = b.addVertex(lift(p, rho[v] * sn));
        }
    }
    std::vector<int> cells(f.regionCount);
    for (int r = 0; r < f.regionCount; ++r)
        cells[r] = b.addCell();
    // Near θ = 0 a step from layer k to k + 1 moves a point on the positive side toward +w,
    // like the prism's sweep, so the same winding is outward there (mirrored on the other side).
    for (int k = 0; k < segments; ++k)
        for (std::size_t t = 0; t < s.triangles.size(); ++t) {
            b.setCell(cells[f.region[t]]);
            b.sweep(t, layers[k], layers[(k + 1) % segments], positiveSide);
        }
    // Each corner off the axis traces a circle.
    for (std::size_t v = 0; v < n; ++v) {
        if (!f.corner[v] || rho[v] == 0.0)
            continue;
        std::vector<Index> loop;
        for (int k = 0; k < segments; ++k)
            loop.push_back(layers[k][v]);
        loop.push_back(layers[0][v]);
        b.addPolyline(loop);
    }
}

bool prism(const TriMesh3 &surface, const sdk::ResolvedParameters &params, TetMesh4 &out,
           std::string *error) {
    ClosedSurface s;
    if (!closedSurface(surface, s, error))
        return false;
    const auto f = detail::analyseSurface(s);
    CapCentres caps;
    if (!capCentres("prism", s, f, caps, error))
        return false;
    const double height = params.number("height");
    const double w0 = params.flag("centred") ? -0.5 * height : 0.0, w1 = w0 + height;

    SolidBuilder b(s);
    const Layer bottom = addLayer(b, s, w0), top = addLayer(b, s, w1);
    std::vector<Index> bottomCentre, topCentre;
    for (const Vec3 &c : caps.centres) {
        bottomCentre.push_back(b.addVertex(lift(c, w0)));
        topCentre.push_back(b.addVertex(lift(c, w1)));
    }
    // One cap cell per piece at each end.
    std::vector<int> bottomCells, topCells;
    for (std::size_t p = 0; p < caps.centres.size(); ++p) {
        bottomCells.push_back(b.addCell(true));
        topCells.push_back(b.addCell(true));
    }
    for (std::size_t t = 0; t < s.triangles.size(); ++t) {
        const int piece = caps.pieceOf[t];
        b.setCell(bottomCells[piece]);
        b.cone(bottomCentre[piece], t, bottom, true); // outward normal −w
        b.setCell(topCells[piece]);
        b.cone(topCentre[piece], t, top, false); // outward normal +w
    }
    std::vector<int> cells(f.regionCount);
    for (int r = 0; r < f.regionCount; ++r)
        cells[r] = b.addCell();
    for (std::size_t t = 0; t < s.triangles.size(); ++t) {
        b.setCell(cells[f.region[t]]);
        b.sweep(t, bottom, top, true);
    }
    addRimEdges(b, f, bottom);
    addRimEdges(b, f, top);
    for (std::size_t v = 0; v < s.positions.size(); ++v)
        if (f.corner[v])
            b.addEdge(bottom[v], top[v]);
    return b.finish("the prism", out, error);
}

bool pyramid(const TriMesh3 &surface, const sdk::ResolvedParameters &params, TetMesh4 &out,
             std::string *error) {
    ClosedSurface s;
    if (!closedSurface(surface, s, error))
        return false;
    const auto f = detail::analyseSurface(s);
    CapCentres caps;
    if (!capCentres("pyramid", s, f, caps, error))
        return false;
    const Vec3 offset(params.number("apex_x"), params.number("apex_y"), params.number("apex_z"));

    SolidBuilder b(s);
    const Layer base = addLayer(b, s, 0.0);
    std::vector<Index> baseCentre;
    for (const Vec3 &c : caps.centres)
        baseCentre.push_back(b.addVertex(lift(c, 0.0)));
    const Index apex = b.addVertex(lift(s.centroid + offset, params.number("height")));
    std::vector<int> baseCells;
    for (std::size_t p = 0; p < caps.centres.size(); ++p)
        baseCells.push_back(b.addCell(true));
    for (std::size_t t = 0; t < s.triangles.size(); ++t) {
        b.setCell(baseCells[caps.pieceOf[t]]);
        b.cone(baseCentre[caps.pieceOf[t]], t, base, true); // outward normal −w
    }
    std::vector<int> cells(f.regionCount);
    for (int r = 0; r < f.regionCount; ++r)
        cells[r] = b.addCell();
    for (std::size_t t = 0; t < s.triangles.size(); ++t) {
        b.setCell(cells[f.region[t]]);
        b.cone(apex, t, base, false);
    }
    addRimEdges(b, f, base);
    for (std::size_t v = 0; v < s.positions.size(); ++v)
        if (f.corner[v])
            b.addEdge(base[v], apex);
    return b.finish("the pyramid", out, error);
}

bool spin(const TriMesh3 &surface, const sdk::ResolvedParameters &params, TetMesh4 &out,
          std::string *error) {
    ClosedSurface s;
    if (!closedSurface(surface, s, error))
        return false;
    const Turning turning = turningOf(params);
    const int axis = turning.axis;
    const double tolerance = 1e-9 * extentOf(s);
    double lo = s.positions[0][axis], hi = lo;
    for (const Vec3 &p : s.positions) {
        lo = std::min(lo, p[axis]);
        hi = std::max(hi, p[axis]);
    }
    if (lo < -tolerance && hi > tolerance)
        return fail(error, std::string("the solid crosses the ") + turning.plane +
                               " plane, the axis of the spin: its " + axisName(axis) +
                               " runs from " + number(lo) + " to " + number(hi) +
                               "; move it to one side (touching the plane is fine)");
    // Points within the tolerance lie on the plane: they stay fixed as the solid turns.
    std::vector<double> rho(s.positions.size());
    for (std::size_t v = 0; v < rho.size(); ++v)
        rho[v] = std::abs(s.positions[v][axis]) <= tolerance ? 0.0 : s.positions[v][axis];
    if (!checkSize(s, params.integer("segments"), error))
        return false;
    const auto f = detail::analyseSurface(s);
    SolidBuilder b(s);
    revolve(b, s, f, axis, 0.0, rho, params.integer("segments"), hi > tolerance);
    return b.finish("the spin", out, error);
}

bool circleProduct(const TriMesh3 &surface, const sdk::ResolvedParameters &params, TetMesh4 &out,
                   std::string *error) {
    ClosedSurface s;
    if (!closedSurface(surface, s, error))
        return false;
    const Turning turning = turningOf(params);
    const int axis = turning.axis;
    const double radius = params.number("radius");
    const double centre = s.centroid[axis];
    double reach = 0.0; // how far the solid reaches from its centre toward the axis
    for (const Vec3 &p : s.positions)
        reach = std::max(reach, centre - p[axis]);
    if (!(radius > reach))
        return fail(error, "radius: " + number(radius) +
                               " is too small: it must exceed the solid's reach from its centre "
                               "toward the axis (" +
                               std::string(axisName(axis)) + " from " +
                               detail::roughNumber(centre, extentOf(s)) + " down to " +
                               detail::roughNumber(centre - reach, extentOf(s)) + ", " +
                               detail::roughNumber(reach, extentOf(s)) +
                               "), or the solid would cross the axis of the circle");
    std::vector<double> rho(s.positions.size());
    for (std::size_t v = 0; v < rho.size(); ++v)
        rho[v] = radius + (s.positions[v][axis] - centre);
    if (!checkSize(s, params.integer("segments"), error))
        return false;
    const auto f = detail::analyseSurface(s);
    SolidBuilder b(s);
    revolve(b, s, f, axis, centre, rho, params.integer("segments"), true);
    return b.finish("the product with a circle", out, error);
}

std::vector<Operator> makeOperators() {
    std::vector<Operator> list;

    sdk::ParameterSpec centred;
    centred.id = "centred";
    centred.label = QT_TRANSLATE_NOOP("fourveo::modelling", "Centred");
    centred.description = QT_TRANSLATE_NOOP(
        "fourveo::modelling", "from w = -height/2 to height/2 (off: from w = 0 to height)");
    centred.type = sdk::ParameterType::Bool;
    centred.defaultValue = 1.0;
    // An oblique prism (product with a slanted segment) is this prism sheared along w, which the
    // object's transform already offers (shear hxw, hyw, hzw): no second entry for it.
    list.push_back(
        {"prism",
         QT_TRANSLATE_NOOP("fourveo::modelling", "Prism (product with a segment)"),
         QT_TRANSLATE_NOOP(
             "fourveo::modelling",
             "Extrudes the solid along w: the solid × a segment. The caps need each separate "
             "piece of the solid star-shaped, without hollows."),
         {numberSpec("height", QT_TRANSLATE_NOOP("fourveo::modelling", "Height"),
                     QT_TRANSLATE_NOOP("fourveo::modelling", "length along w"), 1.0, 1e-6, 1e6),
          centred},
         &prism});
    list.push_back(
        {"pyramid",
         QT_TRANSLATE_NOOP("fourveo::modelling", "Pyramid"),
         QT_TRANSLATE_NOOP(
             "fourveo::modelling",
             "Cones the solid (at w = 0) to an apex at w = height above its centroid. The base "
             "needs each separate piece of the solid star-shaped, without hollows."),
         {numberSpec("height", QT_TRANSLATE_NOOP("fourveo::modelling", "Height"),
                     QT_TRANSLATE_NOOP("fourveo::modelling", "the apex's w"), 1.0, 1e-6, 1e6),
          numberSpec(
              "apex_x", QT_TRANSLATE_NOOP("fourveo::modelling", "Apex offset x"),
              QT_TRANSLATE_NOOP("fourveo::modelling", "the apex's x minus the solid's centroid's"),
              0.0, -1e6, 1e6),
          numberSpec(
              "apex_y", QT_TRANSLATE_NOOP("fourveo::modelling", "Apex offset y"),
              QT_TRANSLATE_NOOP("fourveo::modelling", "the apex's y minus the solid's centroid's"),
              0.0, -1e6, 1e6),
          numberSpec(
              "apex_z", QT_TRANSLATE_NOOP("fourveo::modelling", "Apex offset z"),
              QT_TRANSLATE_NOOP("fourveo::modelling", "the apex's z minus the solid's centroid's"),
              0.0, -1e6, 1e6)},
         &pyramid});
    list.push_back(
        {"spin",
         QT_TRANSLATE_NOOP("fourveo::modelling", "Spin"),
         QT_TRANSLATE_NOOP(
             "fourveo::modelling",
             "Revolves the solid a full turn around a plane through the origin; the third "
             "axis turns into w. The solid must lie on one side of the plane (it may touch "
             "it)."),
         {planeSpec(QT_TRANSLATE_NOOP(
              "fourveo::modelling", "the fixed plane: xy turns z into w, yz turns x, zx turns y")),
          segmentsSpec()},
         &spin});
    list.push_back(
        {"circle_product",
         QT_TRANSLATE_NOOP("fourveo::modelling", "Product with a circle"),
         QT_TRANSLATE_NOOP(
             "fourveo::modelling",
             "The solid × a circle: the solid revolved around a plane at distance radius "
             "from its centroid (a ball gives a spheritorus), centred on the solid."),
         {numberSpec("radius", QT_TRANSLATE_NOOP("fourveo::modelling", "Radius"),
                     QT_TRANSLATE_NOOP("fourveo::modelling",
                                       "from the solid's centroid to the axis plane"),
                     2.0, 1e-6, 1e6),
          planeSpec(QT_TRANSLATE_NOOP(
              "fourveo::modelling",
              "the plane of the axis: xy turns z into w, yz turns x, zx turns y")),
          segmentsSpec()},
         &circleProduct});
    return list;
}

} // namespace

const std::vector<Operator> &operators() {
    static const std::vector<Operator> list = makeOperators();
    return list;
}

const Operator *findOperator(std::string_view id) {
    for (const auto &op : operators())
        if (op.id == id)
            return &op;
    return nullptr;
}

bool applyOperator(const Operator &op, const TriMesh3 &surface, const sdk::ParameterValues &values,
                   TetMesh4 &out, std::string *error) {
    sdk::ResolvedParameters resolved;
    if (!sdk::resolveParameters(op.parameters, values, resolved, error))
        return false;
    return op.apply(surface, resolved, out, error);
}

} // namespace fourveo::modelling
