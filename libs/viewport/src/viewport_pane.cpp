#include <fourveo/viewport/viewport_pane.h>

#include <fourveo/viewport/viewport.h>

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>

namespace fourveo::viewport {

namespace {

/// The mode combo's entries, in order; the last one is "each shape's own".
constexpr viz::GeometryMode kModes[] = {viz::GeometryMode::Slice, viz::GeometryMode::Projection,
                                        viz::GeometryMode::Both};

} // namespace

ViewportPane::ViewportPane(doc::Scene &scene, doc::SelectionModel &selection, int number,
                           std::optional<viz::GeometryMode> mode, QWidget *parent)
    : QWidget(parent)
    , m_viewport(new Viewport(scene, selection)) {
    m_viewport->setMode(mode);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(1, 1, 1, 1);
    layout->setSpacing(0);

    auto *controls = new QWidget;
    auto *row = new QHBoxLayout(controls);
    row->setContentsMargins(4, 2, 4, 2);
    m_modes = new QComboBox;
    m_modes->addItems({tr("Slice"), tr("Projection"), tr("Both"), tr("As set per shape")});
    setMode(mode);
    connect(m_modes, &QComboBox::currentIndexChanged, this, [this](int i) {
        m_viewport->setMode(i < 3 ? std::optional(kModes[i]) : std::nullopt);
        emit modeChanged();
    });
    auto *projection = new QComboBox;
    projection->addItems({tr("Perspective"), tr("Parallel")});
    connect(projection, &QComboBox::currentIndexChanged, m_viewport, [v = m_viewport](int i) {
        v->setProjection(i == 0 ? ProjectionKind::Perspective : ProjectionKind::Parallel);
    });
    row->addWidget(new QLabel(tr("Viewport %1").arg(number)));
    row->addWidget(m_modes);
    row->addWidget(projection);
    row->addStretch(1);
    layout->addWidget(controls);
    layout->addWidget(m_viewport, 1);
}

std::optional<viz::GeometryMode> ViewportPane::mode() const {
    return m_viewport->mode();
}

void ViewportPane::setMode(std::optional<viz::GeometryMode> mode) {
    int index = 3;
    for (int i = 0; i < 3; ++i)
        if (mode == kModes[i])
            index = i;
    if (m_modes->currentIndex() == index) {
        m_viewport->setMode(mode);
        return;
    }
    m_modes->setCurrentIndex(index); // sets the viewport's mode through the chooser
}

} // namespace fourveo::viewport
