#include <fourveo/ui/timeline_time_slider.h>

#include <fourveo/document/key_frames.h>

#include <fourveo/document/change_event.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/selection_model.h>

#include <QLocale>
#include <QMouseEvent>
#include <QPainter>

#include <algorithm>
#include <cmath>

namespace fourveo::ui {

namespace {

constexpr double kFrameEpsilon = 1e-9;
const QColor kKeyColor(220, 40, 40);     // Maya's red key ticks
const QColor kMarkerColor(60, 150, 220); // the current frame, translucent over the ticks

/// The frame step between numbered ticks: the smallest of 1, 2, 5, 10, 20, 50, ... whose
/// numbers do not touch at `pixelsPerFrame`.
double labelStep(double pixelsPerFrame, double labelWidth) {
    for (double decade = 1.0;; decade *= 10.0)
        for (const double factor : {1.0, 2.0, 5.0})
            if (decade * factor * pixelsPerFrame >= labelWidth || decade > 1e300)
                return decade * factor; // (the bound ends the loop for a zero or NaN width)
}

/// A whole frame as the ruler writes it. A scene's range may lie anywhere a double does (an end
/// of 1e20), beyond qlonglong, whose conversion would be undefined there.
QString frameText(const QLocale &locale, double frame) {
    if (std::abs(frame) < 9.2e18)
        return locale.toString(qlonglong(frame));
    return locale.toString(frame, 'g', 6);
}

} // namespace

TimeSlider::TimeSlider(doc::Scene &scene, doc::SelectionModel &selection, QWidget *parent)
    : QWidget(parent)
    , m_scene(scene)
    , m_selection(selection) {
    setObjectName(QStringLiteral("timeSlider"));
    setToolTip(tr("Time slider: click or drag to change the current frame"));
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    connect(&m_scene, &doc::Scene::changed, this, &TimeSlider::onSceneChanged);
    connect(&m_scene, &doc::Scene::currentFrameChanged, this, qOverload<>(&QWidget::update));
    connect(&m_selection, &doc::SelectionModel::selectionChanged, this,
            &TimeSlider::updateKeyFrames);
    updateKeyFrames();
}

double TimeSlider::pixelsPerFrame() const {
    const doc::TimeSettings &t = m_scene.timeSettings();
    const double frames = std::max(1.0, t.end - t.start + 1.0);
    return std::max(1.0, double(width() - 2 * kMargin)) / frames;
}

double TimeSlider::xForFrame(double frame) const {
    return kMargin + (frame - m_scene.timeSettings().start + 0.5) * pixelsPerFrame();
}

double TimeSlider::frameAt(double x) const {
    const doc::TimeSettings &t = m_scene.timeSettings();
    const double first = std::ceil(t.start - kFrameEpsilon);
    const double last = std::floor(t.end + kFrameEpsilon);
    if (last < first)
        return t.start;
    // Frame f's cell spans [f − start, f − start + 1) frames from the ruler's left end.
    const double frame = std::floor(t.start + (x - kMargin) / pixelsPerFrame() + kFrameEpsilon);
    return std::clamp(frame, first, last);
}

QSize TimeSlider::sizeHint() const {
    return {600, fontMetrics().height() * 2 + 8};
}

QSize TimeSlider::minimumSizeHint() const {
    return {100, fontMetrics().height() * 2 + 8};
}

void TimeSlider::onSceneChanged(const doc::ChangeEvent &event) {
    using Kind = doc::ChangeEvent::Kind;
    if (doc::affectsKeyFrames(event, m_selection.selected()))
        updateKeyFrames();
    else if (event.kind == Kind::TimeSettingsChanged)
        update();
}

void TimeSlider::updateKeyFrames() {
    m_keyFrames = doc::keyFramesOf(m_scene, m_selection.selected());
    update();
}

void TimeSlider::scrubTo(double x) {
    m_scene.setCurrentFrame(frameAt(x));
}

void TimeSlider::mousePressEvent(QMouseEvent *event) {
    if (event->button() != Qt::LeftButton) {
        QWidget::mousePressEvent(event);
        return;
    }
    m_scrubbing = true;
    emit scrubStarted();
    scrubTo(event->position().x());
}

void TimeSlider::mouseMoveEvent(QMouseEvent *event) {
    if (m_scrubbing && (event->buttons() & Qt::LeftButton))
        scrubTo(event->position().x());
}

void TimeSlider::mouseReleaseEvent(QMouseEvent *event) {
    if (event->button() == Qt::LeftButton)
        m_scrubbing = false;
}

double TimeSlider::numberStep() const {
    const doc::TimeSettings &t = m_scene.timeSettings();
    const double widest = std::max(std::abs(std::ceil(t.start - kFrameEpsilon)),
                                   std::abs(std::floor(t.end + kFrameEpsilon)));
    const QFontMetrics metrics = fontMetrics();
    const double room = metrics.horizontalAdvance(frameText(locale(), widest)) +
                        metrics.horizontalAdvance(QStringLiteral("-00"));
    return labelStep(pixelsPerFrame(), room);
}

std::vector<TimeSlider::FrameLabel> TimeSlider::frameLabels() const {
    const doc::TimeSettings &t = m_scene.timeSettings();
    const double first = std::ceil(t.start - kFrameEpsilon);
    const double last = std::floor(t.end + kFrameEpsilon);
    std::vector<FrameLabel> labels;
    if (last < first)
        return labels;
    const QFontMetrics metrics = fontMetrics();
    const double step = numberStep();
    constexpr int kGap = 4; // the least room between two numbers
    // A step below the spacing of doubles there (a range from 1e17 to 1e17 + 100) would stall.
    for (double f = std::ceil(first / step) * step; f <= last && f + step > f; f += step) {
        const QString text = frameText(locale(), f);
        const int textWidth = metrics.horizontalAdvance(text);
        const int x = int(std::lround(xForFrame(f)));
        // Right of its tick, or left of it where it would leave the widget.
        const int left = x + 2 + textWidth <= width() ? x + 2 : x - 2 - textWidth;
        const QRect rect(left, 0, textWidth, metrics.height());
        // A number flipped left of its tick can run into the one before ("115120"): drop the
        // one before, so the range's last frame keeps its number.
        while (!labels.empty() && labels.back().rect.right() + kGap > rect.left())
            labels.pop_back();
        labels.push_back({f, text, rect});
    }
    return labels;
}

void TimeSlider::paintEvent(QPaintEvent *) {
    QPainter painter(this);
    const QPalette &pal = palette();
    painter.fillRect(rect(), pal.color(QPalette::Window).darker(115));

    const doc::TimeSettings &t = m_scene.timeSettings();
    const double first = std::ceil(t.start - kFrameEpsilon);
    const double last = std::floor(t.end + kFrameEpsilon);
    const double ppf = pixelsPerFrame();
    const QFontMetrics metrics = fontMetrics();
    const int textHeight = metrics.height();
    const int rulerTop = textHeight + 2; // numbers above, ticks below
    const int bottom = height() - 1;

    // Ticks: every frame while they stay 3 pixels apart, numbers where they do not touch.
    const double step = numberStep();
    const double minorStep = ppf >= 3.0 ? 1.0 : (step / 5.0 * ppf >= 3.0 ? step / 5.0 : step);
    painter.setPen(pal.color(QPalette::WindowText));
    if (last >= first) {
        for (double f = std::ceil(first / minorStep) * minorStep; f <= last && f + minorStep > f;
             f += minorStep) {
            const bool major = std::fmod(std::abs(f), step) < 0.5;
            const int x = int(std::lround(xForFrame(f)));
            painter.drawLine(x, major ? rulerTop : (rulerTop + bottom) / 2, x, bottom);
        }
        for (const FrameLabel &label : frameLabels())
            painter.drawText(label.rect.left(), rulerTop - metrics.descent() - 1, label.text);
    }

    // The selected nodes' keys, over the ticks.
    const int keyWidth = std::max(2, int(ppf * 0.3));
    for (const double key : m_keyFrames) {
        if (key < t.start - 0.5 || key > t.end + 0.5)
            continue;
        const int x = int(std::lround(xForFrame(key)));
        painter.fillRect(x - keyWidth / 2, rulerTop, keyWidth, bottom - rulerTop + 1, kKeyColor);
    }

    // The current frame: a translucent cell-wide marker and its number beside it.
    const double current = m_scene.currentFrame();
    const double markerWidth = std::max(2.0, ppf);
    const QRectF marker(xForFrame(current) - markerWidth / 2, rulerTop, markerWidth,
                        bottom - rulerTop + 1);
    QColor fill = kMarkerColor;
    fill.setAlpha(150);
    painter.fillRect(marker, fill);
    painter.setPen(kMarkerColor.darker(130));
    painter.drawRect(marker);
    const QString currentLabel = current == std::floor(current)
                                     ? frameText(locale(), current)
                                     : locale().toString(current, 'f', 2);
    painter.setPen(pal.color(QPalette::WindowText));
    painter.drawText(QPointF(marker.right() + 3, bottom - metrics.descent() - 1), currentLabel);
}

} // namespace fourveo::ui
