#pragma once
// Skin > Paint Skin Weights Tool in the studio: the tool (libs/ui) and the viewports it paints
// in. Starting puts every viewport into painting mode with the tool's radius and shows the
// chosen joint's heat on the shape; their brush dabs and stroke ends go to the tool; Esc or
// choosing another tool in any viewport ends it everywhere. A joint selected (in the outliner or
// a viewport) while the tool is on becomes the painted one, when it is one of the skin's.
#include <QObject>

#include <functional>
#include <vector>

namespace fourveo::doc {
class Scene;
class SelectionModel;
} // namespace fourveo::doc
namespace fourveo::viewport {
class Viewport;
}
namespace fourveo::ui {
class PaintSkinWeightsTool;
}

namespace fourveo::studio {

class PaintWeightsController : public QObject {
    Q_OBJECT
public:
    PaintWeightsController(doc::Scene &scene, doc::SelectionModel &selection,
                           std::function<std::vector<viewport::Viewport *>()> viewports,
                           QObject *parent = nullptr);

    ui::PaintSkinWeightsTool &tool() const { return *m_tool; }
    /// A new viewport: its dabs reach the tool (and it paints at once when the tool is on).
    void watch(viewport::Viewport *viewport);
    /// Skin > Paint Skin Weights Tool. False, with refused() saying why, without a skinned shape.
    bool start();
    void finish();

signals:
    void status(const QString &message);
    void refused(const QString &message);
    void activeChanged(bool active);

private:
    void showHeat();
    void showBrush();

    std::function<std::vector<viewport::Viewport *>()> m_viewports;
    ui::PaintSkinWeightsTool *m_tool;
};

} // namespace fourveo::studio
