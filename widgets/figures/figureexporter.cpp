#include "figures/figureexporter.h"

#include "document/backgroundwork.h"
#include "figures/pngencoder.h"
#include "plots/cdfplot.h"
#include "plots/plotdecimation.h"
#include "plots/segmentcolors.h"
#include "plots/segmentgridplot.h"
#include "plots/speedplot.h"
#include "plots/trajectoryplot.h"
#include "util/atomicwrite.h"

#include "plots/qcpinclude.h"
#include <QBuffer>
#include <QDir>
#include <QElapsedTimer>
#include <QFuture>
#include <QImage>
#include <QPageLayout>
#include <QPageSize>
#include <QPdfWriter>
#include <QSvgGenerator>
#include <QtConcurrent/QtConcurrentRun>

#include <cmath>

namespace skytrace {

namespace {

constexpr double kLogicalDpi = 96.0; // the plot is laid out in 1/96 in units, fonts in points
constexpr qint64 kMaxPixels = 200'000'000;

void layOut(QCustomPlot *plot, const QSize &size)
{
    plot->setViewport(QRect(QPoint(0, 0), size));
    QCPLayoutGrid *layout = plot->plotLayout();
    layout->update(QCPLayoutElement::upPreparation);
    layout->update(QCPLayoutElement::upMargins);
    layout->update(QCPLayoutElement::upLayout);
}

int segmentGridColumnsFor(double widthInches) { return widthInches < 5.0 ? 3 : 4; }

// The filtered segments on a page of the segment grid.
int panelsOnPage(const AnalysisRun &run, int page)
{
    const int all = segmentGridPanelCount(run.result);
    return std::clamp(all - page * kSegmentGridPanelsPerPage, 0, kSegmentGridPanelsPerPage);
}

// The decimation resolution: the finer of half a PNG pixel at dpi and 4 samples a point (PDF, SVG),
// whatever formats are asked for, so that a file is the same whichever others are written with it
// (the figure is built once for all of them).
double resolutionFor(int dpi, double requested)
{
    return requested >= 0 ? requested : exportDecimationResolution(true, dpi, true);
}

// Builds the figure at its final logical size and settles what depends on pixel sizes (equal scale,
// which speed labels fit across their bands), then decimates the long polylines for the final
// ranges and axis rect sizes.
void buildForExport(QCustomPlot *plot, FigureKind kind, const AnalysisRun &run, QSizeF inches, int page,
    double resolution, SegmentPalette palette)
{
    const QSize logical(std::max(1, int(std::lround(inches.width() * kLogicalDpi))),
        std::max(1, int(std::lround(inches.height() * kLogicalDpi))));
    plot->resize(logical);
    PlotStyle style = PlotStyle::printStyle(inches.width());
    style.segmentPalette = palette;
    FigureExporter::renderFigure(kind, run, plot, style, page, resolution);
    layOut(plot, logical);
    if (kind == FigureKind::Speed) {
        // Now with the axis rect's real width (labels and decimation).
        FigureExporter::renderFigure(kind, run, plot, style, 0, resolution);
        layOut(plot, logical);
    }
    if (kind == FigureKind::Trajectory || kind == FigureKind::Segments) {
        // Twice: the new ranges can change the tick labels and so the margins.
        for (int pass = 0; pass < 2; ++pass) {
            for (QCPAxisRect *rect : plot->axisRects())
                applyEqualScale(rect);
            layOut(plot, logical);
        }
    }
    if (resolution <= 0)
        return;
    // The builders decimated for the ranges and sizes they knew (never coarser than the final ones);
    // now for the final ones.
    if (kind == FigureKind::Trajectory) {
        TrajectoryPlotOptions options;
        options.resolution = resolution;
        decimateTrajectoryCurves(plot->axisRect(), trajectoryCurvesIn(plot->axisRect()), run, options);
    } else if (kind == FigureKind::Segments) {
        decimateSegmentGridCurves(plot, run, resolution);
    } else if (kind == FigureKind::Cdf) {
        CdfPlotOptions options = cdfOptionsFor(run.project);
        options.resolution = resolution;
        decimateCdfCurves(cdfGraphsIn(plot, run.result, options), run, options);
    }
}

// Paints the page into `image`, which is made anew unless it already has the page's size (the
// pipeline below paints every page into one of two images instead of allocating one a page).
Status paintPngImage(QCustomPlot *plot, QSizeF inches, int dpi, QImage &image)
{
    const QSize logical = plot->viewport().size();
    const qint64 w = std::llround(inches.width() * dpi);
    const qint64 h = std::llround(inches.height() * dpi);
    if (w * h > kMaxPixels)
        return makeError(
            QStringLiteral("the figure would be %1 × %2 pixels; lower the DPI or the size").arg(w).arg(h));
    if (image.size() != QSize(int(w), int(h)) || image.format() != QImage::Format_ARGB32_Premultiplied) {
        image = QImage(); // before the new one: not both in memory
        image = QImage(int(w), int(h), QImage::Format_ARGB32_Premultiplied);
    }
    if (image.isNull())
        return makeError(QStringLiteral("not enough memory for a %1 × %2 pixel image").arg(w).arg(h));
    const int dpm96 = int(std::lround(kLogicalDpi / 0.0254));
    image.setDotsPerMeterX(dpm96); // fonts resolve at 96 dpi; the painter scale does the rest
    image.setDotsPerMeterY(dpm96);
    image.fill(Qt::white);
    {
        QCPPainter painter(&image);
        if (!painter.isActive())
            return makeError(QStringLiteral("cannot paint the PNG image"));
        painter.setMode(QCPPainter::pmNonCosmetic);
        painter.scale(double(w) / logical.width(), double(h) / logical.height());
        plot->toPainter(&painter, logical.width(), logical.height());
    }
    return Ok {};
}

Expected<QByteArray> renderPng(QCustomPlot *plot, QSizeF inches, int dpi)
{
    QImage image;
    if (Status s = paintPngImage(plot, inches, dpi, image); !s)
        return s.error();
    return encodePng(image, dpi);
}

Expected<QByteArray> renderPdf(QCustomPlot *plot, QSizeF inches, const QString &title)
{
    const QSize logical = plot->viewport().size();
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    {
        QPdfWriter writer(&buffer);
        writer.setResolution(int(kLogicalDpi));
        writer.setCreator(QStringLiteral("Skytrace"));
        writer.setTitle(title);
        const QPageSize page(inches, QPageSize::Inch, QString(), QPageSize::ExactMatch);
        if (!writer.setPageLayout(QPageLayout(page, QPageLayout::Portrait, QMarginsF(0, 0, 0, 0))))
            return makeError(QStringLiteral("invalid PDF page size"));
        QCPPainter painter(&writer);
        if (!painter.isActive())
            return makeError(QStringLiteral("cannot start the PDF"));
        painter.setMode(QCPPainter::pmVectorized);
        painter.setMode(QCPPainter::pmNoCaching);
        painter.setMode(QCPPainter::pmNonCosmetic);
        painter.scale(double(writer.width()) / logical.width(), double(writer.height()) / logical.height());
        plot->toPainter(&painter, logical.width(), logical.height());
        if (!painter.end())
            return makeError(QStringLiteral("the PDF could not be finished"));
    }
    if (!bytes.startsWith("%PDF-"))
        return makeError(QStringLiteral("the PDF writer produced no document"));
    return bytes;
}

Expected<QByteArray> renderSvg(QCustomPlot *plot, const QString &title)
{
    const QSize logical = plot->viewport().size();
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    {
        QSvgGenerator generator;
        generator.setOutputDevice(&buffer);
        generator.setResolution(int(kLogicalDpi)); // width/height attributes in physical units
        generator.setSize(logical);
        generator.setViewBox(QRect(QPoint(0, 0), logical));
        generator.setTitle(title);
        generator.setDescription(QStringLiteral("Generated by Skytrace"));
        QCPPainter painter(&generator);
        if (!painter.isActive())
            return makeError(QStringLiteral("cannot start the SVG"));
        painter.setMode(QCPPainter::pmVectorized);
        painter.setMode(QCPPainter::pmNoCaching);
        painter.setMode(QCPPainter::pmNonCosmetic);
        plot->toPainter(&painter, logical.width(), logical.height());
        if (!painter.end())
            return makeError(QStringLiteral("the SVG could not be finished"));
    }
    if (!bytes.contains("</svg>"))
        return makeError(QStringLiteral("the SVG generator produced no document"));
    return bytes;
}

Expected<QByteArray> checkedRender(QCustomPlot *plot, FigureKind kind, const AnalysisRun &run,
    FigureFormat format, QSizeF sizeInches, int dpi)
{
    const QString title = QStringLiteral("%1 — %2").arg(figureKindTitle(kind), run.project.displayName());
    switch (format) {
    case FigureFormat::Png:
        return renderPng(plot, sizeInches, dpi);
    case FigureFormat::Pdf:
        return renderPdf(plot, sizeInches, title);
    case FigureFormat::Svg:
        return renderSvg(plot, title);
    }
    return makeError(QStringLiteral("unknown figure format"));
}

Status checkedSize(FigureFormat format, QSizeF sizeInches, int dpi)
{
    if (!(sizeInches.width() >= 0.5 && sizeInches.height() >= 0.5 && sizeInches.width() <= 50
            && sizeInches.height() <= 50))
        return makeError(QStringLiteral("figure size %1 × %2 in is outside 0.5…50 in")
                             .arg(sizeInches.width())
                             .arg(sizeInches.height()));
    if (format == FigureFormat::Png && (dpi < 36 || dpi > 2400))
        return makeError(QStringLiteral("%1 dpi is outside 36…2400").arg(dpi));
    return Ok {};
}

Status writeRendered(const Expected<QByteArray> &data, FigureKind kind, const QString &path)
{
    if (!data)
        return makeError(
            QStringLiteral("cannot render the %1 figure: %2").arg(figureKindName(kind), data.error().message),
            path);
    return writeFileAtomically(path, *data);
}

// The PNG pages of exportFigureFiles are encoded and written by a background job while the GUI
// thread paints the next format or page: deflate is a third to a half of a PNG page's time (perf on
// bench_headless), and QCustomPlot's painting cannot leave the GUI thread. One job at a time (a
// submit waits for the previous one), so at most two page images are in memory, and the pages are
// painted into those two in turn: an image allocated per page and freed on the worker cost more in
// page faults than the encoding saved (640 k faults against 54 k on the ten-hour segment grid).
class PngPipeline
{
public:
    PngPipeline() = default;
    PngPipeline(const PngPipeline &) = delete;
    PngPipeline &operator=(const PngPipeline &) = delete;
    ~PngPipeline() { m_job.waitForFinished(); }

    // The image to paint the next page into (not the one the running job encodes).
    QImage &nextImage() { return m_images[m_next]; }

    // The outcome of the previous page (an error stops the export), then nextImage() is encoded and
    // written to `path` by a job. Its name goes into `written` now, in order, and out again if it fails.
    Status submit(int dpi, FigureKind kind, const QString &path, const QString &name, QStringList *written)
    {
        if (Status s = finish(); !s)
            return s;
        m_name = name;
        m_written = written;
        if (m_written)
            *m_written << name;
        // A shallow copy for the job, released before the job reports (so that the next paint into
        // this image does not detach it into a copy).
        m_job = QtConcurrent::run(backgroundPool(), [image = m_images[m_next], dpi, kind, path]() mutable {
            Expected<QByteArray> bytes = encodePng(std::exchange(image, QImage()), dpi);
            const Status s = writeRendered(bytes, kind, path);
            return s ? std::optional<Error>() : std::optional<Error>(s.error());
        });
        m_next = 1 - m_next;
        return Ok {};
    }

    Status finish()
    {
        if (!m_job.isValid())
            return Ok {};
        const std::optional<Error> failed = m_job.result();
        m_job = {};
        if (!failed)
            return Ok {};
        if (m_written)
            m_written->removeOne(m_name);
        return *failed;
    }

private:
    QImage m_images[2];
    int m_next = 0;
    QFuture<std::optional<Error>> m_job;
    QString m_name;
    QStringList *m_written = nullptr;
};

} // namespace

void FigureExporter::renderFigure(FigureKind kind, const AnalysisRun &run, QCustomPlot *plot,
    const PlotStyle &style, int page, double resolution)
{
    plot->setBackground(Qt::white);
    switch (kind) {
    case FigureKind::Trajectory: {
        TrajectoryPlotOptions options;
        options.resolution = resolution;
        buildTrajectoryPlot(plot, run, style, options);
        break;
    }
    case FigureKind::Speed: {
        SpeedPlotOptions options;
        options.resolution = resolution;
        buildSpeedPlot(plot, run, style, options);
        break;
    }
    case FigureKind::Cdf: {
        CdfPlotOptions options = cdfOptionsFor(run.project);
        options.resolution = resolution;
        buildCdfPlot(plot, run, style, options);
        break;
    }
    case FigureKind::Segments: {
        SegmentGridPlotOptions options;
        options.resolution = resolution;
        options.columns = segmentGridColumnsFor(plot->width() / kLogicalDpi);
        options.firstPanel = page * kSegmentGridPanelsPerPage;
        options.maxPanels = kSegmentGridPanelsPerPage;
        buildSegmentGridPlot(plot, run, style, options);
        break;
    }
    }
}

int FigureExporter::pageCount(FigureKind kind, const AnalysisRun &run)
{
    if (kind != FigureKind::Segments)
        return 1;
    const int panels = segmentGridPanelCount(run.result);
    return std::max(1, (panels + kSegmentGridPanelsPerPage - 1) / kSegmentGridPanelsPerPage);
}

QString FigureExporter::fileName(FigureKind kind, FigureFormat format, int page)
{
    const QString stem
        = page > 0 ? QStringLiteral("%1-%2").arg(figureKindName(kind)).arg(page + 1) : figureKindName(kind);
    return stem + QLatin1Char('.') + figureFormatSuffix(format);
}

Expected<QByteArray> FigureExporter::renderFigureData(FigureKind kind, const AnalysisRun &run,
    FigureFormat format, QSizeF sizeInches, int dpi, int page, double resolution)
{
    if (Status s = checkedSize(format, sizeInches, dpi); !s)
        return s.error();
    QCustomPlot plot;
    buildForExport(
        &plot, kind, run, sizeInches, page, resolutionFor(dpi, resolution), segmentPaletteFor(run.project));
    return checkedRender(&plot, kind, run, format, sizeInches, dpi);
}

Status FigureExporter::exportFigure(FigureKind kind, const AnalysisRun &run, const QString &path,
    FigureFormat format, QSizeF sizeInches, int dpi, int page, double resolution)
{
    return writeRendered(renderFigureData(kind, run, format, sizeInches, dpi, page, resolution), kind, path);
}

QSizeF FigureExporter::figureSize(FigureKind kind, const AnalysisRun &run, QSizeF requested, int page)
{
    if (kind != FigureKind::Segments)
        return requested;
    const double width = requested.width();
    const int columns = segmentGridColumnsFor(width);
    const int rows = std::max(1, (panelsOnPage(run, page) + columns - 1) / columns);
    // Square-ish panels plus a title line each.
    return { width, std::clamp(rows * (width / columns * 0.92 + 0.16), 1.0, 20.0) };
}

Expected<std::unique_ptr<QCustomPlot>> FigureExporter::buildPage(FigureKind kind, const AnalysisRun &run,
    QSizeF pageSize, int dpi, int page, const QList<FigureFormat> &formats, double resolution,
    std::optional<SegmentPalette> palette)
{
    for (FigureFormat format : formats)
        if (Status s = checkedSize(format, pageSize, dpi); !s)
            return makeError(QStringLiteral("cannot render the %1 figure: %2")
                                 .arg(figureKindName(kind), s.error().message),
                fileName(kind, format, page));
    auto plot = std::make_unique<QCustomPlot>();
    buildForExport(plot.get(), kind, run, pageSize, page, resolutionFor(dpi, resolution),
        palette.value_or(segmentPaletteFor(run.project)));
    return plot;
}

Status FigureExporter::writePage(QCustomPlot *plot, FigureKind kind, const AnalysisRun &run,
    FigureFormat format, QSizeF pageSize, int dpi, const QString &path)
{
    return writeRendered(checkedRender(plot, kind, run, format, pageSize, dpi), kind, path);
}

Status FigureExporter::exportFigureFiles(FigureKind kind, const AnalysisRun &run, const QString &dir,
    const QList<FigureFormat> &formats, QSizeF sizeInches, int dpi, QStringList *written, double resolution)
{
    const QDir out(dir);
    PngPipeline png;
    for (int page = 0; page < pageCount(kind, run); ++page) {
        const QSizeF size = figureSize(kind, run, sizeInches, page);
        // Built once, rendered to every format.
        auto plot = buildPage(kind, run, size, dpi, page, formats, resolution);
        if (!plot) {
            Error e = plot.error();
            e.file = out.absoluteFilePath(e.file);
            return e;
        }
        for (FigureFormat format : formats) {
            const QString name = fileName(kind, format, page);
            const QString path = out.absoluteFilePath(name);
            if (format == FigureFormat::Png) {
                if (Status s = paintPngImage(plot->get(), size, dpi, png.nextImage()); !s)
                    return writeRendered(s.error(), kind, path);
                if (Status s = png.submit(dpi, kind, path, name, written); !s)
                    return s;
                continue;
            }
            if (Status s = writePage(plot->get(), kind, run, format, size, dpi, path); !s)
                return s;
            if (written)
                *written << name;
        }
    }
    return png.finish();
}

Status FigureExporter::exportAllFigures(const AnalysisRun &run, const QString &dir,
    const QStringList &formats, QSizeF sizeInches, int dpi, QStringList *written,
    QList<std::pair<FigureKind, double>> *msPerFigure, double resolution)
{
    QList<FigureFormat> parsed;
    for (const QString &name : formats) {
        const auto f = parseFigureFormat(name);
        if (!f)
            return makeError(QStringLiteral("unknown figure format \"%1\" (png, pdf, svg)").arg(name));
        if (!parsed.contains(*f))
            parsed << *f;
    }
    if (parsed.isEmpty())
        return Ok {};
    for (FigureKind kind : allFigureKinds()) {
        // A truth-only experiment has no errors: no CDF figure rather than empty axes.
        if (kind == FigureKind::Cdf && run.result.paired == 0)
            continue;
        QElapsedTimer timer;
        timer.start();
        if (Status s = exportFigureFiles(kind, run, dir, parsed, sizeInches, dpi, written, resolution); !s)
            return s;
        if (msPerFigure)
            msPerFigure->append({ kind, timer.nsecsElapsed() / 1e6 });
    }
    return Ok {};
}

} // namespace skytrace
