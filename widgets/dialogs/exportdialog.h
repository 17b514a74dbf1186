#pragma once

// The export dialog (DESIGN §10): which figures, which formats, the size (IEEE single / double column
// presets or custom inches), the PNG resolution, the segment colours (Okabe–Ito or the paper's) and the
// output folder; "Export all" also writes the
// tables (CSV, Markdown, LaTeX), points.csv and the tracks (GPX, KML, GeoJSON). It renders from the
// AnalysisRun it is given (shared, so a rerun meanwhile does not change what is exported) with the
// same FigureExporter as the headless run. Every file is written atomically; the first failure is
// shown and nothing already written is removed.
// "Export" checks the folder and, when files of the selection are already there, asks before
// replacing them (how many, which); then the dialog closes and the caller runs request() in the
// background (ExportProgress). exportSelected() writes at once instead (tests, scripts).

#include "analysis/analysisrun.h"
#include "dialogs/exportjob.h"
#include "figures/figureregistry.h"

#include <QDialog>

#include <memory>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace skytrace {

class ExportDialog : public QDialog
{
    Q_OBJECT
public:
    ExportDialog(std::shared_ptr<const AnalysisRun> run, QWidget *parent = nullptr);

    void setOutputFolder(const QString &dir);
    QString outputFolder() const;
    void setFormats(const QStringList &formats); // "png", "pdf", "svg"
    void setFigures(const QList<FigureKind> &kinds); // the others are unchecked
    void setSizeInches(QSizeF inches); // selects "custom" unless it is a preset
    void setDpi(int dpi);
    void setSegmentPalette(SegmentPalette palette); // default: the project's (segmentPaletteFor)
    void setIncludeTablesAndTracks(bool include);

    // The run it exports (the one it was opened with).
    std::shared_ptr<const AnalysisRun> run() const { return m_run; }
    // What is selected, for an ExportJob.
    ExportRequest request() const;
    // The files of the selection that exist in the folder already (what Export asks about).
    QStringList filesToReplace() const;

    // Writes what is selected now; returns the files written (also shown in the dialog) or the error.
    Expected<QStringList> exportSelected();

private slots:
    // Export: the folder can be made, and the user agrees to replace existing files; then accept().
    void confirmAndAccept();

private:
    void updateSizeFields();

    std::shared_ptr<const AnalysisRun> m_run;
    QList<QPair<FigureKind, QCheckBox *>> m_figureBoxes;
    QList<QPair<QString, QCheckBox *>> m_formatBoxes;
    QComboBox *m_sizePreset = nullptr;
    QDoubleSpinBox *m_width = nullptr;
    QDoubleSpinBox *m_height = nullptr;
    QSpinBox *m_dpi = nullptr;
    QComboBox *m_palette = nullptr;
    QLineEdit *m_folder = nullptr;
    QCheckBox *m_tables = nullptr;
    QLabel *m_status = nullptr;
};

} // namespace skytrace
