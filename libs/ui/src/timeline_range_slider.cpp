#include <fourveo/ui/timeline_range_slider.h>

#include "timeline_number_field.h"

#include <fourveo/document/scene.h>
#include <fourveo/document/value_commands.h>

#include <QHBoxLayout>
#include <QLabel>

namespace fourveo::ui {

namespace {
constexpr double kFrameLimit = 1e7; // far beyond any animation, well inside double's whole numbers
constexpr int kFrameDecimals = 2;
} // namespace

RangeSlider::RangeSlider(doc::Scene &scene, QWidget *parent)
    : QWidget(parent)
    , m_scene(scene)
    , m_start(new TimelineNumberField(-kFrameLimit, kFrameLimit, kFrameDecimals, this))
    , m_end(new TimelineNumberField(-kFrameLimit, kFrameLimit, kFrameDecimals, this)) {
    m_start->setObjectName(QStringLiteral("rangeStart"));
    m_end->setObjectName(QStringLiteral("rangeEnd"));
    m_start->setToolTip(tr("Playback start frame"));
    m_end->setToolTip(tr("Playback end frame"));
    auto *layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    // Named, as the FPS field beside them is: a newcomer reads "Start 1  End 120", not two
    // bare numbers.
    auto *startLabel = new QLabel(tr("Start"), this);
    startLabel->setBuddy(m_start);
    auto *endLabel = new QLabel(tr("End"), this);
    endLabel->setBuddy(m_end);
    layout->addWidget(startLabel);
    layout->addWidget(m_start);
    layout->addSpacing(6);
    layout->addWidget(endLabel);
    layout->addWidget(m_end);
    showSettings();
    connect(m_start, &QAbstractSpinBox::editingFinished, this, &RangeSlider::commitStart);
    connect(m_end, &QAbstractSpinBox::editingFinished, this, &RangeSlider::commitEnd);
    connect(&m_scene, &doc::Scene::changed, this, &RangeSlider::onSceneChanged);
}

QDoubleSpinBox *RangeSlider::startField() const {
    return m_start;
}

QDoubleSpinBox *RangeSlider::endField() const {
    return m_end;
}

// Each field changes only its own end of the range, so a value the other field shows rounded
// never replaces the scene's exact one.
void RangeSlider::commitStart() {
    if (m_start->value() != m_shownStart)
        commit(m_start->value(), m_scene.timeSettings().end);
}

void RangeSlider::commitEnd() {
    if (m_end->value() != m_shownEnd)
        commit(m_scene.timeSettings().start, m_end->value());
}

void RangeSlider::commit(double start, double end) {
    doc::TimeSettings settings = m_scene.timeSettings();
    settings.start = start;
    settings.end = end;
    if (!m_scene.push(new doc::SetTimeSettingsCommand(m_scene, settings))) {
        showSettings();
        emit editRefused(tr("The playback range cannot end before it starts."));
    }
}

void RangeSlider::showSettings() {
    const doc::TimeSettings &settings = m_scene.timeSettings();
    m_start->showValue(settings.start);
    m_end->showValue(settings.end);
    m_shownStart = m_start->value();
    m_shownEnd = m_end->value();
}

void RangeSlider::onSceneChanged(const doc::ChangeEvent &event) {
    using Kind = doc::ChangeEvent::Kind;
    if (event.kind == Kind::TimeSettingsChanged || event.kind == Kind::SceneReset)
        showSettings();
}

} // namespace fourveo::ui
