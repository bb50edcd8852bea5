#pragma once
// Maya's time slider: the playback range as a ruler of frames (ticks, frame numbers), the current
// frame's marker and the selected nodes' keys as red ticks. Click or drag to scrub: the current
// frame follows the mouse in whole frames (playback state, no undo step).
#include <fourveo/document/types.h>

#include <QRect>
#include <QString>
#include <QWidget>

#include <vector>

namespace fourveo::doc {
class Scene;
class SelectionModel;
struct ChangeEvent;
} // namespace fourveo::doc

namespace fourveo::ui {

class TimeSlider : public QWidget {
    Q_OBJECT
public:
    /// Room left and right of the ruler, in pixels, so the end frames' numbers fit.
    static constexpr int kMargin = 8;

    TimeSlider(doc::Scene &scene, doc::SelectionModel &selection, QWidget *parent = nullptr);

    /// The key ticks drawn: the selected nodes' key frames, ascending (kept up to date).
    const std::vector<double> &keyFrames() const { return m_keyFrames; }

    /// Each frame of the range owns a cell of pixelsPerFrame() pixels, the first starting at
    /// kMargin; xForFrame is the centre of a frame's cell.
    double pixelsPerFrame() const;
    double xForFrame(double frame) const;
    /// The whole frame whose cell holds `x`, clamped to the range's whole frames.
    double frameAt(double x) const;

    /// A frame number on the ruler and where it is drawn (its text's box).
    struct FrameLabel {
        double frame = 0.0;
        QString text;
        QRect rect;
    };
    /// The numbered frames at the current size: every step-th frame, each right of its tick (or
    /// left of it at the right end), none touching another; one that would is left out.
    std::vector<FrameLabel> frameLabels() const;

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

signals:
    /// A click on the slider began a scrub (playback should pause, as in Maya).
    void scrubStarted();

protected:
    void paintEvent(QPaintEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;

private:
    void onSceneChanged(const doc::ChangeEvent &event);
    void updateKeyFrames();
    void scrubTo(double x);
    /// Frames between numbered ticks: the smallest round step whose numbers do not touch.
    double numberStep() const;

    doc::Scene &m_scene;
    doc::SelectionModel &m_selection;
    std::vector<double> m_keyFrames;
    bool m_scrubbing = false;
};

} // namespace fourveo::ui
