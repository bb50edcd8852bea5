// The viewport's 3D orbit camera and its navigation: matrices, pixel rays and screen positions
// agree; tumble, track and dolly do what their names say; framing puts a box inside the view; the
// Maya and Blender keymaps bind what docs/architecture.md lists.
#include <fourveo/viz/camera3.h>
#include <fourveo/viz/navigation.h>

#include <Eigen/Geometry>

#include <QtTest>

#include <cmath>

using namespace fourveo;
using namespace fourveo::viz;

namespace {

double distanceToRay(const Ray &ray, const Vec3 &p) {
    const Vec3 d = p - ray.origin;
    return (d - d.dot(ray.direction) * ray.direction).norm();
}

Camera3 someCamera() {
    Camera3 c;
    c.target = Vec3(1, -0.5, 2);
    c.distance = 6;
    c.yawDegrees = 40;
    c.pitchDegrees = 30;
    c.fovYDegrees = 50;
    return c;
}

} // namespace

class TestCamera3 : public QObject {
    Q_OBJECT
private slots:
    void defaultOrientationLooksAlongMinusZFromPlusZ() {
        Camera3 c;
        c.yawDegrees = 0;
        c.pitchDegrees = 0;
        c.distance = 5;
        QVERIFY((c.eye() - Vec3(0, 0, 5)).norm() < 1e-12);
        QVERIFY((c.forward() - Vec3(0, 0, -1)).norm() < 1e-12);
        QVERIFY((c.up() - Vec3(0, 1, 0)).norm() < 1e-12);
        QVERIFY((c.right() - Vec3(1, 0, 0)).norm() < 1e-12);
    }

    void positivePitchPutsTheEyeAboveTheTarget() {
        Camera3 c;
        c.pitchDegrees = 30;
        c.distance = 2;
        QCOMPARE(c.eye().y(), 1.0);
        QVERIFY(c.up().y() > 0);
    }

    void viewMatrixIsRigidAndMapsTheTargetOntoMinusZ() {
        const Camera3 c = someCamera();
        const Eigen::Matrix4d v = c.viewMatrix();
        const Eigen::Matrix3d r = v.topLeftCorner<3, 3>();
        QVERIFY((r * r.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-12);
        QVERIFY(std::abs(r.determinant() - 1) < 1e-12);
        const Eigen::Vector4d eye = v * c.eye().homogeneous();
        QVERIFY(eye.head<3>().norm() < 1e-12);
        const Eigen::Vector4d target = v * c.target.homogeneous();
        QVERIFY((target.head<3>() - Vec3(0, 0, -c.distance)).norm() < 1e-12);
    }

    void rayThroughThePixelOfAPointPassesThroughIt() {
        const Camera3 c = someCamera();
        const double w = 800, h = 600;
        for (const Vec3 &p : {Vec3(0, 0, 0), Vec3(1, 2, 3), Vec3(-2, 0.5, 1), c.target}) {
            const auto px = c.toScreen(p, w, h);
            QVERIFY(px.has_value());
            const Ray ray = c.rayThrough(px->x(), px->y(), w, h);
            QVERIFY(std::abs(ray.direction.norm() - 1) < 1e-12);
            QVERIFY((ray.origin - c.eye()).norm() < 1e-12);
            QVERIFY2(distanceToRay(ray, p) < 1e-9, "the ray misses the point it came from");
            QVERIFY(ray.direction.dot(p - ray.origin) > 0);
        }
    }

    void targetIsAtTheViewportCentreAndTopLeftIsUpLeft() {
        const Camera3 c = someCamera();
        const auto centre = c.toScreen(c.target, 640, 480);
        QVERIFY(centre.has_value());
        QVERIFY(std::abs(centre->x() - 320) < 1e-9 && std::abs(centre->y() - 240) < 1e-9);
        const Ray corner = c.rayThrough(0, 0, 640, 480);
        QVERIFY(corner.direction.dot(c.up()) > 0);
        QVERIFY(corner.direction.dot(c.right()) < 0);
        // The top edge of the viewport is half the vertical field of view above forward.
        const Ray top = c.rayThrough(320, 0, 640, 480);
        const double angle = radToDeg(std::acos(top.direction.dot(c.forward())));
        QVERIFY(std::abs(angle - c.fovYDegrees / 2) < 1e-9);
    }

    void projectionMatrixAgreesWithToScreen() {
        const Camera3 c = someCamera();
        const double w = 1280, h = 720;
        const Eigen::Matrix4d pv = c.projectionMatrix(w / h) * c.viewMatrix();
        for (const Vec3 &p : {Vec3(0, 0, 0), Vec3(1, 2, 3), Vec3(3, -1, 0)}) {
            const Eigen::Vector4d clip = pv * p.homogeneous();
            const Vec3 ndc = clip.head<3>() / clip.w();
            const auto px = c.toScreen(p, w, h);
            QVERIFY(px.has_value());
            QVERIFY(std::abs((ndc.x() + 1) / 2 * w - px->x()) < 1e-6);
            QVERIFY(std::abs((1 - ndc.y()) / 2 * h - px->y()) < 1e-6);
            QVERIFY(ndc.z() > -1 && ndc.z() < 1);
        }
        // Depth: the near plane maps to −1, the far plane to +1.
        const Vec3 nearPoint = c.eye() + c.forward() * c.nearPlane;
        const Vec3 farPoint = c.eye() + c.forward() * c.farPlane;
        const Eigen::Vector4d n = pv * nearPoint.homogeneous(), f = pv * farPoint.homogeneous();
        QVERIFY(std::abs(n.z() / n.w() + 1) < 1e-9);
        QVERIFY(std::abs(f.z() / f.w() - 1) < 1e-6);
    }

    void pointBehindTheEyeHasNoScreenPosition() {
        const Camera3 c = someCamera();
        QVERIFY(!c.toScreen(c.eye() - c.forward(), 100, 100));
        QVERIFY(!c.toScreen(c.target, 0, 100));
    }

    void floatCopiesAreColumnAndRowMajor() {
        Eigen::Matrix4d m;
        for (int i = 0; i < 16; ++i)
            m(i / 4, i % 4) = i; // m(r, c) = 4r + c
        const auto col = toFloatColumnMajor(m), row = toFloatRowMajor(m);
        QCOMPARE(row[1], 1.0f);  // m(0, 1)
        QCOMPARE(col[1], 4.0f);  // m(1, 0)
        QCOMPARE(col[12], 3.0f); // m(0, 3): translation x sits at 12 in column-major
    }

    void tumbleKeepsDistanceAndTarget() {
        Camera3 c = someCamera();
        const double before = (c.eye() - c.target).norm();
        tumble(c, 73, -20);
        QVERIFY(std::abs((c.eye() - c.target).norm() - before) < 1e-12);
        QVERIFY((c.target - someCamera().target).norm() == 0);
        QCOMPARE(c.yawDegrees, 113.0);
        QCOMPARE(c.pitchDegrees, 10.0);
        tumble(c, 400, 500); // wraps yaw, clamps pitch short of the pole
        QVERIFY(c.yawDegrees >= -180 && c.yawDegrees <= 180);
        QVERIFY(c.pitchDegrees < 90 && c.pitchDegrees > 89);
        QVERIFY(std::abs((c.eye() - c.target).norm() - before) < 1e-12);
    }

    void trackMovesTheTargetWithTheCursor() {
        Camera3 c = someCamera();
        const Vec3 point = c.target;
        const double w = 800, h = 600;
        track(c, 50, -30, h);
        QVERIFY(std::abs(c.distance - someCamera().distance) < 1e-12);
        const auto px = c.toScreen(point, w, h);
        QVERIFY(px.has_value());
        QVERIFY(std::abs(px->x() - (400 + 50)) < 1e-6);
        QVERIFY(std::abs(px->y() - (300 - 30)) < 1e-6);
    }

    void dollyAndWheelMoveTowardsTheTarget() {
        Camera3 c = someCamera();
        dolly(c, std::log(2.0));
        QVERIFY(std::abs(c.distance - 3) < 1e-12);
        QVERIFY((c.target - someCamera().target).norm() == 0);
        QVERIFY(c.nearPlane < c.distance && c.farPlane > c.distance);
        applyWheel(c, keymap(KeymapPreset::Maya), 120);
        QVERIFY(c.distance < 3);
        const double d = c.distance;
        applyWheel(c, keymap(KeymapPreset::Maya), -120);
        QVERIFY(std::abs(c.distance - 3) < 1e-12 && c.distance > d);
        dolly(c, 1e9);
        QCOMPARE(c.distance, kMinDistance);
        dolly(c, std::nan(""));
        QCOMPARE(c.distance, kMinDistance);
    }

    void dollyDragDirectionFollowsThePreset() {
        Camera3 maya = someCamera(), blender = someCamera();
        applyDrag(maya, keymap(KeymapPreset::Maya), NavAction::Dolly, 40, 0, 600);
        QVERIFY(maya.distance < someCamera().distance); // Maya: drag right goes closer
        applyDrag(blender, keymap(KeymapPreset::Blender), NavAction::Dolly, 0, -40, 600);
        QVERIFY(blender.distance < someCamera().distance); // Blender: drag up goes closer
    }

    void frameBoundsPutsTheBoxInsideTheView() {
        Bounds3 box;
        box.add(Vec3(-1, 2, 0.5));
        box.add(Vec3(3, 2.5, 4));
        for (const double aspect : {0.5, 1.0, 16.0 / 9.0}) {
            for (const double yaw : {0.0, 37.0, 120.0}) {
                Camera3 c = someCamera();
                c.yawDegrees = yaw;
                QVERIFY(frameBounds(c, box, aspect));
                const double h = 600, w = h * aspect;
                double maxOffset = 0; // largest |ndc| of a corner: the box fills the view
                for (int k = 0; k < 8; ++k) {
                    const Vec3 corner((k & 1) ? box.max.x() : box.min.x(),
                                      (k & 2) ? box.max.y() : box.min.y(),
                                      (k & 4) ? box.max.z() : box.min.z());
                    const auto px = c.toScreen(corner, w, h);
                    QVERIFY(px.has_value());
                    QVERIFY2(px->x() >= 0 && px->x() <= w && px->y() >= 0 && px->y() <= h,
                             "a corner of the framed box is off screen");
                    maxOffset = std::max(
                        {maxOffset, std::abs(px->x() / w * 2 - 1), std::abs(px->y() / h * 2 - 1)});
                    QVERIFY(c.depthOf(corner) > c.nearPlane && c.depthOf(corner) < c.farPlane);
                }
                QVERIFY2(maxOffset > 0.4, "the framed box is needlessly small");
                QVERIFY((c.target - box.centre()).norm() < 1e-12);
                QCOMPARE(c.yawDegrees, yaw);
            }
        }
    }

    void framingNothingLeavesTheCameraAlone() {
        Camera3 c = someCamera();
        QVERIFY(!frameBounds(c, Bounds3{}, 1.0));
        QVERIFY(!frameSphere(c, Vec3(std::nan(""), 0, 0), 1, 1.0));
        QCOMPARE(c.distance, someCamera().distance);
        QVERIFY(frameSphere(c, Vec3(1, 1, 1), 0, 1.0)); // a point: the minimum radius
        QVERIFY(c.distance > 0 && std::isfinite(c.distance));
    }

    void boundsOfSelectedObjectsOnly() {
        FrameGeometry g;
        g.objects.resize(2);
        g.objects[0].id = 1;
        g.objects[0].mesh.positions = {Vec3(0, 0, 0), Vec3(1, 1, 1)};
        g.objects[1].id = 2;
        g.objects[1].mesh.positions = {Vec3(5, 5, 5), Vec3(std::nan(""), 0, 0)};
        const Bounds3 one = boundsOf(g, {1});
        QVERIFY((one.max - Vec3(1, 1, 1)).norm() == 0);
        const Bounds3 all = boundsOf(g);
        QVERIFY((all.max - Vec3(5, 5, 5)).norm() == 0 && (all.min - Vec3(0, 0, 0)).norm() == 0);
        QVERIFY(boundsOf(g, {7}).empty());
    }

    void mayaKeymapBindsAltDragsAndFA() {
        const Keymap &k = keymap(KeymapPreset::Maya);
        QCOMPARE(k.name, std::string("Maya"));
        QCOMPARE(dragAction(k, Qt::LeftButton, Qt::AltModifier), NavAction::Tumble);
        QCOMPARE(dragAction(k, Qt::MiddleButton, Qt::AltModifier), NavAction::Track);
        QCOMPARE(dragAction(k, Qt::RightButton, Qt::AltModifier), NavAction::Dolly);
        QCOMPARE(dragAction(k, Qt::LeftButton, Qt::NoModifier), NavAction::None); // selection
        QCOMPARE(dragAction(k, Qt::LeftButton, Qt::AltModifier | Qt::ShiftModifier),
                 NavAction::None);
        QVERIFY(keyAction(k, Qt::Key_F, Qt::NoModifier));
        QCOMPARE(keyAction(k, Qt::Key_F, Qt::NoModifier)->action,
                 KeyBinding::Action::FrameSelected);
        QCOMPARE(keyAction(k, Qt::Key_A, Qt::NoModifier)->action, KeyBinding::Action::FrameAll);
        QVERIFY(!keyAction(k, Qt::Key_A, Qt::ControlModifier));
    }

    void blenderKeymapBindsMiddleButtonDrags() {
        const Keymap &k = keymap(KeymapPreset::Blender);
        QCOMPARE(dragAction(k, Qt::MiddleButton, Qt::NoModifier), NavAction::Tumble);
        QCOMPARE(dragAction(k, Qt::MiddleButton, Qt::ShiftModifier), NavAction::Track);
        QCOMPARE(dragAction(k, Qt::MiddleButton, Qt::ControlModifier), NavAction::Dolly);
        QCOMPARE(dragAction(k, Qt::LeftButton, Qt::AltModifier), NavAction::None);
        QCOMPARE(keyAction(k, Qt::Key_Period, Qt::KeypadModifier)->action,
                 KeyBinding::Action::FrameSelected);
        QCOMPARE(keyAction(k, Qt::Key_Home, Qt::NoModifier)->action, KeyBinding::Action::FrameAll);
        QCOMPARE(keymapPresetFromName("Blender"), std::optional(KeymapPreset::Blender));
        QVERIFY(!keymapPresetFromName("Houdini"));
    }
};

QTEST_APPLESS_MAIN(TestCamera3)
#include "test_viz_camera3.moc"
