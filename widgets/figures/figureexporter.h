#pragma once

// Renders the figures of an AnalysisRun to PNG (at a DPI), PDF and SVG (both vector: QPdfWriter /
// QSvgGenerator with a QCPPainter in pmVectorized mode) at a size in inches, with print fonts
// (PlotStyle::printStyle). Every file is written atomically: rendered into memory first, then
// saved with writeFileAtomically, so a figure that fails to render leaves no file behind and the
// call returns an Error naming the file. Used by the GUI export dialog and the headless run.
// Needs a QApplication (widgets); the headless run uses the offscreen platform.

#include "analysis/analysisrun.h"
#include "figures/figurekind.h"
#include "plots/plotstyle.h"
#include "util/expected.h"

#include <QByteArray>
#include <QSizeF>
#include <QStringList>

#include <utility>

class QCustomPlot;

namespace skytrace {

class FigureExporter
{
public:
    // Fills plot with figure `kind` (what the GUI preview shows; the views use the builders in
    // plots/ directly). Does not replot.
    static void renderFigure(
        FigureKind kind, const AnalysisRun &run, QCustomPlot *plot, const PlotStyle &style);

    // The file's bytes, or an Error. sizeInches must be positive; dpi 36…2400 (PNG only).
    static Expected<QByteArray> renderFigureData(
        FigureKind kind, const AnalysisRun &run, FigureFormat format, QSizeF sizeInches, int dpi);

    // Renders and writes path atomically.
    static Status exportFigure(FigureKind kind, const AnalysisRun &run, const QString &path,
        FigureFormat format, QSizeF sizeInches, int dpi);

    // The size exportAllFigures uses for a kind: `requested` for all but the segment grid, which
    // keeps the width and takes the height its rows need.
    static QSizeF figureSize(FigureKind kind, const AnalysisRun &run, QSizeF requested);

    // All four figures (no cdf without paired estimates) in every format into dir as <kind>.<suffix>;
    // formats as on the command line ("png", "pdf", "svg"). The height of sizeInches is used for all but the
    // segment grid, which keeps the width and takes its own height. Appends the written file names to
    // *written and, when given, the milliseconds each figure took to *msPerFigure.
    static Status exportAllFigures(const AnalysisRun &run, const QString &dir, const QStringList &formats,
        QSizeF sizeInches, int dpi, QStringList *written = nullptr,
        QList<std::pair<FigureKind, double>> *msPerFigure = nullptr);
};

} // namespace skytrace
