#pragma once
// Maya's range slider, as fields: the scene's playback start and end (TimeSettings). An edit
// pushes one SetTimeSettingsCommand; a range that ends before it starts is refused and the
// fields show the scene's range again.
#include <QWidget>

class QDoubleSpinBox;

namespace fourveo::doc {
class Scene;
struct ChangeEvent;
} // namespace fourveo::doc

namespace fourveo::ui {

class TimelineNumberField;

class RangeSlider : public QWidget {
    Q_OBJECT
public:
    explicit RangeSlider(doc::Scene &scene, QWidget *parent = nullptr);

    QDoubleSpinBox *startField() const;
    QDoubleSpinBox *endField() const;

signals:
    /// An edit was refused; `message` says why (translated), for the status bar.
    void editRefused(const QString &message);

private:
    void commitStart();
    void commitEnd();
    void commit(double start, double end);
    void showSettings();
    void onSceneChanged(const doc::ChangeEvent &event);

    doc::Scene &m_scene;
    TimelineNumberField *m_start = nullptr;
    TimelineNumberField *m_end = nullptr;
    /// What the fields showed for the scene's range (rounded to their decimals): leaving a
    /// field unchanged must not round the scene's value.
    double m_shownStart = 0.0;
    double m_shownEnd = 0.0;
};

} // namespace fourveo::ui
