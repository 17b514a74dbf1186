#pragma once

// The export dialog (DESIGN §10): which figures, which formats, the size (IEEE single / double column
// presets or custom inches), the PNG resolution and the output folder; "Export all" also writes the
// tables (CSV, Markdown, LaTeX), points.csv and the tracks (GPX, KML, GeoJSON). It renders from the
// AnalysisRun it is given (shared, so a rerun meanwhile does not change what is exported) with the
// same FigureExporter as the headless run. Every file is written atomically; the first failure is
// shown and nothing already written is removed.

#include "analysis/analysisrun.h"
#include "figures/figurekind.h"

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
    void setIncludeTablesAndTracks(bool include);

    // Writes what is selected; returns the files written (also shown in the dialog) or the error.
    Expected<QStringList> exportSelected();

private:
    void updateSizeFields();

    std::shared_ptr<const AnalysisRun> m_run;
    QList<QPair<FigureKind, QCheckBox *>> m_figureBoxes;
    QList<QPair<QString, QCheckBox *>> m_formatBoxes;
    QComboBox *m_sizePreset = nullptr;
    QDoubleSpinBox *m_width = nullptr;
    QDoubleSpinBox *m_height = nullptr;
    QSpinBox *m_dpi = nullptr;
    QLineEdit *m_folder = nullptr;
    QCheckBox *m_tables = nullptr;
    QLabel *m_status = nullptr;
};

} // namespace skytrace
