#pragma once
// File > Export OBJ Sequence: the frame range, the path pattern (DIR/name.####.obj), the
// geometry mode and the number of jobs; the export runs in the background with a progress bar
// and Cancel, as `fourveo-cli export` would write it.
#include <QDialog>

class QComboBox;
class QDialogButtonBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace fourveo::doc {
class Scene;
}

namespace fourveo::ui {

class SequenceExportJob;
struct SequenceExportSummary;

class ExportDialog : public QDialog {
    Q_OBJECT
public:
    /// `sceneFile` names the scene for the files' header and the default folder (may be empty).
    ExportDialog(const doc::Scene &scene, const QString &sceneFile, QWidget *parent = nullptr);
    ~ExportDialog() override;

    QLineEdit *patternEdit() const { return m_pattern; }
    QSpinBox *startBox() const { return m_start; }
    QSpinBox *endBox() const { return m_end; }
    QSpinBox *stepBox() const { return m_step; }
    QComboBox *modeBox() const { return m_mode; }
    QSpinBox *jobsBox() const { return m_jobs; }
    QPushButton *exportButton() const { return m_export; }
    QPushButton *cancelButton() const { return m_cancel; }
    bool isExporting() const;
    /// What the last export did: "Exported 50 of 50 frames to …" or the errors.
    QString statusText() const;

    /// Starts the export with the fields as they are; false (and the reason shown) when the
    /// fields are not valid.
    bool startExport();

signals:
    void exportFinished(bool complete);

protected:
    void reject() override;

private:
    void onFinished(const SequenceExportSummary &summary);
    void setExporting(bool exporting);

    const doc::Scene &m_scene;
    QString m_sceneFile;
    QLineEdit *m_pattern;
    QSpinBox *m_start;
    QSpinBox *m_end;
    QSpinBox *m_step;
    QComboBox *m_mode;
    QSpinBox *m_jobs;
    QProgressBar *m_progress;
    QLabel *m_status;
    QPushButton *m_export;
    QPushButton *m_cancel;
    QPushButton *m_close;
    SequenceExportJob *m_job;
    int m_total = 0;
};

} // namespace fourveo::ui
