#pragma once
// File > Export: the file type (an OBJ sequence, one file per frame, or one USD ASCII file with
// every frame time-sampled), the frame range, the path (DIR/name.####.obj or FILE.usda), the
// geometry mode and the number of jobs; the export runs in the background with a progress bar
// and Cancel, as `fourveo-cli export` would write it.
#include <QDialog>

#include <string>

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

namespace fourveo::session {
class SequenceExportJob;
struct SequenceExportSummary;
} // namespace fourveo::session

namespace fourveo::ui {

class ExportDialog : public QDialog {
    Q_OBJECT
public:
    /// `sceneFile` names the scene for the files' header and the default folder (may be empty).
    ExportDialog(const doc::Scene &scene, const QString &sceneFile, QWidget *parent = nullptr);
    ~ExportDialog() override;

    /// The choices of typeBox(), in its order.
    enum FileType { ObjSequence, UsdFile };

    /// Picking a type rewrites the path's ending; typing or browsing to a path that ends in
    /// .obj or .usda picks the type.
    QComboBox *typeBox() const { return m_type; }
    FileType fileType() const;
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
    bool startUsdExport(const QString &path);
    /// The scene file's name for the files' header ("untitled" before the first save).
    std::string sourceName() const;
    /// Shows the progress of an export of `frames` frames and locks the fields.
    void beginExport(FileType type, int frames);
    void onFinished(const session::SequenceExportSummary &summary);
    void onTypeChanged();
    void updateTypeLabels();
    void pickTypeFromPath(const QString &path);
    void setExporting(bool exporting);

    const doc::Scene &m_scene;
    QString m_sceneFile;
    QString m_defaultObjPath;
    QString m_defaultUsdPath;
    QComboBox *m_type;
    QLabel *m_patternLabel;
    QLabel *m_jobsLabel;
    QLineEdit *m_pattern;
    QSpinBox *m_start;
    QSpinBox *m_end;
    QSpinBox *m_step;
    QComboBox *m_mode;
    QSpinBox *m_jobs;
    QProgressBar *m_progress;
    QLabel *m_status;
    QPushButton *m_browse = nullptr;
    QPushButton *m_export;
    QPushButton *m_cancel;
    QPushButton *m_close;
    session::SequenceExportJob *m_job;
    int m_total = 0;
    FileType m_runningType = ObjSequence;
};

} // namespace fourveo::ui
