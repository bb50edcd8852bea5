// fourveo-cli pose: the posed mesh of a skinned shape (the version-2 fixture of the document
// tests: a pentachoron bound to a hip and a knee joint, the knee keyed from rxy 0 at frame 1 to
// 90 at frame 10) checked vertex by vertex against the joints' transforms; the same skin
// following a two-bone IK handle; an unskinned shape under its world matrix; and the refusals.
#include "cli_test_util.h"

#include <fourveo/math/transform.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <cmath>

using fourveo::Mat5;
using fourveo::Plane;
using fourveo::PlaneAngles;
using fourveo::Vec4;
using fourveo::cli::test::cli;
using fourveo::cli::test::readAll;
using fourveo::cli::test::Run;
using fourveo::cli::test::writeText;

namespace {

const QString kFixture =
    QStringLiteral(FOURVEO_SOURCE_DIR "/tests/document/fixtures/scene-v2.fourveo");

/// The `v` lines of 4DO text.
std::vector<Vec4> vertices(const QByteArray &text) {
    std::vector<Vec4> out;
    for (const QByteArray &line : text.split('\n')) {
        const QList<QByteArray> words = line.simplified().split(' ');
        if (words.size() == 5 && words[0] == "v")
            out.emplace_back(words[1].toDouble(), words[2].toDouble(), words[3].toDouble(),
                             words[4].toDouble());
    }
    return out;
}

Mat5 translation(const Vec4 &t) {
    Mat5 m = Mat5::Identity();
    m.topRightCorner<4, 1>() = t;
    return m;
}

Mat5 rotation(Plane plane, double degrees) {
    PlaneAngles angles{};
    angles[int(plane)] = degrees * M_PI / 180.0;
    Mat5 m = Mat5::Identity();
    m.topLeftCorner<4, 4>() = fourveo::rotationMatrix(angles);
    return m;
}

Vec4 apply(const Mat5 &m, const Vec4 &p) {
    return m.topLeftCorner<4, 4>() * p + m.topRightCorner<4, 1>();
}

QByteArray printable(const Vec4 &v) {
    return QByteArray::number(v[0], 'g', 12) + " " + QByteArray::number(v[1], 'g', 12) + " " +
           QByteArray::number(v[2], 'g', 12) + " " + QByteArray::number(v[3], 'g', 12);
}

} // namespace

class PoseTest : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;
    std::vector<Vec4> m_rest; ///< the fixture's mesh in its own space

private slots:
    void initTestCase() {
        QVERIFY(m_dir.isValid());
        const QJsonObject scene = QJsonDocument::fromJson(readAll(kFixture)).object();
        const QJsonObject leg = scene.value("nodes").toArray().at(0).toObject();
        m_rest = vertices(leg.value("mesh4").toString().toUtf8());
        QCOMPARE(m_rest.size(), std::size_t(5));
    }

    void aSkinnedShapeIsWrittenDeformedInWorldSpace() {
        const QString posed = m_dir.filePath("posed.4do");
        const Run run = cli({"pose", kFixture, "--node", "leg", "--frame", "10", "-o", posed});
        QVERIFY2(run.exitCode == 0, qPrintable(run.err));
        QVERIFY2(run.out.contains("wrote " + posed +
                                  ": 5 vertices, 5 tetrahedra, skinned by 2 "
                                  "joints, frame 10"),
                 qPrintable(run.out));
        const std::vector<Vec4> out = vertices(readAll(posed));
        QCOMPARE(out.size(), m_rest.size());
        // The skin's bind: the shape at tx 0.5; hip at the origin with an orient of 15° in xz,
        // knee one unit up from it. At frame 10 the knee has turned 90° in xy; the hip is still.
        const Mat5 geomBind = translation(Vec4(0.5, 0, 0, 0));
        const Mat5 hip = rotation(Plane::XZ, 15.0);
        const Mat5 kneeBind = hip * translation(Vec4(0, 1, 0, 0));
        const Mat5 knee = kneeBind * rotation(Plane::XY, 90.0);
        const Mat5 kneeSkinning = knee * fourveo::inverseAffine(kneeBind);
        for (std::size_t v = 0; v < out.size(); ++v) {
            const Vec4 bound = apply(geomBind, m_rest[v]);
            // Weights of the fixture: vertices 0, 1, 4 wholly to the hip, 3 to the knee, 2 to
            // the knee by 0.75 and the hip by 0.25 (linear blend).
            Vec4 expected = bound;
            if (v == 3)
                expected = apply(kneeSkinning, bound);
            if (v == 2)
                expected = 0.75 * apply(kneeSkinning, bound) + 0.25 * bound;
            QVERIFY2((out[v] - expected).cwiseAbs().maxCoeff() <= 1e-9,
                     "vertex " + QByteArray::number(qulonglong(v)) + ": " + printable(out[v]) +
                         " expected " + printable(expected));
        }
        QVERIFY((out[3] - apply(geomBind, m_rest[3])).norm() > 0.5);

        // At the bind pose (frame 1) the posed mesh is the rest mesh under the bind matrix.
        const Run rest = cli({"pose", kFixture, "--node", "#1", "--frame", "1", "-o", posed});
        QVERIFY2(rest.exitCode == 0, qPrintable(rest.err));
        const std::vector<Vec4> atBind = vertices(readAll(posed));
        for (std::size_t v = 0; v < atBind.size(); ++v)
            QVERIFY((atBind[v] - apply(geomBind, m_rest[v])).cwiseAbs().maxCoeff() <= 1e-12);
    }

    void aShapeWithoutASkinIsItsMeshUnderItsWorldMatrix() {
        QJsonObject scene = QJsonDocument::fromJson(readAll(kFixture)).object();
        QJsonArray nodes = scene.value("nodes").toArray();
        QJsonObject leg = nodes.at(0).toObject();
        leg.remove("skin");
        leg.insert("attributes", QJsonObject{{"tx", 0.5}, {"rxy", 90}, {"sw", 2}});
        nodes.replace(0, leg);
        scene.insert("nodes", nodes);
        const QString path = m_dir.filePath("unskinned.fourveo");
        writeText(path, QJsonDocument(scene).toJson());
        const QString posed = m_dir.filePath("unskinned.4do");
        const Run run = cli({"pose", path, "--node", "leg", "--frame", "3", "-o", posed});
        QVERIFY2(run.exitCode == 0, qPrintable(run.err));
        QVERIFY2(run.out.contains("no skin: its world matrix"), qPrintable(run.out));
        const std::vector<Vec4> out = vertices(readAll(posed));
        QCOMPARE(out.size(), m_rest.size());
        Mat5 scale = Mat5::Identity();
        scale(3, 3) = 2.0;
        const Mat5 world = translation(Vec4(0.5, 0, 0, 0)) * rotation(Plane::XY, 90.0) * scale;
        for (std::size_t v = 0; v < out.size(); ++v)
            QVERIFY2((out[v] - apply(world, m_rest[v])).cwiseAbs().maxCoeff() <= 1e-9,
                     printable(out[v]));
    }

    void aSkinnedShapeFollowsAnIkHandle() {
        // The fixture with an ankle under the knee and an IK handle on hip → knee → ankle whose
        // goal pulls the ankle away from the FK pose (frame 1: the knee is at rxy 0).
        QJsonObject scene = QJsonDocument::fromJson(readAll(kFixture)).object();
        QJsonArray nodes = scene.value("nodes").toArray();
        nodes.append(QJsonObject{{"id", 5},
                                 {"name", "ankle"},
                                 {"type", "joint4"},
                                 {"parent", 3},
                                 {"attributes", QJsonObject{{"ty", 1}}}});
        auto withHandle = [&](double blend) {
            QJsonArray all = nodes;
            all.append(QJsonObject{
                {"id", 6},
                {"name", "legIk"},
                {"type", "ikHandle4"},
                {"parent", QJsonValue::Null},
                {"attributes",
                 QJsonObject{{"tx", 0.8}, {"ty", 1.1}, {"tw", 0.6}, {"ikBlend", blend}}},
                {"ik", QJsonObject{{"root", 2}, {"end", 5}}}});
            QJsonObject copy = scene;
            copy.insert("nodes", all);
            const QString path = m_dir.filePath(QString("ik-%1.fourveo").arg(blend));
            writeText(path, QJsonDocument(copy).toJson());
            const QString posed = m_dir.filePath(QString("ik-%1.4do").arg(blend));
            const Run run = cli({"pose", path, "--node", "leg", "--frame", "1", "-o", posed});
            if (run.exitCode != 0)
                qFatal("pose: %s", qPrintable(run.err));
            return vertices(readAll(posed));
        };
        const std::vector<Vec4> ik = withHandle(1.0), fk = withHandle(0.0);
        QCOMPARE(ik.size(), m_rest.size());
        QCOMPARE(fk.size(), m_rest.size());
        // Blend 0 is the FK pose, here the bind pose: the rest mesh under the bind matrix.
        const Mat5 geomBind = translation(Vec4(0.5, 0, 0, 0));
        for (std::size_t v = 0; v < fk.size(); ++v)
            QVERIFY((fk[v] - apply(geomBind, m_rest[v])).cwiseAbs().maxCoeff() <= 1e-12);
        // The IK pose moves the mesh; the vertices wholly on the hip (0, 1, 4) move rigidly.
        double moved = 0.0;
        for (std::size_t v = 0; v < ik.size(); ++v)
            moved = std::max(moved, (ik[v] - fk[v]).norm());
        QVERIFY2(moved > 0.1, qPrintable(QString::number(moved)));
        for (const auto &[a, b] : {std::pair{0, 1}, std::pair{0, 4}, std::pair{1, 4}})
            QVERIFY(std::abs((ik[a] - ik[b]).norm() - (fk[a] - fk[b]).norm()) <= 1e-9);
    }

    void refusalsExitNonZeroWithAMessage() {
        const QString posed = m_dir.filePath("never.4do");
        const Run unknown = cli({"pose", kFixture, "--node", "nope", "--frame", "1", "-o", posed});
        QCOMPARE(unknown.exitCode, 2);
        QVERIFY2(unknown.err.contains("pose: no node named 'nope'"), qPrintable(unknown.err));
        const Run joint = cli({"pose", kFixture, "--node", "hip", "--frame", "1", "-o", posed});
        QCOMPARE(joint.exitCode, 2);
        QVERIFY2(joint.err.contains("pose: hip is a joint4, not a 4D shape (shape4)"),
                 qPrintable(joint.err));
        const Run group = cli({"pose", kFixture, "--node", "props", "--frame", "1", "-o", posed});
        QCOMPARE(group.exitCode, 2);
        QVERIFY2(group.err.contains("props is a group"), qPrintable(group.err));
        const Run frame = cli({"pose", kFixture, "--node", "leg", "--frame", "ten", "-o", posed});
        QCOMPARE(frame.exitCode, 2);
        QVERIFY2(frame.err.contains("pose: --frame: expected a number, got 'ten'"),
                 qPrintable(frame.err));
        const Run missing = cli({"pose", kFixture, "--node", "leg", "-o", posed});
        QCOMPARE(missing.exitCode, 2);
        const Run unreadable = cli({"pose", m_dir.filePath("absent.fourveo"), "--node", "leg",
                                    "--frame", "1", "-o", posed});
        QCOMPARE(unreadable.exitCode, 3);
        QVERIFY(!QFile::exists(posed));
        const Run help = cli({"pose", "--help"});
        QCOMPARE(help.exitCode, 0);
        QVERIFY(help.out.contains("Usage: fourveo-cli pose SCENE.fourveo --node NAME --frame F"));
    }
};

QTEST_GUILESS_MAIN(PoseTest)
#include "pose_test.moc"
