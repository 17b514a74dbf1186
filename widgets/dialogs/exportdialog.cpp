#include "dialogs/exportdialog.h"

#include "plots/segmentcolors.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>
#include <QStandardPaths>
#include <QVBoxLayout>

namespace skytrace {

namespace {

// An untitled project (the demo copy, a fresh import) exports into the user's documents folder.
QString defaultExportFolder()
{
    QString base = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
    if (base.isEmpty())
        base = QDir::homePath();
    return base + QStringLiteral("/skytrace-export");
}

} // namespace

ExportDialog::ExportDialog(std::shared_ptr<const AnalysisRun> run, QWidget *parent)
    : QDialog(parent)
    , m_run(std::move(run))
{
    setWindowTitle(tr("Export Figures and Tables"));
    auto *layout = new QVBoxLayout(this);

    auto *figures = new QGroupBox(tr("Figures"), this);
    auto *figureLayout = new QHBoxLayout(figures);
    for (const FigureName &figure : figureNames()) {
        auto *box = new QCheckBox(QCoreApplication::translate("Figures", figure.title), figures);
        box->setChecked(true);
        figureLayout->addWidget(box);
        m_figureBoxes.append({ figure.kind, box });
    }
    layout->addWidget(figures);

    auto *form = new QFormLayout;
    auto *formats = new QHBoxLayout;
    for (const QString &format : { QStringLiteral("png"), QStringLiteral("pdf"), QStringLiteral("svg") }) {
        auto *box = new QCheckBox(format.toUpper(), this);
        box->setChecked(true);
        formats->addWidget(box);
        m_formatBoxes.append({ format, box });
    }
    form->addRow(tr("Formats"), formats);

    m_sizePreset = new QComboBox(this);
    for (const FigureSizePreset &preset : figureSizePresets())
        m_sizePreset->addItem(preset.name, preset.inches);
    m_sizePreset->addItem(tr("Custom"));
    m_sizePreset->setCurrentIndex(std::min(1, m_sizePreset->count() - 1)); // double column
    form->addRow(tr("Size"), m_sizePreset);
    auto *size = new QHBoxLayout;
    m_width = new QDoubleSpinBox(this);
    m_height = new QDoubleSpinBox(this);
    for (QDoubleSpinBox *spin : { m_width, m_height }) {
        spin->setRange(1.0, 40.0);
        spin->setDecimals(2);
        spin->setSingleStep(0.1);
        spin->setSuffix(tr(" in"));
        size->addWidget(spin);
    }
    form->addRow(tr("Width × height"), size);
    m_dpi = new QSpinBox(this);
    m_dpi->setRange(50, 2400);
    m_dpi->setValue(300);
    m_dpi->setSuffix(tr(" dpi"));
    form->addRow(tr("PNG resolution"), m_dpi);
    m_palette = new QComboBox(this);
    m_palette->setObjectName(QStringLiteral("segmentColours"));
    m_palette->addItem(tr("Okabe–Ito (colour-blind safe)"), int(SegmentPalette::OkabeIto));
    m_palette->addItem(tr("Paper (CT red, CA green, CV yellow)"), int(SegmentPalette::Paper));
    m_palette->setToolTip(tr("The colours of the segment bands and panels in the figures. The paper's red "
                             "and green look alike to many readers with a colour-vision deficiency."));
    m_palette->setCurrentIndex(
        m_palette->findData(int(m_run ? segmentPaletteFor(m_run->project) : SegmentPalette::OkabeIto)));
    form->addRow(tr("Segment colours"), m_palette);

    auto *folderRow = new QHBoxLayout;
    m_folder = new QLineEdit(this);
    const QString projectDir = m_run && !m_run->project.filePath.isEmpty()
        ? QFileInfo(m_run->project.filePath).absolutePath() + QStringLiteral("/export")
        : defaultExportFolder();
    m_folder->setText(projectDir);
    auto *browse = new QPushButton(tr("Browse…"), this);
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString dir = QFileDialog::getExistingDirectory(this, tr("Export to"), m_folder->text());
        if (!dir.isEmpty())
            m_folder->setText(dir);
    });
    folderRow->addWidget(m_folder);
    folderRow->addWidget(browse);
    form->addRow(tr("Folder"), folderRow);
    m_tables = new QCheckBox(
        tr("Also tables (CSV, Markdown, LaTeX), points.csv and tracks (GPX, KML, GeoJSON)"), this);
    m_tables->setChecked(true);
    form->addRow(QString(), m_tables);
    layout->addLayout(form);

    // The figures and tables are for papers: their labels stay English in every UI language.
    auto *english = new QLabel(tr("Figures and tables are labelled in English, whatever the language of the "
                                  "workbench."),
        this);
    english->setObjectName(QStringLiteral("englishNote"));
    english->setWordWrap(true);
    english->setEnabled(false); // a note, in the palette's muted text colour
    layout->addWidget(english);

    m_status = new QLabel(this);
    m_status->setWordWrap(true);
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(m_status);

    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    QPushButton *exportButton = buttons->addButton(tr("&Export"), QDialogButtonBox::AcceptRole);
    exportButton->setDefault(true);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(exportButton, &QPushButton::clicked, this, &ExportDialog::confirmAndAccept);
    layout->addWidget(buttons);

    connect(m_sizePreset, &QComboBox::currentIndexChanged, this, [this] { updateSizeFields(); });
    updateSizeFields();
    if (!m_run) {
        exportButton->setEnabled(false);
        m_status->setText(tr("Nothing to export: open a project or the demo first."));
    }
}

void ExportDialog::updateSizeFields()
{
    const QVariant inches = m_sizePreset->currentData();
    const bool custom = !inches.isValid();
    m_width->setEnabled(custom);
    m_height->setEnabled(custom);
    if (!custom) {
        m_width->setValue(inches.toSizeF().width());
        m_height->setValue(inches.toSizeF().height());
    }
}

void ExportDialog::setOutputFolder(const QString &dir) { m_folder->setText(dir); }

QString ExportDialog::outputFolder() const { return m_folder->text(); }

void ExportDialog::setFormats(const QStringList &formats)
{
    for (auto &[format, box] : m_formatBoxes)
        box->setChecked(formats.contains(format));
}

void ExportDialog::setFigures(const QList<FigureKind> &kinds)
{
    for (auto &[kind, box] : m_figureBoxes)
        box->setChecked(kinds.contains(kind));
}

void ExportDialog::setSizeInches(QSizeF inches)
{
    int index = m_sizePreset->count() - 1; // custom
    for (int i = 0; i + 1 < m_sizePreset->count(); ++i)
        if (m_sizePreset->itemData(i).toSizeF() == inches)
            index = i;
    m_sizePreset->setCurrentIndex(index);
    m_width->setValue(inches.width());
    m_height->setValue(inches.height());
}

void ExportDialog::setDpi(int dpi) { m_dpi->setValue(dpi); }

void ExportDialog::setSegmentPalette(SegmentPalette palette)
{
    m_palette->setCurrentIndex(m_palette->findData(int(palette)));
}

void ExportDialog::setIncludeTablesAndTracks(bool include) { m_tables->setChecked(include); }

ExportRequest ExportDialog::request() const
{
    ExportRequest r;
    r.folder = QDir(m_folder->text().trimmed()).absolutePath();
    if (m_folder->text().trimmed().isEmpty())
        r.folder.clear();
    for (const auto &[kind, box] : m_figureBoxes)
        if (box->isChecked())
            r.figures << kind;
    for (const auto &[formatName, box] : m_formatBoxes)
        if (box->isChecked())
            r.formats << *parseFigureFormat(formatName);
    r.sizeInches = QSizeF(m_width->value(), m_height->value());
    r.dpi = m_dpi->value();
    r.tablesAndTracks = m_tables->isChecked();
    r.palette = SegmentPalette(m_palette->currentData().toInt());
    return r;
}

QStringList ExportDialog::filesToReplace() const
{
    if (!m_run)
        return {};
    const ExportRequest r = request();
    const QDir dir(r.folder);
    QStringList existing;
    if (r.folder.isEmpty() || !dir.exists())
        return existing;
    for (const QString &name : ExportJob::plannedFiles(*m_run, r))
        if (QFileInfo::exists(dir.filePath(name)))
            existing << name;
    return existing;
}

void ExportDialog::confirmAndAccept()
{
    const ExportRequest r = request();
    if (!m_run)
        return;
    if (r.folder.isEmpty() || !QDir(r.folder).mkpath(QStringLiteral("."))) {
        m_status->setText(tr("Export failed: %1")
                              .arg(makeError(tr("cannot create the folder"), m_folder->text()).toString()));
        return;
    }
    if (ExportJob::plannedFiles(*m_run, r).isEmpty()) {
        m_status->setText(tr("Nothing selected: choose at least one figure and format, or the tables."));
        return;
    }
    const QStringList existing = filesToReplace();
    if (!existing.isEmpty()) {
        constexpr int kListed = 8;
        QStringList listed = existing.mid(0, kListed);
        if (existing.size() > kListed)
            listed << tr("and %n more", nullptr, int(existing.size() - kListed));
        QMessageBox box(QMessageBox::Question, tr("Replace files?"),
            tr("%n file(s) in %1 would be replaced: %2.", nullptr, int(existing.size()))
                .arg(QDir::toNativeSeparators(r.folder), listed.join(QStringLiteral(", "))),
            QMessageBox::NoButton, this);
        box.setObjectName(QStringLiteral("replaceFilesBox"));
        QPushButton *replace = box.addButton(tr("&Replace"), QMessageBox::AcceptRole);
        box.addButton(QMessageBox::Cancel);
        box.setDefaultButton(QMessageBox::Cancel);
        box.exec();
        if (box.clickedButton() != replace) {
            m_status->setText(tr("Nothing exported: choose another folder or replace the files."));
            return;
        }
    }
    accept();
}

Expected<QStringList> ExportDialog::exportSelected()
{
    ExportJob job(m_run, request());
    const Expected<QStringList> written = job.runNow();
    if (!written) {
        m_status->setText(tr("Export failed: %1").arg(written.error().toString()));
        return written;
    }
    m_status->setText(tr("Wrote %n file(s) to %1: %2", nullptr, int(written->size()))
                          .arg(job.request().folder, written->join(QStringLiteral(", "))));
    return written;
}

} // namespace skytrace
