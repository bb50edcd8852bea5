#pragma once
// Shared by the viewport tests: a viewport on its own at a fixed size and camera, colour
// comparisons of read-back pixels, and mouse drags sent to its render window.
#include "viz_test_util.h"

#include <fourveo/document/scene.h>
#include <fourveo/document/selection_model.h>
#include <fourveo/viewport/viewport.h>

#include <QColor>
#include <QCoreApplication>
#include <QImage>
#include <QMouseEvent>
#include <QVector3D>
#include <QWindow>
#include <QtTest>

#include <cmath>
#include <memory>
#include <string>

namespace fourveo::viewport::test {

constexpr int kWidth = 400, kHeight = 300;

/// A viewport on its own, shown at a fixed size, looking at the origin of the 3D world, without
/// the ground grid (so what is not an object is background).
struct Fixture {
    std::unique_ptr<doc::Scene> scene;
    std::unique_ptr<doc::SelectionModel> selection;
    std::unique_ptr<viewport::Viewport> view;

    explicit Fixture(const std::string &nodes) {
        scene = viz::test::sceneFromNodes(nodes);
        scene->setCurrentFrame(1);
        selection = std::make_unique<doc::SelectionModel>(*scene);
        view = std::make_unique<viewport::Viewport>(*scene, *selection);
        view->resize(kWidth, kHeight + 30);
        view->show();
        if (!QTest::qWaitForWindowExposed(view->renderWindow()))
            qFatal("the viewport's window is not exposed");
        viz::Camera3 camera;
        camera.target = Vec3::Zero();
        camera.distance = 9.0;
        camera.yawDegrees = 30;
        camera.pitchDegrees = 20;
        view->setCamera(camera);
        view->setGridVisible(false);
        view->syncNow();
    }
    QImage grab() {
        view->syncNow();
        return view->captureShowingChanges();
    }
    QWindow *window() const { return view->renderWindow(); }
};

/// The hue of a pixel: its colour as a unit vector (shading scales it, the hue stays).
inline QVector3D hue(QRgb p) {
    return QVector3D(float(qRed(p)), float(qGreen(p)), float(qBlue(p))).normalized();
}

inline float hueDistance(QRgb p, const QColor &c) {
    return (hue(p) - QVector3D(float(c.redF()), float(c.greenF()), float(c.blueF())).normalized())
        .length();
}

inline bool sameRgb(QRgb a, QRgb b, int tolerance = 3) {
    return std::abs(qRed(a) - qRed(b)) <= tolerance &&
           std::abs(qGreen(a) - qGreen(b)) <= tolerance &&
           std::abs(qBlue(a) - qBlue(b)) <= tolerance;
}

/// Drags with `button` from `from` to `to` on the viewport's window in five moves, with
/// `modifiers` held.
inline void drag(Fixture &f, Qt::MouseButton button, QPointF from, QPointF to,
                 Qt::KeyboardModifiers modifiers) {
    QTest::mousePress(f.window(), button, modifiers, from.toPoint());
    for (int i = 1; i <= 5; ++i) {
        QMouseEvent move(QEvent::MouseMove, from + (to - from) * (i / 5.0),
                         f.window()->mapToGlobal(from + (to - from) * (i / 5.0)), Qt::NoButton,
                         button, modifiers);
        QCoreApplication::sendEvent(f.window(), &move);
    }
    QTest::mouseRelease(f.window(), button, modifiers, to.toPoint());
}

inline void dragHandle(Fixture &f, QPointF from, QPointF to, Qt::KeyboardModifiers modifiers) {
    drag(f, Qt::LeftButton, from, to, modifiers);
}

/// Selects node 1, takes `tool` and draws: the handles as the viewport shows them then.
inline const viz::HandleSet &handlesOfNode1(Fixture &f, viz::Tool tool) {
    f.selection->setSelection({1});
    f.view->setTool(tool);
    f.grab();
    return f.view->handles();
}

inline const std::string kTealCube = viz::test::hypercube(
    1, "cube", R"("colorR": 0.1, "colorG": 0.7, "colorB": 0.6, "marker": false)");

} // namespace fourveo::viewport::test
