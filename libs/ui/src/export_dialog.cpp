#include <fourveo/ui/export_dialog.h>

#include <fourveo/session/sequence_export_job.h>

#include <fourveo/document/scene.h>
#include <fourveo/viz/sequence_export.h>
#include <fourveo/viz/usd_export.h>

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QThread>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace fourveo::ui {

namespace {

/// The frames the fields offer: a scene's range may lie anywhere a double does (an end of 1e20),
/// so frames are clamped to these before they become int, which is undefined beyond its range.
constexpr int kFrameLimit = 1000000;

int wholeFrame(double frame) {
    return int(std::clamp(frame, double(-kFrameLimit), double(kFrameLimit)));
}

/// Modes in the order of the combo box; the first is "each shape's own display mode".
const std::optional<viz::GeometryMode> kModes[] = {
    std::nullopt, viz::GeometryMode::Slice, viz::GeometryMode::Projection, viz::GeometryMode::Both};

/// The files' header names the program that wrote them.
constexpr const char *kProgram = "Fourveo (studio export)";

const QString kObjEnding = QStringLiteral(".####.obj");
const QString kUsdEnding = QStringLiteral(".usda");

/// `path` with its ending for the other type swapped for `ending`: "shot/a.####.obj" <->
/// "shot/a.usda" (a frame number field before .obj goes too).
QString withEnding(QString path, const QString &ending) {
    for (const QString &known : {kObjEnding, QStringLiteral(".obj"), kUsdEnding})
        if (path.endsWith(known, Qt::CaseInsensitive)) {
            path.chop(known.size());
            break;
        }
    while (path.endsWith(QLatin1Char('#')))
        path.chop(1);
    if (path.endsWith(QLatin1Char('.')))
        path.chop(1);
    return path + ending;
}

} // namespace

ExportDialog::ExportDialog(const doc::Scene &scene, const QString &sceneFile, QWidget *parent)
    : QDialog(parent)
    , m_scene(scene)
    , m_sceneFile(sceneFile)
    , m_job(new session::SequenceExportJob(this)) {
    setWindowTitle(tr("Export"));
    const doc::TimeSettings &t = scene.timeSettings();
    auto spin = [](int value) {
        auto *box = new QSpinBox;
        box->setRange(-kFrameLimit, kFrameLimit);
        box->setValue(value);
        return box;
    };
    m_start = spin(wholeFrame(std::ceil(t.start)));
    m_end = spin(wholeFrame(std::floor(t.end)));
    m_step = spin(1);
    m_step->setRange(1, 100000);
    const QFileInfo file(sceneFile);
    const QString base = sceneFile.isEmpty() ? QStringLiteral("untitled") : file.completeBaseName();
    const QString folder = sceneFile.isEmpty() ? QDir::homePath() : file.absolutePath();
    // A sequence gets a folder of its own; a .usda is one file next to the scene.
    m_defaultObjPath = QDir(folder).filePath(base + QStringLiteral("/") + base + kObjEnding);
    m_defaultUsdPath = QDir(folder).filePath(base + kUsdEnding);
    m_pattern = new QLineEdit(m_defaultObjPath);
    m_type = new QComboBox;
    m_type->addItem(tr("OBJ sequence (one .obj per frame)"));
    m_type->addItem(tr("USD (single .usda file)"));
    m_type->setToolTip(tr("An OBJ sequence writes one file per frame with a shared .mtl; USD "
                          "writes one .usda whose meshes are sampled at every frame."));
    connect(m_type, &QComboBox::currentIndexChanged, this, &ExportDialog::onTypeChanged);
    connect(m_pattern, &QLineEdit::textEdited, this, &ExportDialog::pickTypeFromPath);
    // Wide enough for a whole path of the default folder, so it is read, not guessed at.
    m_pattern->setMinimumWidth(fontMetrics().horizontalAdvance(m_defaultObjPath) + 24);
    m_browse = new QPushButton(tr("Browse..."));
    m_browse->setObjectName(QStringLiteral("browse"));
    connect(m_browse, &QPushButton::clicked, this, [this] {
        const QString obj = tr("OBJ sequence (*.obj)");
        const QString usd = tr("USD ASCII (*.usda)");
        QString filter = fileType() == UsdFile ? usd : obj;
        const QString path = QFileDialog::getSaveFileName(
            this, tr("Export To"), m_pattern->text(), obj + QStringLiteral(";;") + usd, &filter);
        if (path.isEmpty())
            return;
        m_pattern->setText(path);
        if (path.endsWith(QStringLiteral(".obj"), Qt::CaseInsensitive) ||
            path.endsWith(kUsdEnding, Qt::CaseInsensitive))
            pickTypeFromPath(path);
        else // the filter the user picked says what to add
            m_type->setCurrentIndex(filter == usd ? UsdFile : ObjSequence);
    });
    auto *patternRow = new QHBoxLayout;
    patternRow->addWidget(m_pattern, 1);
    patternRow->addWidget(m_browse);
    m_mode = new QComboBox;
    m_mode->addItems(
        {tr("As set per shape"), tr("Slice"), tr("Projection"), tr("Projection with slice")});
    m_jobs = new QSpinBox;
    m_jobs->setObjectName(QStringLiteral("jobs"));
    m_jobs->setRange(1, 64);
    m_jobs->setValue(std::max(1, QThread::idealThreadCount()));

    m_patternLabel = new QLabel(tr("Files (#### is the frame)"));
    m_jobsLabel = new QLabel(tr("Frames at once"));
    auto *form = new QFormLayout;
    form->addRow(tr("File type"), m_type);
    form->addRow(tr("Start frame"), m_start);
    form->addRow(tr("End frame"), m_end);
    form->addRow(tr("Every"), m_step);
    form->addRow(m_patternLabel, patternRow);
    form->addRow(tr("Geometry"), m_mode);
    form->addRow(m_jobsLabel, m_jobs);
    updateTypeLabels();

    m_progress = new QProgressBar;
    m_progress->setRange(0, 1);
    m_progress->setValue(0);
    m_status = new QLabel;
    m_status->setWordWrap(true);
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);

    auto *buttons = new QDialogButtonBox;
    m_export = buttons->addButton(tr("Export"), QDialogButtonBox::AcceptRole);
    m_cancel = buttons->addButton(tr("Cancel Export"), QDialogButtonBox::ActionRole);
    m_close = buttons->addButton(QDialogButtonBox::Close);
    m_export->setDefault(true);
    connect(m_export, &QPushButton::clicked, this, &ExportDialog::startExport);
    connect(m_cancel, &QPushButton::clicked, m_job, &session::SequenceExportJob::cancel);
    connect(m_close, &QPushButton::clicked, this, &ExportDialog::reject);

    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(m_progress);
    layout->addWidget(m_status);
    layout->addWidget(buttons);

    connect(m_job, &session::SequenceExportJob::frameDone, this,
            [this](int done, int total, const QString &path, bool saved) {
                m_progress->setMaximum(total);
                m_progress->setValue(done);
                m_status->setText(saved ? tr("Saved %1").arg(path)
                                        : tr("Frame %1 of %2 not saved").arg(done).arg(total));
            });
    connect(m_job, &session::SequenceExportJob::frameSampled, this, [this](int done, int total) {
        m_progress->setMaximum(total);
        m_progress->setValue(done);
        m_status->setText(tr("Sampled frame %1 of %2").arg(done).arg(total));
    });
    connect(m_job, &session::SequenceExportJob::finished, this, &ExportDialog::onFinished);
    setExporting(false);
}

ExportDialog::~ExportDialog() = default;

ExportDialog::FileType ExportDialog::fileType() const {
    return m_type->currentIndex() == UsdFile ? UsdFile : ObjSequence;
}

void ExportDialog::onTypeChanged() {
    const bool usd = fileType() == UsdFile;
    const QString path = m_pattern->text().trimmed();
    const bool hasEnding =
        path.endsWith(usd ? kUsdEnding : QStringLiteral(".obj"), Qt::CaseInsensitive);
    if (path == (usd ? m_defaultObjPath : m_defaultUsdPath))
        m_pattern->setText(usd ? m_defaultUsdPath : m_defaultObjPath);
    else if (!hasEnding && !path.isEmpty())
        m_pattern->setText(withEnding(path, usd ? kUsdEnding : kObjEnding));
    updateTypeLabels();
}

void ExportDialog::updateTypeLabels() {
    // The labels say what the fields mean for this type.
    const bool usd = fileType() == UsdFile;
    m_patternLabel->setText(usd ? tr("File") : tr("Files (#### is the frame)"));
    m_jobsLabel->setText(usd ? tr("Threads per frame") : tr("Frames at once"));
    m_jobs->setToolTip(usd ? tr("How many threads compute each frame's meshes: more is faster "
                                "on more processor cores.")
                           : tr("How many frames are computed and written at the same time (one "
                                "thread each): more is faster on more processor cores."));
    m_jobsLabel->setToolTip(m_jobs->toolTip());
}

void ExportDialog::pickTypeFromPath(const QString &path) {
    const QString trimmed = path.trimmed();
    FileType type = fileType();
    if (trimmed.endsWith(kUsdEnding, Qt::CaseInsensitive))
        type = UsdFile;
    else if (trimmed.endsWith(QStringLiteral(".obj"), Qt::CaseInsensitive))
        type = ObjSequence;
    if (type != fileType())
        m_type->setCurrentIndex(type); // the path already has the type's ending: kept as typed
}

bool ExportDialog::isExporting() const {
    return m_job->isRunning();
}

QString ExportDialog::statusText() const {
    return m_status->text();
}

bool ExportDialog::startExport() {
    if (m_job->isRunning())
        return false;
    viz::SequenceExportSettings s;
    std::string error;
    const QString pattern = QFileInfo(m_pattern->text().trimmed()).absoluteFilePath();
    if (fileType() == UsdFile)
        return startUsdExport(pattern);
    if (!pattern.endsWith(QStringLiteral(".obj"), Qt::CaseInsensitive)) {
        m_status->setText(tr("The file name must end in .obj."));
        return false;
    }
    if (!viz::SequencePattern::parse(pattern.toStdString(), s.pattern, &error)) {
        m_status->setText(QString::fromStdString(error));
        return false;
    }
    if (m_end->value() < m_start->value()) {
        m_status->setText(tr("The end frame comes before the start frame."));
        return false;
    }
    for (int f = m_start->value(); f <= m_end->value(); f += m_step->value())
        s.frames.push_back(f);
    if (!s.pattern.hasFrameNumber() && s.frames.size() != 1) {
        m_status->setText(tr("Several frames need #### in the file name for the frame number."));
        return false;
    }
    // The materials come from the scene's whole range too, as the CLI's do, as far as the
    // fields reach (a range to 1e20 is valid; its frames beyond are not exported from here).
    const doc::TimeSettings &t = m_scene.timeSettings();
    for (int f = wholeFrame(std::ceil(t.start)), last = wholeFrame(std::floor(t.end)); f <= last;
         ++f)
        s.materialFrames.push_back(f);
    s.geometry.mode = kModes[std::clamp(m_mode->currentIndex(), 0, 3)];
    s.geometry.threads = 1; // frames run side by side, one thread each
    s.jobs = m_jobs->value();
    s.program = kProgram;
    s.source = sourceName();
    beginExport(ObjSequence, int(s.frames.size()));
    m_job->start(m_scene, s);
    return true;
}

std::string ExportDialog::sourceName() const {
    return m_sceneFile.isEmpty() ? std::string("untitled")
                                 : QFileInfo(m_sceneFile).fileName().toStdString();
}

void ExportDialog::beginExport(FileType type, int frames) {
    m_total = frames;
    m_progress->setRange(0, m_total);
    m_progress->setValue(0);
    m_status->setText(tr("Exporting %n frame(s)...", nullptr, m_total));
    m_runningType = type;
    setExporting(true);
}

bool ExportDialog::startUsdExport(const QString &path) {
    if (!path.endsWith(kUsdEnding, Qt::CaseInsensitive)) {
        m_status->setText(tr("The file name must end in .usda."));
        return false;
    }
    if (QFileInfo(path).isDir()) {
        m_status->setText(tr("%1 is a folder; give the name of the .usda file.").arg(path));
        return false;
    }
    if (m_end->value() < m_start->value()) {
        m_status->setText(tr("The end frame comes before the start frame."));
        return false;
    }
    const QDir folder = QFileInfo(path).absoluteDir();
    if (!folder.exists() && !QDir().mkpath(folder.absolutePath())) {
        m_status->setText(tr("%1: cannot create the folder.").arg(folder.absolutePath()));
        return false;
    }
    viz::UsdExportSettings s;
    for (int f = m_start->value(); f <= m_end->value(); f += m_step->value())
        s.frames.push_back(f);
    s.geometry.mode = kModes[std::clamp(m_mode->currentIndex(), 0, 3)];
    // One file built frame after frame: the threads share each frame's slice.
    s.geometry.threads = m_jobs->value();
    s.program = kProgram;
    s.source = sourceName();
    beginExport(UsdFile, int(s.frames.size()));
    m_job->startUsd(m_scene, s, path);
    return true;
}

void ExportDialog::onFinished(const session::SequenceExportSummary &summary) {
    setExporting(false);
    QString text;
    if (m_runningType == UsdFile) {
        const QString path = QFileInfo(m_pattern->text().trimmed()).absoluteFilePath();
        if (summary.cancelled)
            text = tr("Cancelled: no file written.");
        else if (summary.errors.isEmpty())
            text =
                tr("Exported %1 of %2 frames to %3.").arg(summary.written).arg(m_total).arg(path);
        else
            text = summary.errors.join(QLatin1Char('\n'));
        m_status->setText(text);
        emit exportFinished(summary.complete(m_total));
        return;
    }
    if (summary.cancelled)
        text = tr("Cancelled: %1 of %2 frames written, no partial file left.")
                   .arg(summary.written)
                   .arg(m_total);
    else
        text = tr("Exported %1 of %2 frames to %3.")
                   .arg(summary.written)
                   .arg(m_total)
                   .arg(QFileInfo(m_pattern->text()).absolutePath());
    if (!summary.errors.isEmpty())
        text += QLatin1Char('\n') + summary.errors.join(QLatin1Char('\n'));
    m_status->setText(text);
    emit exportFinished(summary.complete(m_total));
}

void ExportDialog::setExporting(bool exporting) {
    m_export->setEnabled(!exporting);
    m_cancel->setEnabled(exporting);
    m_close->setEnabled(!exporting);
    for (QWidget *w : std::initializer_list<QWidget *>{m_type, m_pattern, m_browse, m_start, m_end,
                                                       m_step, m_mode, m_jobs})
        w->setEnabled(!exporting);
}

void ExportDialog::reject() {
    // Escape or the window's close button while exporting cancels the export first.
    if (m_job->isRunning()) {
        m_job->cancel();
        return;
    }
    QDialog::reject();
}

} // namespace fourveo::ui
