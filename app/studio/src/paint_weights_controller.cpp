#include "paint_weights_controller.h"

#include <fourveo/document/scene.h>
#include <fourveo/document/selection_model.h>
#include <fourveo/ui/paint_skin_weights.h>
#include <fourveo/viewport/viewport.h>
#include <fourveo/viz/weight_heat.h>

#include <memory>

namespace fourveo::studio {

PaintWeightsController::PaintWeightsController(
    doc::Scene &scene, doc::SelectionModel &selection,
    std::function<std::vector<viewport::Viewport *>()> viewports, QObject *parent)
    : QObject(parent)
    , m_viewports(std::move(viewports))
    , m_tool(new ui::PaintSkinWeightsTool(scene, selection, this)) {
    connect(m_tool, &ui::PaintSkinWeightsTool::heatChanged, this,
            &PaintWeightsController::showHeat);
    connect(m_tool, &ui::PaintSkinWeightsTool::settingsChanged, this, [this] {
        showBrush();
        if (m_tool->isActive())
            emit status(m_tool->statusText());
    });
    connect(m_tool, &ui::PaintSkinWeightsTool::editRefused, this, &PaintWeightsController::refused);
    connect(m_tool, &ui::PaintSkinWeightsTool::activeChanged, this, [this](bool active) {
        showBrush();
        if (!active)
            emit status(tr("Paint Skin Weights: done"));
        emit activeChanged(active);
    });
    connect(&selection, &doc::SelectionModel::currentChanged, this,
            [this](doc::NodeId current) { m_tool->chooseJoint(current); });
}

void PaintWeightsController::watch(viewport::Viewport *v) {
    connect(v, &viewport::Viewport::brushDab, this,
            [this](doc::NodeId shape, const Vec4 &world, bool) {
                if (shape == m_tool->shape()) // other shapes are not painted
                    m_tool->dab(world);
            });
    connect(v, &viewport::Viewport::brushStrokeEnded, this, [this] { m_tool->endStroke(); });
    connect(v, &viewport::Viewport::brushEnded, this, &PaintWeightsController::finish);
    if (m_tool->isActive()) {
        v->setBrush(m_tool->radius());
        showHeat();
    }
}

bool PaintWeightsController::start() {
    if (!m_tool->start())
        return false; // editRefused said why
    emit status(m_tool->statusText());
    const auto views = m_viewports();
    if (!views.empty())
        views.front()->setFocus(); // Esc goes to it
    return true;
}

void PaintWeightsController::finish() {
    m_tool->finish(); // activeChanged(false) turns the brushes off
}

void PaintWeightsController::showBrush() {
    for (viewport::Viewport *v : m_viewports()) {
        const std::optional<double> radius =
            m_tool->isActive() ? std::optional<double>(m_tool->radius()) : std::nullopt;
        if (v->brush() != radius)
            v->setBrush(radius); // turning it off comes back as brushEnded: finish() is a no-op
    }
}

void PaintWeightsController::showHeat() {
    std::shared_ptr<viz::VertexHeat> heat;
    if (m_tool->isActive() && !m_tool->heatValues().empty()) {
        heat = std::make_shared<viz::VertexHeat>();
        heat->shape = m_tool->shape();
        heat->values = m_tool->heatValues();
    }
    for (viewport::Viewport *v : m_viewports())
        v->setVertexHeat(heat);
}

} // namespace fourveo::studio
