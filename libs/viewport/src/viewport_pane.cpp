#include <fourveo/viewport/viewport_pane.h>

#include <fourveo/viewport/viewport.h>

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QVBoxLayout>

namespace fourveo::viewport {

namespace {

/// The mode combo's entries, in order; the last one is "each shape's own".
constexpr viz::GeometryMode kModes[] = {viz::GeometryMode::Slice, viz::GeometryMode::Projection,
                                        viz::GeometryMode::Both};

int modeIndex(std::optional<viz::GeometryMode> mode) {
    for (int i = 0; i < 3; ++i)
        if (mode == kModes[i])
            return i;
    return 3;
}

/// The projection chooser's entries, in order.
constexpr ProjectionKind kProjections[] = {ProjectionKind::Perspective, ProjectionKind::Parallel};

std::optional<viz::GeometryMode> geometryMode(doc::ViewportMode mode) {
    switch (mode) {
    case doc::ViewportMode::Slice:
        return viz::GeometryMode::Slice;
    case doc::ViewportMode::Projection:
        return viz::GeometryMode::Projection;
    case doc::ViewportMode::Both:
        return viz::GeometryMode::Both;
    case doc::ViewportMode::PerShape:
        break;
    }
    return std::nullopt;
}

doc::ViewportMode viewportMode(std::optional<viz::GeometryMode> mode) {
    if (!mode)
        return doc::ViewportMode::PerShape;
    switch (*mode) {
    case viz::GeometryMode::Slice:
        return doc::ViewportMode::Slice;
    case viz::GeometryMode::Projection:
        return doc::ViewportMode::Projection;
    case viz::GeometryMode::Both:
        return doc::ViewportMode::Both;
    }
    return doc::ViewportMode::PerShape;
}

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
    m_projection = new QComboBox;
    m_projection->addItems({tr("Perspective"), tr("Parallel")});
    m_projection->setCurrentIndex(m_viewport->projection() == kProjections[0] ? 0 : 1);
    connect(m_projection, &QComboBox::currentIndexChanged, m_viewport,
            [v = m_viewport](int i) { v->setProjection(kProjections[i]); });
    // The heads-up line names the mode and the projection: it changes whenever they do.
    connect(m_viewport, &Viewport::headsUpChanged, this, &ViewportPane::showViewportSettings);
    row->addWidget(new QLabel(tr("Viewport %1").arg(number)));
    row->addWidget(m_modes);
    row->addWidget(m_projection);
    row->addStretch(1);
    layout->addWidget(controls);
    layout->addWidget(m_viewport, 1);
}

std::optional<viz::GeometryMode> ViewportPane::mode() const {
    return m_viewport->mode();
}

void ViewportPane::setMode(std::optional<viz::GeometryMode> mode) {
    const int index = modeIndex(mode);
    if (m_modes->currentIndex() == index) {
        m_viewport->setMode(mode);
        return;
    }
    m_modes->setCurrentIndex(index); // sets the viewport's mode through the chooser
}

void ViewportPane::showViewportSettings() {
    const int mode = modeIndex(m_viewport->mode());
    if (m_modes->currentIndex() != mode) {
        const QSignalBlocker quiet(m_modes); // the viewport has the mode already
        m_modes->setCurrentIndex(mode);
        emit modeChanged();
    }
    const QSignalBlocker quiet(m_projection);
    m_projection->setCurrentIndex(m_viewport->projection() == kProjections[0] ? 0 : 1);
}

doc::ViewportView ViewportPane::view() const {
    doc::ViewportView view;
    view.mode = viewportMode(m_viewport->mode());
    view.projection = m_viewport->projection();
    const viz::Camera3 c = m_viewport->camera();
    view.camera = {c.target,      c.distance,  c.yawDegrees, c.pitchDegrees,
                   c.fovYDegrees, c.nearPlane, c.farPlane};
    return view;
}

void ViewportPane::setView(const doc::ViewportView &view) {
    setMode(geometryMode(view.mode));
    m_projection->setCurrentIndex(view.projection == kProjections[0] ? 0 : 1);
    m_viewport->setProjection(view.projection); // when the chooser showed it already
    viz::Camera3 c;
    c.target = view.camera.target;
    c.distance = view.camera.distance;
    c.yawDegrees = view.camera.yawDegrees;
    c.pitchDegrees = view.camera.pitchDegrees;
    c.fovYDegrees = view.camera.fovYDegrees;
    c.nearPlane = view.camera.nearPlane;
    c.farPlane = view.camera.farPlane;
    m_viewport->setCamera(c);
}

} // namespace fourveo::viewport
