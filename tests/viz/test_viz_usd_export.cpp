// The .usda export: the file is read back with a small USDA parser written here (tokens,
// metadata, prims, attributes, time samples), and its contents checked against the scene:
// header metadata, one sample per frame of each topology array, consistent topology, and slices
// of hypercubes whose extents are known exactly.
#include "viz_test_util.h"

#include <fourveo/viz/usd_export.h>

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

using namespace fourveo;
using namespace fourveo::viz;
using namespace fourveo::viz::test;

namespace fs = std::filesystem;

namespace {

// ---- A small USDA reader: enough of the grammar for what the exporter writes. ----------------

struct Token {
    enum Kind { Word, String, Punct } kind = Word;
    std::string text;
};

bool isPunct(char c) {
    return std::string_view("()[]{},=").find(c) != std::string_view::npos;
}

/// Splits the text after the "#usda 1.0" line; "[]" right after a word belongs to it (a type
/// name). ':' belongs to a word when a letter follows it
/// (primvars:displayColor), and is a token of its own otherwise (the "3:" of a time sample).
std::vector<Token> tokenize(const std::string &text, bool &ok) {
    std::vector<Token> tokens;
    std::size_t i = text.find('\n');
    ok = i != std::string::npos;
    while (ok && i < text.size()) {
        const char c = text[i];
        if (std::isspace(static_cast<unsigned char>(c))) {
            ++i;
        } else if (c == '#') {
            i = text.find('\n', i);
        } else if (c == '"') {
            std::string s;
            for (++i; i < text.size() && text[i] != '"'; ++i) {
                if (text[i] == '\\' && i + 1 < text.size())
                    ++i;
                s += text[i];
            }
            ok = i < text.size();
            ++i;
            tokens.push_back({Token::String, s});
        } else if (isPunct(c) || c == ':') {
            tokens.push_back({Token::Punct, std::string(1, c)});
            ++i;
        } else {
            std::string s;
            while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i])) &&
                   !isPunct(text[i]) && text[i] != '"' &&
                   !(text[i] == ':' && (i + 1 >= text.size() ||
                                        !std::isalpha(static_cast<unsigned char>(text[i + 1])))))
                s += text[i++];
            if (text.compare(i, 2, "[]") == 0) { // an array type: int[], point3f[]
                s += "[]";
                i += 2;
            }
            tokens.push_back({Token::Word, s});
        }
    }
    return tokens;
}

struct Value {
    std::string scalar; ///< a word or a string
    bool isArray = false;
    std::vector<std::vector<double>> elements; ///< an array: numbers or tuples of numbers
    std::map<double, Value> samples;           ///< a time-sample dictionary
};

struct Attribute {
    std::string type;
    bool uniform = false;
    Value value;                           ///< the default value
    std::map<double, Value> samples;       ///< .timeSamples
    std::map<std::string, Value> metadata; ///< ( interpolation = "constant" )
};

struct Prim {
    std::string type, name;
    std::map<std::string, Attribute> attributes;
    std::vector<Prim> children;
};

struct Layer {
    std::map<std::string, Value> metadata;
    std::vector<Prim> prims;
};

class Parser {
public:
    explicit Parser(std::vector<Token> tokens)
        : m_t(std::move(tokens)) {}

    bool parse(Layer &layer) {
        if (peekIs("(") && !metadata(layer.metadata))
            return false;
        while (m_i < m_t.size()) {
            Prim prim;
            if (!primDef(prim))
                return false;
            layer.prims.push_back(std::move(prim));
        }
        return true;
    }

private:
    bool peekIs(const char *text) const { return m_i < m_t.size() && m_t[m_i].text == text; }
    bool expect(const char *text) {
        if (!peekIs(text))
            return fail(std::string("expected ") + text);
        ++m_i;
        return true;
    }
    bool fail(const std::string &what) {
        qWarning("usda parse error at token %zu ('%s'): %s", m_i,
                 m_i < m_t.size() ? m_t[m_i].text.c_str() : "end", what.c_str());
        return false;
    }
    bool next(std::string &out) {
        if (m_i >= m_t.size())
            return fail("unexpected end");
        out = m_t[m_i++].text;
        return true;
    }

    bool metadata(std::map<std::string, Value> &out) {
        if (!expect("("))
            return false;
        while (!peekIs(")")) {
            std::string key;
            Value v;
            if (!next(key) || !expect("=") || !value(v))
                return false;
            out[key] = std::move(v);
        }
        return expect(")");
    }

    bool number(const std::string &text, double &out) {
        std::istringstream in(text);
        in >> out;
        return (in && in.eof()) || fail("not a number: " + text);
    }

    bool value(Value &v) {
        if (peekIs("[")) {
            ++m_i;
            v.isArray = true;
            while (!peekIs("]")) {
                std::vector<double> element;
                if (peekIs("(")) {
                    ++m_i;
                    while (!peekIs(")")) {
                        std::string text;
                        double x = 0;
                        if (!next(text) || !number(text, x))
                            return false;
                        element.push_back(x);
                        if (peekIs(","))
                            ++m_i;
                    }
                    ++m_i;
                } else {
                    std::string text;
                    double x = 0;
                    if (!next(text) || !number(text, x))
                        return false;
                    element.push_back(x);
                }
                v.elements.push_back(std::move(element));
                if (peekIs(","))
                    ++m_i;
            }
            ++m_i;
            return true;
        }
        if (peekIs("{")) {
            ++m_i;
            while (!peekIs("}")) {
                std::string text;
                double time = 0;
                Value sample;
                if (!next(text) || !number(text, time) || !expect(":") || !value(sample))
                    return false;
                if (v.samples.count(time))
                    return fail("a time sampled twice");
                v.samples[time] = std::move(sample);
                if (peekIs(","))
                    ++m_i;
            }
            ++m_i;
            return true;
        }
        return next(v.scalar);
    }

    bool primDef(Prim &prim) {
        if (!expect("def") || !next(prim.type) || m_i >= m_t.size() ||
            m_t[m_i].kind != Token::String)
            return fail("expected def Type \"name\"");
        prim.name = m_t[m_i++].text;
        if (!expect("{"))
            return false;
        while (!peekIs("}")) {
            if (peekIs("def")) {
                Prim child;
                if (!primDef(child))
                    return false;
                prim.children.push_back(std::move(child));
                continue;
            }
            Attribute a;
            if (peekIs("uniform")) {
                a.uniform = true;
                ++m_i;
            }
            std::string name;
            if (!next(a.type) || !next(name))
                return false;
            if (peekIs("(")) { // a declaration with metadata only, its samples follow apart
                if (!metadata(a.metadata))
                    return false;
                Attribute &slot = prim.attributes[name];
                slot.type = a.type;
                slot.uniform = a.uniform;
                slot.metadata = std::move(a.metadata);
                continue;
            }
            if (!expect("="))
                return false;
            const std::string suffix = ".timeSamples";
            const bool sampled =
                name.size() > suffix.size() &&
                name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
            if (sampled)
                name.resize(name.size() - suffix.size());
            Value v;
            if (!value(v))
                return false;
            if (peekIs("(") &&
                (sampled ? !fail("metadata on .timeSamples") : !metadata(a.metadata)))
                return false;
            Attribute &slot = prim.attributes[name];
            if (slot.type.empty()) {
                slot.type = a.type;
                slot.uniform = a.uniform;
            } else if (slot.type != a.type) {
                return fail("attribute " + name + " declared with two types");
            }
            if (sampled)
                slot.samples = std::move(v.samples);
            else
                slot.value = std::move(v);
            for (auto &[k, m] : a.metadata)
                slot.metadata[k] = std::move(m);
        }
        return expect("}");
    }

    std::vector<Token> m_t;
    std::size_t m_i = 0;
};

struct UsdaFile {
    bool ok = false;
    std::string text;
    Layer layer;
};

UsdaFile parseUsda(const std::string &text) {
    UsdaFile file;
    file.text = text;
    if (text.rfind("#usda 1.0\n", 0) != 0) {
        qWarning("no #usda 1.0 line");
        return file;
    }
    bool tokensOk = false;
    std::vector<Token> tokens = tokenize(text, tokensOk);
    file.ok = tokensOk && Parser(std::move(tokens)).parse(file.layer);
    return file;
}

// ---- Scenes ------------------------------------------------------------------------------------

/// A scene like sceneFromNodes, with its own frame range and fps.
std::unique_ptr<doc::Scene> sceneWithTime(const std::string &nodes, int start, int end,
                                          double fps) {
    auto scene = std::make_unique<doc::Scene>();
    scene->setShapeSource(&shapeSource());
    const std::string text = R"({"format": "fourveo-scene", "version": 1, "time": {"start": )" +
                             std::to_string(start) + R"(, "end": )" + std::to_string(end) +
                             R"(, "fps": )" + QByteArray::number(fps).toStdString() +
                             R"(}, "activeCamera": null, "nodes": [)" + nodes + "]}";
    std::string error;
    std::vector<std::string> warnings;
    if (!doc::parseScene(text, "test.fourveo", *scene, &error, &warnings) || !warnings.empty())
        qFatal("test scene does not load: %s", error.c_str());
    return scene;
}

/// A channel keyed linearly from `a` at frame 1 to `b` at frame 2.
std::string keyed(const char *channel, double a, double b) {
    const std::string tangent = R"({"type": "linear", "x": 1, "y": )" + std::to_string(b - a) + "}";
    return std::string("\"") + channel + R"(": {"value": 0, "curve": {"weighted": false,
        "preInfinity": "constant", "postInfinity": "constant", "keys": [
        {"time": 1, "value": )" +
           std::to_string(a) + R"(, "in": )" + tangent + R"(, "out": )" + tangent + R"(},
        {"time": 2, "value": )" +
           std::to_string(b) + R"(, "in": )" + tangent + R"(, "out": )" + tangent + "}]}}";
}

UsdaFile exportFrames(const doc::Scene &scene, std::vector<int> frames,
                      const FrameGeometryOptions &geometry = {}) {
    UsdExportSettings s;
    s.frames.assign(frames.begin(), frames.end());
    s.geometry = geometry;
    s.program = "Fourveo test";
    s.source = "test \"scene\".fourveo";
    return parseUsda(formatUsda(scene, s));
}

const Prim *mesh(const UsdaFile &file, const std::string &name) {
    if (file.layer.prims.empty())
        return nullptr;
    for (const Prim &p : file.layer.prims.front().children)
        if (p.name == name)
            return &p;
    return nullptr;
}

const Value &sample(const Prim &prim, const char *attribute, double frame) {
    static const Value none;
    const auto a = prim.attributes.find(attribute);
    if (a == prim.attributes.end())
        return none;
    const auto s = a->second.samples.find(frame);
    return s == a->second.samples.end() ? none : s->second;
}

struct Box {
    std::array<double, 3> lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
};

Box bounds(const Value &points) {
    Box b;
    for (const auto &p : points.elements)
        for (std::size_t k = 0; k < 3 && k < p.size(); ++k) {
            b.lo[k] = std::min(b.lo[k], p[k]);
            b.hi[k] = std::max(b.hi[k], p[k]);
        }
    return b;
}

/// The enclosed volume by the divergence theorem, from a frame's triangles: positive when they
/// are counter-clockwise seen from outside (USD's rightHanded orientation).
double signedVolume(const Prim &prim, double frame) {
    const auto &points = sample(prim, "points", frame).elements;
    const auto &indices = sample(prim, "faceVertexIndices", frame).elements;
    double volume = 0;
    for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
        const auto &a = points.at(std::size_t(indices[t][0]));
        const auto &b = points.at(std::size_t(indices[t + 1][0]));
        const auto &c = points.at(std::size_t(indices[t + 2][0]));
        volume += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                   a[2] * (b[0] * c[1] - b[1] * c[0])) /
                  6.0;
    }
    return volume;
}

} // namespace

class VizUsdExportTest : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;

private slots:
    void theParserRejectsBrokenText() {
        // The checks below are only as good as the reader: it must fail on damaged files.
        QVERIFY(!parseUsda("#usda 1.0\ndef Xform \"World\"\n{\n").ok);
        QVERIFY(
            !parseUsda("#usda 1.0\ndef Xform \"World\" { int[] a.timeSamples = {1: [1], 1: [2]} }")
                 .ok);
        QVERIFY(!parseUsda("usda 1.0\n").ok);
        QVERIFY(!parseUsda("#usda 1.0\ndef Mesh \"M\" { color3f[] c.timeSamples = {1: [(1, 0, 0)]} "
                           "( interpolation = \"constant\" ) }")
                     .ok);
        QVERIFY(parseUsda("#usda 1.0\n(\n upAxis = \"Y\"\n)\ndef Xform \"W\" { }\n").ok);
    }

    void theHeaderHoldsTheFrameRangeFpsAndUpAxis() {
        const auto scene = sceneWithTime(hypercube(1, "cube"), 3, 7, 25);
        const UsdaFile file = exportFrames(*scene, {5, 3, 7, 4, 6});
        QVERIFY(file.ok);
        const auto &m = file.layer.metadata;
        QCOMPARE(m.at("startTimeCode").scalar, std::string("3"));
        QCOMPARE(m.at("endTimeCode").scalar, std::string("7"));
        QCOMPARE(m.at("timeCodesPerSecond").scalar, std::string("25"));
        QCOMPARE(m.at("framesPerSecond").scalar, std::string("25"));
        QCOMPARE(m.at("upAxis").scalar, std::string("Y"));
        QCOMPARE(m.at("doc").scalar, std::string("Fourveo test: test \"scene\".fourveo"));
        // One root, an Xform, and it is the default prim.
        QCOMPARE(file.layer.prims.size(), std::size_t(1));
        QCOMPARE(file.layer.prims[0].type, std::string("Xform"));
        QCOMPARE(m.at("defaultPrim").scalar, file.layer.prims[0].name);
    }

    void everyMeshHasOneSampleOfEachArrayPerFrameAndConsistentTopology() {
        // A slice, a projection and a 3D object, over frames where the slice leaves and comes
        // back (tw runs 0 → 3 over frames 1..2 and holds, so frames 2..4 show nothing).
        const auto scene =
            sceneWithTime(hypercube(1, "slice", keyed("tw", 0, 3)) + ", " +
                              hypercube(2, "proj", R"("displayMode": "projection", "tx": 5)") +
                              ", " + hypercube(3, "both", R"("displayMode": "both", "tw": 0.5)") +
                              ", " + unitCube(4, "box"),
                          1, 4, 24);
        const std::vector<int> frames{1, 2, 3, 4};
        const UsdaFile file = exportFrames(*scene, frames);
        QVERIFY(file.ok);
        const auto &meshes = file.layer.prims.at(0).children;
        QCOMPARE(meshes.size(), std::size_t(4));
        for (const Prim &p : meshes) {
            QCOMPARE(p.type, std::string("Mesh"));
            QCOMPARE(p.attributes.at("subdivisionScheme").value.scalar, std::string("none"));
            QVERIFY(p.attributes.at("subdivisionScheme").uniform);
            for (const char *a : {"points", "faceVertexCounts", "faceVertexIndices"}) {
                const Attribute &attr = p.attributes.at(a);
                QCOMPARE(attr.samples.size(), frames.size());
                for (const int f : frames)
                    QVERIFY2(attr.samples.count(f), (p.name + " " + a).c_str());
            }
            QCOMPARE(p.attributes.at("points").type, std::string("point3f[]"));
            QCOMPARE(p.attributes.at("faceVertexCounts").type, std::string("int[]"));
            QCOMPARE(p.attributes.at("faceVertexIndices").type, std::string("int[]"));
            for (const int f : frames) {
                const Value &points = sample(p, "points", f);
                const Value &counts = sample(p, "faceVertexCounts", f);
                const Value &indices = sample(p, "faceVertexIndices", f);
                double sum = 0;
                for (const auto &c : counts.elements)
                    sum += c.at(0);
                QCOMPARE(sum, double(indices.elements.size()));
                for (const auto &i : indices.elements) {
                    QVERIFY(i.at(0) >= 0);
                    QVERIFY(i.at(0) < double(points.elements.size()));
                }
                for (const auto &pt : points.elements)
                    QCOMPARE(pt.size(), std::size_t(3));
            }
        }
        // extent: the points' bounds, at the frames that have points.
        for (const Prim &p : meshes)
            for (const int f : frames) {
                const Value &points = sample(p, "points", f);
                const auto &extent = p.attributes.at("extent").samples;
                QCOMPARE(extent.count(f), std::size_t(points.elements.empty() ? 0 : 1));
                if (points.elements.empty())
                    continue;
                const Box b = bounds(points);
                QCOMPARE(extent.at(f).elements,
                         (std::vector<std::vector<double>>{{b.lo[0], b.lo[1], b.lo[2]},
                                                           {b.hi[0], b.hi[1], b.hi[2]}}));
            }
        // Frames 2..4 hold the slice 2 units and more away from the hyperplane: empty arrays.
        const Prim *slice = mesh(file, "slice");
        QVERIFY(slice);
        QVERIFY(!sample(*slice, "points", 1).elements.empty());
        for (const int f : {2, 3, 4})
            for (const char *a : {"points", "faceVertexCounts", "faceVertexIndices"}) {
                QVERIFY(sample(*slice, a, f).isArray);
                QVERIFY(sample(*slice, a, f).elements.empty());
            }
    }

    void aSizeTwoHypercubeAtWZeroSlicesToTheCubeOfVolumeEight() {
        const auto scene = sceneWithTime(hypercube(1, "cube"), 1, 1, 24);
        const UsdaFile file = exportFrames(*scene, {1});
        QVERIFY(file.ok);
        const Prim *cube = mesh(file, "cube");
        QVERIFY(cube);
        // [−1,1]³: every point on its boundary, the eight corners among them, volume 8 with
        // the faces outward. (The tetrahedra's diagonals add points on edges and faces too.)
        const Value &points = sample(*cube, "points", 1);
        int corners = 0;
        for (const auto &p : points.elements) {
            QCOMPARE(std::max({std::abs(p[0]), std::abs(p[1]), std::abs(p[2])}), 1.0);
            corners += std::abs(p[0]) == 1 && std::abs(p[1]) == 1 && std::abs(p[2]) == 1;
        }
        QCOMPARE(corners, 8);
        QVERIFY(std::abs(signedVolume(*cube, 1) - 8.0) < 1e-5);
        for (const auto &c : sample(*cube, "faceVertexCounts", 1).elements)
            QCOMPARE(c.at(0), 3.0);
    }

    void aHypercubeRotatingIntoWGivesAWiderSliceAtTheSecondFrame() {
        // rxw 0 → 45°: the square [−1,1]² of the xw plane turned by 45° meets w = 0 in
        // |x| ≤ √2, so the slice's x extent grows from 1 to √2; y and z stay ±1.
        const auto scene = sceneWithTime(hypercube(1, "cube", keyed("rxw", 0, 45)), 1, 2, 24);
        const UsdaFile file = exportFrames(*scene, {1, 2});
        QVERIFY(file.ok);
        const Prim *cube = mesh(file, "cube");
        QVERIFY(cube);
        const Box a = bounds(sample(*cube, "points", 1));
        const Box b = bounds(sample(*cube, "points", 2));
        QCOMPARE(a.hi[0], 1.0);
        QCOMPARE(a.lo[0], -1.0);
        const float root2 = std::sqrt(2.0f);
        QCOMPARE(float(b.hi[0]), root2);
        QCOMPARE(float(b.lo[0]), -root2);
        for (std::size_t k = 1; k < 3; ++k) {
            QCOMPARE(b.hi[k], 1.0);
            QCOMPARE(b.lo[k], -1.0);
        }
        QVERIFY(sample(*cube, "points", 1).elements != sample(*cube, "points", 2).elements);
        // The slice is the box of edges 2√2, 2, 2.
        QVERIFY(std::abs(signedVolume(*cube, 1) - 8.0) < 1e-5);
        QVERIFY(std::abs(signedVolume(*cube, 2) - 8.0 * std::sqrt(2.0)) < 1e-5);
    }

    void aHypercubeMovingAlongWKeepsItsSliceUntilItLeaves() {
        // tw 0 → 3: at frame 1 the cube slice, at frame 2 nothing (the hypercube spans w 2..4).
        const auto scene = sceneWithTime(hypercube(1, "cube", keyed("tw", 0, 3)), 1, 2, 24);
        const UsdaFile file = exportFrames(*scene, {1, 2});
        QVERIFY(file.ok);
        const Prim *cube = mesh(file, "cube");
        QVERIFY(cube);
        QVERIFY(std::abs(signedVolume(*cube, 1) - 8.0) < 1e-5);
        QVERIFY(sample(*cube, "points", 2).elements.empty());
        QVERIFY(sample(*cube, "faceVertexIndices", 2).elements.empty());
    }

    void objectsWithoutGeometryOrHiddenHaveNoMesh() {
        const auto scene = sceneWithTime(hypercube(1, "far", R"("tw": 5)") + ", " +
                                             hypercube(2, "hidden", R"("visibility": false)") +
                                             ", " + hypercube(3, "here"),
                                         1, 3, 24);
        const UsdaFile file = exportFrames(*scene, {1, 2, 3});
        QVERIFY(file.ok);
        const auto &meshes = file.layer.prims.at(0).children;
        QCOMPARE(meshes.size(), std::size_t(1));
        QCOMPARE(meshes[0].name, std::string("here"));
    }

    void namesAreValidUniqueIdentifiers() {
        const auto scene = sceneWithTime(
            hypercube(1, "my cube") + ", " + hypercube(2, "my-cube", R"("tx": 3)") + ", " +
                hypercube(3, "4d", R"("tx": 6)") + ", " + hypercube(4, "Würfel", R"("tx": 9)"),
            1, 1, 24);
        const UsdaFile file = exportFrames(*scene, {1});
        QVERIFY(file.ok);
        std::vector<std::string> names;
        for (const Prim &p : file.layer.prims.at(0).children)
            names.push_back(p.name);
        QCOMPARE(names, (std::vector<std::string>{"my_cube", "my_cube_2", "_4d", "W__rfel"}));
        QCOMPARE(usdIdentifier(""), std::string("_"));
    }

    void displayColorIsTheObjectsColour() {
        const auto scene =
            sceneWithTime(hypercube(1, "cube", R"("colorR": 0.25, "colorG": 0.5, "colorB": 1)") +
                              ", " + hypercube(2, "fading", R"("tx": 4, )" + keyed("colorG", 0, 1)),
                          1, 2, 24);
        const UsdaFile file = exportFrames(*scene, {1, 2});
        QVERIFY(file.ok);
        const Attribute &c = mesh(file, "cube")->attributes.at("primvars:displayColor");
        QCOMPARE(c.type, std::string("color3f[]"));
        QCOMPARE(c.value.elements, (std::vector<std::vector<double>>{{0.25, 0.5, 1}}));
        QCOMPARE(c.metadata.at("interpolation").scalar, std::string("constant"));
        // An animated colour is sampled where the object shows.
        const Attribute &f = mesh(file, "fading")->attributes.at("primvars:displayColor");
        QCOMPARE(f.type, std::string("color3f[]"));
        QCOMPARE(f.metadata.at("interpolation").scalar, std::string("constant"));
        QVERIFY(f.value.elements.empty());
        QCOMPARE(f.samples.size(), std::size_t(2));
        QCOMPARE(f.samples.at(1).elements, (std::vector<std::vector<double>>{{0.8, 0, 0.8}}));
        QCOMPARE(f.samples.at(2).elements, (std::vector<std::vector<double>>{{0.8, 1, 0.8}}));
    }

    void writeUsdaWritesTheWholeFileAndRefusesNoFrames() {
        const auto scene = sceneWithTime(hypercube(1, "cube"), 1, 2, 24);
        const std::string path = (fs::path(m_dir.path().toStdString()) / "shot.usda").string();
        UsdExportSettings s;
        s.frames = {1, 2};
        std::string error;
        QVERIFY2(writeUsda(*scene, s, path, &error), error.c_str());
        QVERIFY(!fs::exists(path + ".tmp"));
        std::ifstream in(path, std::ios::binary);
        std::ostringstream text;
        text << in.rdbuf();
        QCOMPARE(text.str(), formatUsda(*scene, s));
        QVERIFY(parseUsda(text.str()).ok);

        s.frames.clear();
        QVERIFY(!writeUsda(*scene, s, path, &error));
        QCOMPARE(error, path + ": no frames to export");
        QVERIFY(formatUsda(*scene, s).empty());
    }

    void theSameSceneGivesTheSameBytes() {
        const auto scene = sceneWithTime(hypercube(1, "cube", keyed("rxw", 0, 45)), 1, 2, 24);
        UsdExportSettings s;
        s.frames = {1, 2};
        QCOMPARE(formatUsda(*scene, s), formatUsda(*scene, s));
        s.frames = {2, 1, 2};
        UsdExportSettings sorted = s;
        sorted.frames = {1, 2};
        QCOMPARE(formatUsda(*scene, s), formatUsda(*scene, sorted));
    }
};

QTEST_GUILESS_MAIN(VizUsdExportTest)
#include "test_viz_usd_export.moc"
