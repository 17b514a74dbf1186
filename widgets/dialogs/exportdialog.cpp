#include "dialogs/exportdialog.h"

#include "export/atomicwrite.h"
#include "export/pointscsv.h"
#include "export/tableexport.h"
#include "export/trackexport.h"
#include "figures/figureexporter.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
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
    for (FigureKind kind : allFigureKinds()) {
        auto *box = new QCheckBox(figureKindTitle(kind), figures);
        box->setChecked(true);
        figureLayout->addWidget(box);
        m_figureBoxes.append({ kind, box });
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

    m_status = new QLabel(this);
    m_status->setWordWrap(true);
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(m_status);

    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    QPushButton *exportButton = buttons->addButton(tr("&Export"), QDialogButtonBox::AcceptRole);
    exportButton->setDefault(true);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(exportButton, &QPushButton::clicked, this, [this] {
        if (exportSelected())
            accept();
    });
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

void ExportDialog::setIncludeTablesAndTracks(bool include) { m_tables->setChecked(include); }

Expected<QStringList> ExportDialog::exportSelected()
{
    const auto fail = [this](const Error &e) {
        m_status->setText(tr("Export failed: %1").arg(e.toString()));
        return e;
    };
    if (!m_run)
        return fail(makeError(tr("nothing to export")));
    QDir dir(m_folder->text().trimmed());
    if (m_folder->text().trimmed().isEmpty() || !dir.mkpath(QStringLiteral(".")))
        return fail(makeError(tr("cannot create the folder"), m_folder->text()));
    const QSizeF size(m_width->value(), m_height->value());
    QStringList written;
    for (const auto &[kind, box] : m_figureBoxes) {
        if (!box->isChecked())
            continue;
        QList<FigureFormat> formats;
        for (const auto &[formatName, formatBox] : m_formatBoxes)
            if (formatBox->isChecked())
                formats << *parseFigureFormat(formatName);
        // Every page (the segment grid has several on a long flight), each built once for all formats.
        const Status s = FigureExporter::exportFigureFiles(
            kind, *m_run, dir.absolutePath(), formats, size, m_dpi->value(), &written);
        if (!s)
            return fail(s.error());
    }
    if (m_tables->isChecked()) {
        const AnalysisResult &r = m_run->result;
        for (const auto &[name, data] : std::initializer_list<std::pair<QString, QByteArray>> {
                 { QStringLiteral("points.csv"), pointsCsv(r) },
                 { QStringLiteral("segments.csv"), segmentsCsv(r) },
                 { QStringLiteral("overall.csv"), overallCsv(r) },
                 { QStringLiteral("segments.md"), segmentsMarkdown(r) },
                 { QStringLiteral("segments.tex"), segmentsLatex(r) } }) {
            const Status s = writeFileAtomically(dir.absoluteFilePath(name), data);
            if (!s)
                return fail(s.error());
            written << name;
        }
        const Status tracks = exportAllTracks(*m_run, dir.absolutePath(), &written);
        if (!tracks)
            return fail(tracks.error());
    }
    m_status->setText(tr("Wrote %n file(s) to %1: %2", nullptr, int(written.size()))
                          .arg(dir.absolutePath(), written.join(QStringLiteral(", "))));
    return written;
}

} // namespace skytrace
