#pragma once
// Shared by the document tests: a ShapeSource over fourveo_shapes_core and small helpers.
#include <fourveo/document/evaluate.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/shape_source.h>

#include <fourveo/shapes/shapes.h>

#include <QFile>
#include <QtTest>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace fourveo::doc::test {

/// "hypercube" (size) and "hypersphere" (radius, segments), as the shapes plugin offers them.
class TestShapeSource : public ShapeSource {
public:
    bool generate(const std::string &generatorId, const ShapeParameters &params, TetMesh4 &out,
                  std::string *error) const override {
        auto get = [&](const char *id, double fallback) {
            const auto it = params.find(id);
            return it == params.end() ? fallback : it->second;
        };
        try {
            if (generatorId == "hypercube") {
                out = shapes::makeHypercube(get("size", 2.0));
                return true;
            }
            if (generatorId == "hypersphere") {
                out = shapes::makeHypersphere(get("radius", 1.0), int(get("segments", 2)));
                return true;
            }
        } catch (const std::invalid_argument &e) {
            if (error)
                *error = e.what();
            return false;
        }
        if (error)
            *error = "unknown generator";
        return false;
    }
};

inline const TestShapeSource &shapeSource() {
    static const TestShapeSource source;
    return source;
}

/// A hypercube at the top level, added as one undo step; kNoNode when refused.
inline NodeId addHypercube(Scene &scene, const std::string &name = "cube") {
    auto *add =
        new AddNodeCommand(scene, NodeType::Shape4, name, kNoNode, ShapeSpec{"hypercube", {}});
    return scene.push(add) ? add->nodeId() : kNoNode;
}

inline bool near(const Mat5 &a, const Mat5 &b, double tolerance = 1e-9) {
    return (a - b).cwiseAbs().maxCoeff() <= tolerance;
}

inline QByteArray printable(const Mat5 &m) {
    QByteArray text;
    for (int r = 0; r < 5; ++r) {
        for (int c = 0; c < 5; ++c)
            text += QByteArray::number(m(r, c), 'g', 12) + ' ';
        text += '\n';
    }
    return text;
}

/// The evaluated shape `id`, or null.
inline const EvaluatedShape *findShape(const EvaluatedScene &e, NodeId id) {
    for (const EvaluatedShape &s : e.shapes)
        if (s.id == id)
            return &s;
    return nullptr;
}

/// The largest coordinate difference between two position lists of the same length.
inline double maxDistance(const std::vector<Vec4> &a, const std::vector<Vec4> &b) {
    double d = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i)
        d = std::max(d, (a[i] - b[i]).cwiseAbs().maxCoeff());
    return d;
}

/// A whole file as text; the test stops when it cannot be read.
inline std::string readText(const std::string &path) {
    QFile file(QString::fromStdString(path));
    if (!file.open(QIODevice::ReadOnly))
        qFatal("cannot read %s", path.c_str());
    return file.readAll().toStdString();
}

} // namespace fourveo::doc::test

/// The undo stack's count(), index() and cleanIndex() at once, as Krita's undo tests check them
/// after every step.
#define CHECK_STACK(stack, expectedCount, expectedIndex, expectedClean)                            \
    do {                                                                                           \
        QCOMPARE((stack)->count(), (expectedCount));                                               \
        QCOMPARE((stack)->index(), (expectedIndex));                                               \
        QCOMPARE((stack)->cleanIndex(), (expectedClean));                                          \
    } while (false)

#define FOURVEO_COMPARE_MAT5(actual, expected, tolerance)                                          \
    QVERIFY2(::fourveo::doc::test::near((actual), (expected), (tolerance)),                        \
             ::fourveo::doc::test::printable(actual) + "expected\n" +                              \
                 ::fourveo::doc::test::printable(expected))
