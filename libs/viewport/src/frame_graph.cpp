#include "frame_graph.h"

#include <Qt3DCore/QEntity>
#include <Qt3DCore/QTransform>
#include <Qt3DRender/QCameraLens>
#include <Qt3DRender/QCameraSelector>
#include <Qt3DRender/QClearBuffers>
#include <Qt3DRender/QDepthRange>
#include <Qt3DRender/QLayer>
#include <Qt3DRender/QLayerFilter>
#include <Qt3DRender/QNoDraw>
#include <Qt3DRender/QRenderCapture>
#include <Qt3DRender/QRenderStateSet>
#include <Qt3DRender/QRenderSurfaceSelector>
#include <Qt3DRender/QSortPolicy>
#include <Qt3DRender/QViewport>

#include <algorithm>

namespace fourveo::viewport {

namespace {

Qt3DRender::QLayerFilter *layerFilter(Qt3DRender::QFrameGraphNode *parent,
                                      Qt3DRender::QLayer *layer) {
    auto *filter = new Qt3DRender::QLayerFilter(parent);
    filter->addLayer(layer);
    return filter;
}

Qt3DRender::QLayer *layer(Qt3DCore::QEntity *owner) {
    auto *l = new Qt3DRender::QLayer(owner);
    l->setRecursive(true);
    return l;
}

/// A branch whose draws use only the front hundredth of the depth range.
Qt3DRender::QFrameGraphNode *inFront(Qt3DRender::QFrameGraphNode *parent) {
    auto *states = new Qt3DRender::QRenderStateSet(parent);
    auto *range = new Qt3DRender::QDepthRange;
    range->setNearValue(0.0);
    range->setFarValue(0.01);
    states->addRenderState(range);
    return states;
}

} // namespace

FrameGraph buildFrameGraph(Qt3DCore::QEntity *sceneRoot, const QColor &background) {
    using namespace Qt3DRender;
    FrameGraph g;
    g.opaque = layer(sceneRoot);
    g.translucent = layer(sceneRoot);
    g.onTop = layer(sceneRoot);
    g.indicator = layer(sceneRoot);

    g.camera = new Qt3DCore::QEntity(sceneRoot);
    g.lens = new QCameraLens;
    g.cameraTransform = new Qt3DCore::QTransform;
    g.camera->addComponent(g.lens);
    g.camera->addComponent(g.cameraTransform);

    g.indicatorCamera = new Qt3DCore::QEntity(sceneRoot);
    auto *indicatorLens = new QCameraLens;
    // Room for the axes (length 1) and their letters beyond the tips.
    indicatorLens->setOrthographicProjection(-1.45f, 1.45f, -1.45f, 1.45f, 0.1f, 10.0f);
    g.indicatorCameraTransform = new Qt3DCore::QTransform;
    g.indicatorCamera->addComponent(indicatorLens);
    g.indicatorCamera->addComponent(g.indicatorCameraTransform);

    auto *surface = new QRenderSurfaceSelector;
    g.root = surface;

    auto *main = new QViewport(surface);
    main->setNormalizedRect(QRectF(0, 0, 1, 1));
    auto *cameraSelector = new QCameraSelector(main);
    cameraSelector->setCamera(g.camera);

    // Every clear takes the stencil with the depth although nothing uses the stencil: Mesa's
    // software rasteriser clears a packed depth-stencil buffer with a fill when both go, but
    // masks each word when only the depth does (that was a fifth of a software-GL frame).
    auto *clear = new QClearBuffers(cameraSelector);
    clear->setBuffers(QClearBuffers::ColorDepthStencilBuffer);
    clear->setClearColor(background);
    new QNoDraw(clear);

    layerFilter(cameraSelector, g.opaque);
    auto *sort = new QSortPolicy(layerFilter(cameraSelector, g.translucent));
    sort->setSortTypes(QList<QSortPolicy::SortType>{QSortPolicy::BackToFront});

    // What draws on top (the handles, and the axis indicator in its corner) goes to depths
    // [0, 0.01] of the buffer, in front of the whole scene (which lies beyond 0.01 but for what
    // is within about a hundredth of the near plane) while still depth-tested among itself: no
    // depth clear of its own, which costs software GL a pass over the whole buffer.
    layerFilter(inFront(cameraSelector), g.onTop);

    g.indicatorViewport = new QViewport(surface);
    auto *indicatorSelector = new QCameraSelector(g.indicatorViewport);
    indicatorSelector->setCamera(g.indicatorCamera);
    // The capture serves one render view per request: the last one, after everything is drawn.
    g.capture = new QRenderCapture(layerFilter(inFront(indicatorSelector), g.indicator));
    placeIndicator(g, 4, 3);
    return g;
}

void placeIndicator(const FrameGraph &graph, int width, int height) {
    const double w = std::max(width, 1), h = std::max(height, 1);
    const double side = kIndicatorFraction * h;
    graph.indicatorViewport->setNormalizedRect(
        QRectF(0.01, 1.0 - side / h - 0.01, side / w, side / h));
}

} // namespace fourveo::viewport
