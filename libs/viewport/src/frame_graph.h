#pragma once
// The frame graph of a viewport, in order: clear; opaque geometry (slices, 3D objects, grid,
// projected edges, markers); translucent projection faces back to front; then the transform
// handles, always on top (drawn into the front of the depth range); finally the 4D axis
// indicator in a corner with its own camera, on top the same way. A QRenderCapture on that last
// branch serves tests and screenshots.
#include <QColor>

namespace Qt3DCore {
class QEntity;
class QNode;
} // namespace Qt3DCore
namespace Qt3DRender {
class QCameraLens;
class QFrameGraphNode;
class QLayer;
class QRenderCapture;
class QViewport;
} // namespace Qt3DRender
namespace Qt3DCore {
class QTransform;
}

namespace fourveo::viewport {

/// Fraction of the viewport's height the axis indicator's square takes (bottom left).
constexpr float kIndicatorFraction = 0.2f;

struct FrameGraph {
    Qt3DRender::QFrameGraphNode *root = nullptr;
    Qt3DRender::QRenderCapture *capture = nullptr;
    Qt3DRender::QLayer *opaque = nullptr;
    Qt3DRender::QLayer *translucent = nullptr;
    Qt3DRender::QLayer *onTop = nullptr;
    Qt3DRender::QLayer *indicator = nullptr;
    /// The main camera: its lens takes Camera3's projection, its transform the inverse view.
    Qt3DCore::QEntity *camera = nullptr;
    Qt3DRender::QCameraLens *lens = nullptr;
    Qt3DCore::QTransform *cameraTransform = nullptr;
    /// The indicator's orthographic camera (turns with the main camera).
    Qt3DCore::QEntity *indicatorCamera = nullptr;
    Qt3DCore::QTransform *indicatorCameraTransform = nullptr;
    Qt3DRender::QViewport *indicatorViewport = nullptr;
};

/// Builds the graph; cameras and layers become children of `sceneRoot`.
FrameGraph buildFrameGraph(Qt3DCore::QEntity *sceneRoot, const QColor &background);

/// The indicator viewport's normalised rectangle for a widget of this size (a square).
void placeIndicator(const FrameGraph &graph, int width, int height);

} // namespace fourveo::viewport
