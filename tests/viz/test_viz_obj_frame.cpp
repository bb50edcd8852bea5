// OBJ frames: header comment, one `o` group per object with geometry, materials, names.
#include "viz_test_util.h"

#include <fourveo/document/evaluate.h>
#include <fourveo/viz/frame_geometry.h>
#include <fourveo/viz/obj_frame.h>
#include <fourveo/viz/sequence_path.h>

#include <QtTest>

#include <sstream>

using namespace fourveo;
using namespace fourveo::viz;
using namespace fourveo::viz::test;

namespace {

std::vector<std::string> lines(const std::string &text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line))
        out.push_back(line);
    return out;
}

std::vector<std::string> linesStartingWith(const std::string &text, const std::string &prefix) {
    std::vector<std::string> out;
    for (const auto &l : lines(text))
        if (l.rfind(prefix, 0) == 0)
            out.push_back(l);
    return out;
}

ObjFrameSettings settings() {
    ObjFrameSettings s;
    s.program = "Fourveo test";
    s.source = "test.fourveo";
    s.view = "slice at view w = 0";
    s.materialLibrary = "shot.mtl";
    return s;
}

struct Frame {
    doc::EvaluatedScene evaluated;
    FrameGeometry geometry;
    std::string text;
};

Frame frameText(const doc::Scene &scene, double frame, const ObjNames &names,
                const MaterialLibrary &materials, const ObjFrameSettings &s = settings()) {
    Frame f;
    f.evaluated = doc::evaluate(scene, frame);
    f.geometry = computeFrameGeometry(f.evaluated);
    appendObjFrame(f.text, scene, f.evaluated, f.geometry, names, materials, s);
    return f;
}

} // namespace

class VizObjFrameTest : public QObject {
    Q_OBJECT

private slots:
    void oneGroupPerObjectWithItsMaterial() {
        const auto scene =
            sceneFromNodes(hypercube(1, "cube", R"("colorR": 1, "colorG": 0.25, "colorB": 0)") +
                           ", " + unitCube(2, "box", R"("colorR": 0.5)"));
        const ObjNames names(*scene);
        MaterialLibrary materials;
        materials.add(doc::evaluate(*scene, 1), names);
        const Frame f = frameText(*scene, 1, names, materials);
        QCOMPARE(linesStartingWith(f.text, "o "), (std::vector<std::string>{"o cube", "o box"}));
        QCOMPARE(linesStartingWith(f.text, "usemtl "),
                 (std::vector<std::string>{"usemtl cube", "usemtl box"}));
        QCOMPARE(linesStartingWith(f.text, "mtllib "), std::vector<std::string>{"mtllib shot.mtl"});
        // Indices run on across groups: the box's first face refers past the cube's vertices.
        const std::size_t cubeVertices = f.geometry.objects[0].mesh.positions.size();
        QCOMPARE(linesStartingWith(f.text, "v ").size(), cubeVertices + 8);
        const auto faces = linesStartingWith(f.text, "f ");
        QCOMPARE(faces.size(), f.geometry.objects[0].mesh.triangles.size() + 12);
        const std::string firstBoxFace = faces[f.geometry.objects[0].mesh.triangles.size()];
        QCOMPARE(std::stoul(firstBoxFace.substr(2)), cubeVertices + 1);

        const std::string mtl = materials.format("materials");
        QCOMPARE(mtl, std::string("# materials\n\nnewmtl cube\nKd 1 0.25 0\nd 1\n\n"
                                  "newmtl box\nKd 0.5 0.8 0.8\nd 1\n"));
    }

    void headerRecordsProgramFrameCameraAndEachTransform() {
        const std::string group =
            R"({"id": 1, "name": "rig", "type": "group", "parent": null, "attributes": {"tw": 0.25}})";
        const std::string camera = R"({"id": 4, "name": "cam", "type": "camera4", "parent": null,
            "attributes": {"tw": 1, "eyeDistance": 3}})";
        const auto scene = sceneFromNodes(
            group + ", " + hypercube(2, "cube", R"("rxw": 30, "sx": 2, "hxy": 0.5)", 1) + ", " +
                unitCube(3, "box", R"("ty": -1.5)") + ", " + camera,
            "4");
        const ObjNames names(*scene);
        MaterialLibrary materials;
        const Frame f = frameText(*scene, 7, names, materials);
        const auto header = linesStartingWith(f.text, "#");
        const std::vector<std::string> expected{
            "# Fourveo test",
            "# source: test.fourveo",
            "# frame: 7",
            "# camera: cam: from 0,0,0,4 to 0,0,0,1 up 0,1,0,0 over 0,0,1,0, eye distance 3",
            "# view: slice at view w = 0",
            "# group rig: translate 0,0,0,0.25 rotate xy=0,xz=0,xw=0,yz=0,yw=0,zw=0 scale 1,1,1,1 "
            "shear xy=0,xz=0,xw=0,yz=0,yw=0,zw=0",
            "#   object cube (4D, slice): translate 0,0,0,0 rotate xy=0,xz=0,xw=30,yz=0,yw=0,zw=0 "
            "scale 2,1,1,1 shear xy=0.5,xz=0,xw=0,yz=0,yw=0,zw=0",
            "# object box (3D): translate 0,-1.5,0 rotate xy=0,xz=0,yz=0 scale 1,1,1"};
        QCOMPARE(header, expected);
    }

    void anEmptyFrameIsHeaderAndMtllibOnly() {
        const auto scene = sceneFromNodes(hypercube(1, "cube", R"("tw": 5)"));
        const ObjNames names(*scene);
        MaterialLibrary materials;
        materials.add(doc::evaluate(*scene, 1), names);
        const Frame f = frameText(*scene, 1, names, materials);
        for (const auto &l : lines(f.text))
            QVERIFY2(l.rfind("#", 0) == 0 || l == "mtllib shot.mtl", l.c_str());
        QVERIFY(f.text.find("object cube (4D, slice, nothing at this frame)") != std::string::npos);
        QVERIFY(f.text.back() == '\n');
    }

    void withoutALibraryThereIsNoMtllibNorUsemtl() {
        const auto scene = sceneFromNodes(hypercube(1, "cube"));
        const ObjNames names(*scene);
        MaterialLibrary materials;
        materials.add(doc::evaluate(*scene, 1), names);
        ObjFrameSettings s = settings();
        s.materialLibrary.clear();
        const Frame f = frameText(*scene, 1, names, materials, s);
        QVERIFY(linesStartingWith(f.text, "mtllib").empty());
        QVERIFY(linesStartingWith(f.text, "usemtl").empty());
        QCOMPARE(linesStartingWith(f.text, "o ").size(), std::size_t(1));
    }

    void anAnimatedColourGetsOneMaterialPerColour() {
        const std::string key = R"({"type": "stepped", "x": 1, "y": 0})";
        const auto scene = sceneFromNodes(hypercube(
            1, "cube",
            R"("colorR": {"value": 1, "curve": {"weighted": false, "preInfinity": "constant",
                "postInfinity": "constant", "keys": [{"time": 1, "value": 1, "in": )" +
                key + R"(, "out": )" + key + R"(}, {"time": 5, "value": 0, "in": )" + key +
                R"(, "out": )" + key + "}]}}"));
        const ObjNames names(*scene);
        MaterialLibrary materials;
        for (int frame = 1; frame <= 10; ++frame)
            materials.add(doc::evaluate(*scene, frame), names);
        QCOMPARE(materials.size(), std::size_t(2));
        QCOMPARE(linesStartingWith(frameText(*scene, 1, names, materials).text, "usemtl"),
                 std::vector<std::string>{"usemtl cube"});
        QCOMPARE(linesStartingWith(frameText(*scene, 6, names, materials).text, "usemtl"),
                 std::vector<std::string>{"usemtl cube_2"});
        QVERIFY(materials.format({}).find("newmtl cube_2\nKd 0 0.8 0.8\n") != std::string::npos);
    }

    void namesAreSanitisedAndUnique() {
        const auto scene =
            sceneFromNodes(hypercube(1, "my cube") + ", " + hypercube(2, "my cube") + ", " +
                           hypercube(3, "my_cube_2") + ", " + unitCube(4, "tab\there"));
        const ObjNames names(*scene);
        QCOMPARE(names.name(1), std::string("my_cube"));
        QCOMPARE(names.name(2), std::string("my_cube_2"));
        QCOMPARE(names.name(3), std::string("my_cube_2_3"));
        QCOMPARE(names.name(4), std::string("tab_here"));
        QCOMPARE(names.name(99), std::string("node99"));
    }

    void sameFrameSameBytes() {
        const auto scene = sceneFromNodes(hypercube(1, "cube", R"("rxw": 17, "tw": 0.2)") + ", " +
                                          unitCube(2, "box"));
        const ObjNames names(*scene);
        MaterialLibrary materials;
        materials.add(doc::evaluate(*scene, 3), names);
        QCOMPARE(frameText(*scene, 3, names, materials).text,
                 frameText(*scene, 3, names, materials).text);
    }

    void sequencePathsPadGrowAndKeepTheSign() {
        SequencePattern p;
        std::string error;
        QVERIFY(SequencePattern::parse("out/shot.####.obj", p, &error));
        QVERIFY(p.hasFrameNumber());
        QCOMPARE(p.path(12), std::string("out/shot.0012.obj"));
        QCOMPARE(p.path(0), std::string("out/shot.0000.obj"));
        QCOMPARE(p.path(12345), std::string("out/shot.12345.obj"));
        QCOMPARE(p.path(-1), std::string("out/shot.-001.obj"));
        QCOMPARE(p.path(-12345), std::string("out/shot.-12345.obj"));
        QCOMPARE(p.materialLibraryPath(), std::string("out/shot.mtl"));
        QCOMPARE(p.materialLibraryName(), std::string("shot.mtl"));
        QCOMPARE(p.folder(), std::string("out/"));

        QVERIFY(SequencePattern::parse("f_##_v2.obj", p, &error));
        QCOMPARE(p.path(7), std::string("f_07_v2.obj"));
        QCOMPARE(p.materialLibraryName(), std::string("f_v2.mtl"));
        QVERIFY(SequencePattern::parse("/a/##.obj", p, &error));
        QCOMPARE(p.materialLibraryPath(), std::string("/a/materials.mtl"));
        QVERIFY(SequencePattern::parse("single.obj", p, &error));
        QVERIFY(!p.hasFrameNumber());
        QCOMPARE(p.path(5), std::string("single.obj"));
        QCOMPARE(p.materialLibraryName(), std::string("single.mtl"));
        QVERIFY(SequencePattern::parse("dir#1/x.#.obj", p, &error)); // '#' in folders is text
        QCOMPARE(p.path(3), std::string("dir#1/x.3.obj"));
    }
    void subFramePathsAddThreeDecimalsAfterThePaddedWholeFrame() {
        SequencePattern p;
        std::string error;
        QVERIFY(SequencePattern::parse("out/shot.####.obj", p, &error));
        QCOMPARE(p.path(12.25), std::string("out/shot.0012.250.obj"));
        QCOMPARE(p.path(12.0), std::string("out/shot.0012.obj")); // whole frames keep their name
        QCOMPARE(p.path(0.001), std::string("out/shot.0000.001.obj"));
        QCOMPARE(p.path(-0.5), std::string("out/shot.-000.500.obj"));
        QCOMPARE(p.path(-1.75), std::string("out/shot.-001.750.obj"));
        QCOMPARE(p.path(12345.5), std::string("out/shot.12345.500.obj"));
        // A sequence with sub-frames names its whole frames with decimals too, so that its
        // files sort by time.
        QCOMPARE(p.path(12.0, true), std::string("out/shot.0012.000.obj"));
        QVERIFY(p.path(12.0, true) < p.path(12.25, true) &&
                p.path(12.25, true) < p.path(12.75, true) &&
                p.path(12.75, true) < p.path(13.0, true));
    }

    void sequencePatternsWithTwoRunsOrNoFileAreRefused() {
        SequencePattern p;
        std::string error;
        QVERIFY(!SequencePattern::parse("a.##.b.##.obj", p, &error));
        QVERIFY2(error.find("more than one run of '#'") != std::string::npos, error.c_str());
        QVERIFY(!SequencePattern::parse("out/", p, &error));
        QVERIFY2(error.find("names a folder") != std::string::npos, error.c_str());
    }
};

QTEST_GUILESS_MAIN(VizObjFrameTest)
#include "test_viz_obj_frame.moc"
