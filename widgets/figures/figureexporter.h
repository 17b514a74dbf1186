#pragma once

// Renders the figures of an AnalysisRun to PNG (at a DPI), PDF and SVG (both vector: QPdfWriter /
// QSvgGenerator with a QCPPainter in pmVectorized mode) at a size in inches, with print fonts
// (PlotStyle::printStyle). Every file is written atomically: rendered into memory first, then
// saved with writeFileAtomically, so a figure that fails to render leaves no file behind and the
// call returns an Error naming the file. Used by the GUI export dialog and the headless run.
// Long polylines are decimated (issue #13, plots/plotdecimation.h) to the finer of half a PNG pixel
// at the DPI and 4 samples a point (PDF, SVG), whichever formats are written.
// Needs a QApplication (widgets); the headless run uses the offscreen platform.

#include "analysis/analysisrun.h"
#include "export/figurenames.h"
#include "plots/plotstyle.h"
#include "util/expected.h"

#include <QByteArray>
#include <QSizeF>
#include <QStringList>

#include <memory>
#include <optional>
#include <utility>

class QCustomPlot;

namespace skytrace {

class FigureExporter
{
public:
    // Fills plot with figure `kind` (what the GUI preview shows; the views use the builders in
    // plots/ directly). Does not replot. page: for the segment grid, which panels
    // (kSegmentGridPanelsPerPage a page); the other figures have one page.
    // resolution: decimation of the long polylines in samples per logical pixel
    // (plots/plotdecimation.h), 0 = every sample.
    static void renderFigure(FigureKind kind, const AnalysisRun &run, QCustomPlot *plot,
        const PlotStyle &style, int page = 0, double resolution = 0);

    // Pages of a figure (the registry row's; the segment grid has one per kSegmentGridPanelsPerPage
    // filtered segments, at least one), the others one.
    static int pageCount(FigureKind kind, const AnalysisRun &run);
    // The file name of a page (figureFileName): "segments.png", "segments-2.png", …
    static QString fileName(FigureKind kind, FigureFormat format, int page = 0);

    // resolution (here and below): < 0 decimates the long polylines for the format(s) and DPI
    // (automatic), 0 draws every sample, > 0 uses that many samples per logical pixel.
    static constexpr double kAutomaticResolution = -1;

    // The file's bytes, or an Error. sizeInches must be positive; dpi 36…2400 (PNG only).
    static Expected<QByteArray> renderFigureData(FigureKind kind, const AnalysisRun &run, FigureFormat format,
        QSizeF sizeInches, int dpi, int page = 0, double resolution = kAutomaticResolution);

    // Renders and writes path atomically.
    static Status exportFigure(FigureKind kind, const AnalysisRun &run, const QString &path,
        FigureFormat format, QSizeF sizeInches, int dpi, int page = 0,
        double resolution = kAutomaticResolution);

    // The size exportAllFigures uses for a page: the registry row's pageSize, else `requested` (the
    // segment grid keeps the width and takes the height the rows of that page need).
    static QSizeF figureSize(FigureKind kind, const AnalysisRun &run, QSizeF requested, int page = 0);

    // Every page of one figure in every format into dir (fileName), each page built once on this (the
    // GUI) thread and painted, encoded and written to each format by a job on Qt's global thread pool
    // while the next page is built (figureexporter.cpp, PagePipeline: for the headless run and the
    // benchmarks, not for the GUI, whose own painting needs that pool); sizes from figureSize. Appends
    // the written file names to *written, in page and format order. On failure the files it wrote are
    // the listed ones.
    static Status exportFigureFiles(FigureKind kind, const AnalysisRun &run, const QString &dir,
        const QList<FigureFormat> &formats, QSizeF sizeInches, int dpi, QStringList *written = nullptr,
        double resolution = kAutomaticResolution);

    // One page of a figure built for export at pageSize (figureSize of that page), ready to be written
    // in each format with writePage; checks the size and DPI for every format first. Lets a caller
    // (ExportJob) return to the event loop between pages and formats. palette: the segment colours
    // (default: the project's "export.segment_colours", plots/segmentcolors.h), as everywhere here.
    static Expected<std::unique_ptr<QCustomPlot>> buildPage(FigureKind kind, const AnalysisRun &run,
        QSizeF pageSize, int dpi, int page, const QList<FigureFormat> &formats,
        double resolution = kAutomaticResolution, std::optional<SegmentPalette> palette = std::nullopt);
    // Renders a page built by buildPage in one format and writes path atomically.
    static Status writePage(QCustomPlot *plot, FigureKind kind, const AnalysisRun &run, FigureFormat format,
        QSizeF pageSize, int dpi, const QString &path);

    // Every figure of the registry (less those its row skips for the run, such as the CDF without
    // paired estimates) in every format into dir, as
    // exportFigureFiles writes one; formats as on the command line ("png", "pdf", "svg"). Appends the
    // written file names to *written and, when given, the milliseconds spent on each figure to
    // *msPerFigure: its pages' building on this thread plus their painting and writing on the pool's
    // threads, where the pages of consecutive figures run side by side (the sum can exceed the wall
    // time).
    static Status exportAllFigures(const AnalysisRun &run, const QString &dir, const QStringList &formats,
        QSizeF sizeInches, int dpi, QStringList *written = nullptr,
        QList<std::pair<FigureKind, double>> *msPerFigure = nullptr,
        double resolution = kAutomaticResolution);
};

} // namespace skytrace
