// Vertex selection in the viewport under GL (Viewport::setVertexMode): F9 turns it on and F8
// toggles it, a click on the cross-section selects a vertex of the cut tetrahedron under it
// (Shift adds, Ctrl takes away, empty space clears), a drag rectangle takes the vertices of the
// sections inside it, the selected vertices get markers, and the move tool ends the mode.
#include "viewport_fixture.h"

#include <fourveo/document/node.h>

using namespace fourveo;
using namespace fourveo::viewport::test;

class TestViewportVertexSelect : public QObject {
    Q_OBJECT
private slots:
    void clicksAndRectanglesSelectVerticesOfTheCrossSection() {
        Fixture f(viz::test::hypercube(1, "cube", R"("marker": false)"));
        f.grab();
        QTest::keyClick(f.window(), Qt::Key_F9);
        QVERIFY(f.view->vertexMode());
        QVERIFY(f.view->headsUpText().startsWith("select vertices"));
        const TetMesh4 &mesh = f.scene->node(1)->mesh4()->mesh();

        // A click on the front face z = 1 of the slice: a vertex of a tetrahedron of the cell
        // z = 1, the shape selected with it.
        const auto front = f.view->toWindow(Vec3(-0.6, -0.6, 1.0));
        QVERIFY(front);
        QTest::mouseClick(f.window(), Qt::LeftButton, Qt::NoModifier, front->toPoint());
        QCOMPARE(f.selection->vertexShape(), doc::NodeId(1));
        QCOMPARE(f.selection->selectedVertices().size(), std::size_t(1));
        const std::uint32_t first = f.selection->selectedVertices().front();
        QCOMPARE(mesh.positions[first].z(), 1.0);
        QCOMPARE(f.selection->selected(), std::vector<doc::NodeId>{1});
        f.grab();
        QCOMPARE(f.view->vertexMarkers().size(), std::size_t(1));

        // Shift adds the vertex under another point of the face, Ctrl takes the first away.
        const auto other = f.view->toWindow(Vec3(0.6, 0.6, 1.0));
        QVERIFY(other);
        QTest::mouseClick(f.window(), Qt::LeftButton, Qt::ShiftModifier, other->toPoint());
        QCOMPARE(f.selection->selectedVertices().size(), std::size_t(2));
        f.grab();
        QCOMPARE(f.view->vertexMarkers().size(), std::size_t(2));
        QTest::mouseClick(f.window(), Qt::LeftButton, Qt::ControlModifier, front->toPoint());
        QCOMPARE(f.selection->selectedVertices().size(), std::size_t(1));
        QVERIFY(!f.selection->isVertexSelected(first));

        // A rectangle over the whole window: every cut tetrahedron's vertices, the cells w = ±1
        // (not cut) giving none of their own.
        drag(f, Qt::LeftButton, QPointF(2, 2), QPointF(kWidth - 2, kHeight - 2), Qt::NoModifier);
        const std::vector<std::uint32_t> &all = f.selection->selectedVertices();
        QVERIFY(all.size() > 2);
        QVERIFY(all.back() < mesh.vertexCount());

        // Empty space clears the vertices; the move tool ends the mode, F8 brings it back.
        QTest::mouseClick(f.window(), Qt::LeftButton, Qt::NoModifier, QPoint(3, 3));
        QVERIFY(f.selection->selectedVertices().empty());
        QTest::keyClick(f.window(), Qt::Key_W);
        QVERIFY(!f.view->vertexMode());
        QTest::keyClick(f.window(), Qt::Key_F8);
        QVERIFY(f.view->vertexMode());
        QTest::keyClick(f.window(), Qt::Key_F8);
        QVERIFY(!f.view->vertexMode());
    }
};

QTEST_MAIN(TestViewportVertexSelect)
#include "test_viewport_vertex_select.moc"
