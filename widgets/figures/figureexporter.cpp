#include "figures/figureexporter.h"

#include "export/figurelimits.h"
#include "figures/figureregistry.h"
#include "figures/pngencoder.h"
#include "plots/plotdecimation.h"
#include "plots/segmentcolors.h"
#include "util/atomicwrite.h"

#include "plots/qcpinclude.h"
#include <QBuffer>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QImage>
#include <QPageLayout>
#include <QPageSize>
#include <QPdfWriter>
#include <QSemaphore>
#include <QSvgGenerator>
#include <QThread>
#include <QThreadPool>

#include <atomic>
#include <chrono>
#include <cmath>
#include <deque>
#include <future>
#include <map>

namespace skytrace {

namespace {

constexpr double kLogicalDpi = kFigureLogicalDpi;
constexpr qint64 kMaxPixels = kMaxFigurePixels;

// The decimation resolution: the finer of half a PNG pixel at dpi and 4 samples a point (PDF, SVG),
// whatever formats are asked for, so that a file is the same whichever others are written with it
// (the figure is built once for all of them).
double resolutionFor(int dpi, double requested)
{
    return requested >= 0 ? requested : exportDecimationResolution(true, dpi, true);
}

// Builds the figure at its final logical size and settles what depends on pixel sizes (equal scale,
// which speed labels fit across their bands), then decimates the long polylines for the final
// ranges and axis rect sizes: the registry row's build, settle and redecimate (figureregistry.h).
void buildForExport(QCustomPlot *plot, FigureKind kind, const AnalysisRun &run, QSizeF inches, int page,
    double resolution, SegmentPalette palette)
{
    const FigureInfo &figure = figureInfo(kind);
    const QSize logical(std::max(1, int(std::lround(inches.width() * kLogicalDpi))),
        std::max(1, int(std::lround(inches.height() * kLogicalDpi))));
    plot->resize(logical);
    PlotStyle style = PlotStyle::printStyle(inches.width());
    style.segmentPalette = palette;
    FigureExporter::renderFigure(kind, run, plot, style, page, resolution);
    layOutFigure(plot, logical);
    if (figure.settle)
        figure.settle(plot, run, style, logical, resolution);
    // The builders decimated for the ranges and sizes they knew (never coarser than the final ones);
    // now for the final ones.
    if (resolution > 0 && figure.redecimate)
        figure.redecimate(plot, run, resolution);
}

// The page painted into a new image (white, premultiplied ARGB32) at dpi, or an Error.
Expected<QImage> paintPngImage(QCustomPlot *plot, QSizeF inches, int dpi)
{
    const QSize logical = plot->viewport().size();
    const qint64 w = std::llround(inches.width() * dpi);
    const qint64 h = std::llround(inches.height() * dpi);
    if (w * h > kMaxPixels)
        return makeError(
            QStringLiteral("the figure would be %1 × %2 pixels; lower the DPI or the size").arg(w).arg(h));
    QImage image(int(w), int(h), QImage::Format_ARGB32_Premultiplied);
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
    return image;
}

// Paints and encodes a PNG page. Called outside Qt's global pool (the export dialog's steps and
// renderFigureData, on the GUI thread), it does so on one of the pool's threads and waits: Qt 6.4's
// raster engine splits large fills across that pool unless the painter is one of its threads, and
// the hand-offs made the ten-hour speed figure 3.2 s instead of 0.35 s (see PagePipeline below).
// The calling thread is blocked meanwhile, so nothing else touches the plot; the wait is a
// std::future's, which never runs the job on the waiting thread.
Expected<QByteArray> renderPng(QCustomPlot *plot, QSizeF inches, int dpi)
{
    const auto paintAndEncode = [plot, inches, dpi]() -> Expected<QByteArray> {
        const Expected<QImage> image = paintPngImage(plot, inches, dpi);
        if (!image)
            return image.error();
        return encodePng(*image, dpi);
    };
    QThreadPool *pool = QThreadPool::globalInstance();
    if (pool->contains(QThread::currentThread()))
        return paintAndEncode();
    std::promise<Expected<QByteArray>> done;
    std::future<Expected<QByteArray>> result = done.get_future();
    pool->start([&] { done.set_value(paintAndEncode()); });
    return result.get();
}

// Qt's PDF engine writes a stroke as a PDF stroke only for an opaque pen; any other pen it turns into
// filled outlines, every dot of a dotted line a path of its own. The grid's dotted 40/255 black made a
// ten-hour segment-grid page a 3.4 MB content stream (122 k path points, most of the page's time in
// stroking and deflate) and a 470 kB file. While a PDF is painted, every grid pen that is not opaque
// takes the colour it has over the plot's white background, opaque: the same colour
// wherever the grid crosses the background, a hair lighter where it crosses a band or a basemap.
// 72 kB for that page. SVG keeps the transparency (it strokes dots natively).
class OpaqueGridPens
{
public:
    explicit OpaqueGridPens(QCustomPlot *plot)
    {
        const QColor background(Qt::white); // renderFigure's
        for (QCPAxisRect *rect : plot->axisRects())
            for (QCPAxis *axis : rect->axes()) {
                QCPGrid *grid = axis->grid();
                m_saved.push_back({ grid, grid->pen(), grid->subGridPen(), grid->zeroLinePen() });
                grid->setPen(opaque(grid->pen(), background));
                grid->setSubGridPen(opaque(grid->subGridPen(), background));
                grid->setZeroLinePen(opaque(grid->zeroLinePen(), background));
            }
    }
    OpaqueGridPens(const OpaqueGridPens &) = delete;
    OpaqueGridPens &operator=(const OpaqueGridPens &) = delete;
    ~OpaqueGridPens()
    {
        for (const Saved &s : m_saved) {
            s.grid->setPen(s.pen);
            s.grid->setSubGridPen(s.subGridPen);
            s.grid->setZeroLinePen(s.zeroLinePen);
        }
    }

private:
    static QPen opaque(QPen pen, const QColor &background)
    {
        const QColor c = pen.color();
        if (pen.style() == Qt::NoPen || pen.brush().style() != Qt::SolidPattern || c.alpha() == 255)
            return pen;
        const double a = c.alphaF();
        pen.setColor(QColor::fromRgbF(float(a * c.redF() + (1 - a) * background.redF()),
            float(a * c.greenF() + (1 - a) * background.greenF()),
            float(a * c.blueF() + (1 - a) * background.blueF())));
        return pen;
    }
    struct Saved
    {
        QCPGrid *grid;
        QPen pen, subGridPen, zeroLinePen;
    };
    std::vector<Saved> m_saved;
};

Expected<QByteArray> renderPdf(QCustomPlot *plot, QSizeF inches, const QString &title)
{
    const OpaqueGridPens opaqueGrid(plot);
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

QString figureTitle(FigureKind kind, const AnalysisRun &run)
{
    return QStringLiteral("%1 — %2").arg(figureKindTitle(kind), run.project.displayName());
}

Expected<QByteArray> render(
    QCustomPlot *plot, FigureFormat format, QSizeF sizeInches, int dpi, const QString &title)
{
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

// The pages of exportFigureFiles / exportAllFigures are painted, encoded and written by jobs on Qt's
// global thread pool while the GUI thread builds the next pages (a QCustomPlot is a widget: it can
// only be made and destroyed there).
// - Why Qt's global pool: Qt 6.4's raster engine splits every fill of more than 96 spans across that
//   pool and waits for the pieces (QT_THREAD_PARALLEL_FILLS in qdrawhelper.cpp), unless the painting
//   thread is one of the pool's own threads. On this two-core VM each hand-off costs futex round
//   trips: the ten-hour speed figure's PNG (1,715 full-height bands) took 3.2 s painted on the GUI
//   thread and 0.35 s, the same pixels, on a pool thread (bench_headless).
// - Threads: a page's plot is touched by its job alone, from submit until its outcome is collected
//   (the future's handover orders the accesses); QCustomPlot::toPainter sets the viewport, lays out
//   and draws with pixmap caching off, and sends no events. QPainter on a QImage, QPdfWriter or
//   QSvgGenerator outside the GUI thread is supported by Qt. The plot is destroyed on the GUI thread.
// - At most as many pages painting as the pool has threads (a page image each); a thread takes the
//   next page as soon as its job ends. Outcomes are collected in submission order, so the written
//   list keeps the order of pages and formats. After a failure no further page is painted, and the
//   files of pages that were already out are removed again: the export leaves the files it lists.
// - Not for the GUI's export dialog (ExportJob): while the pool's threads are busy with pages, the GUI
//   thread's own large fills would wait for them.
class PagePipeline
{
public:
    // The files of one built page, in the order of `formats`.
    struct Page
    {
        FigureKind kind = FigureKind::Trajectory;
        std::unique_ptr<QCustomPlot> plot;
        QSizeF size;
        int dpi = 300;
        QString title;
        QList<FigureFormat> formats;
        QStringList paths, names;
    };

    explicit PagePipeline(QStringList *written)
        : m_written(written)
        , m_running(
              std::make_shared<QSemaphore>(std::max(1, QThreadPool::globalInstance()->maxThreadCount())))
    { }
    PagePipeline(const PagePipeline &) = delete;
    PagePipeline &operator=(const PagePipeline &) = delete;
    ~PagePipeline() { (void)finish(); }

    // Hands the page to a job once a thread of the pool is free (a long page, the ten-hour
    // trajectory, does not hold back the pages after it: outcomes are collected in order, but a
    // thread is taken again as soon as its job ends); an earlier page's error stops the export.
    Status submit(Page page)
    {
        collectFinished();
        while (!m_failed && m_out.size() >= kMaxUncollected)
            collectOldest();
        if (m_failed)
            return *m_failed;
        m_running->acquire();
        auto done = std::make_shared<std::promise<Outcome>>();
        m_out.push_back({ std::move(page), done->get_future() });
        Page *p = &m_out.back().page; // a deque keeps its elements in place while others come and go
        QThreadPool::globalInstance()->start([p, done, stop = m_stop, running = m_running] {
            Outcome o = renderPage(*p, *stop);
            if (o.error)
                *stop = true; // the pages after it are not painted (they are removed when collected)
            done->set_value(std::move(o));
            running->release();
        });
        return Ok {};
    }

    // Waits for every page out; the first error in submission order.
    Status finish()
    {
        while (!m_out.empty())
            collectOldest();
        if (m_failed)
            return *m_failed;
        return Ok {};
    }

    // Milliseconds the jobs spent on each kind, on their threads (pages run side by side).
    const std::map<FigureKind, double> &jobMs() const { return m_jobMs; }

private:
    struct Outcome
    {
        int done = 0; // files written, in the order of the page's formats
        std::optional<Error> error;
        double ms = 0;
    };
    struct Out
    {
        Page page;
        std::future<Outcome> outcome;
    };

    static Outcome renderPage(const Page &page, const std::atomic_bool &stop)
    {
        QElapsedTimer timer;
        timer.start();
        Outcome o;
        if (!stop) {
            for (int i = 0; i < page.formats.size(); ++i) {
                const Expected<QByteArray> data
                    = render(page.plot.get(), page.formats[i], page.size, page.dpi, page.title);
                if (const Status s = writeRendered(data, page.kind, page.paths[i]); !s) {
                    o.error = s.error();
                    break;
                }
                ++o.done;
            }
        }
        o.ms = timer.nsecsElapsed() / 1e6;
        return o;
    }

    // The outcomes at the front that are in.
    void collectFinished()
    {
        while (!m_out.empty()
            && m_out.front().outcome.wait_for(std::chrono::seconds(0)) == std::future_status::ready)
            collectOldest();
    }

    void collectOldest()
    {
        // A std::future: waiting never runs the job on this thread. The job points into the element,
        // so it is moved out only afterwards.
        const Outcome o = m_out.front().outcome.get();
        Out out = std::move(m_out.front());
        m_out.pop_front();
        m_jobMs[out.page.kind] += o.ms;
        if (m_failed) {
            for (int i = 0; i < o.done; ++i)
                QFile::remove(out.page.paths[i]);
        } else {
            if (m_written)
                *m_written << out.page.names.mid(0, o.done);
            if (o.error) {
                m_failed = o.error;
                *m_stop = true;
            }
        }
        // out.page.plot is destroyed here, on the GUI thread.
    }

    // Finished pages waiting behind an unfinished one keep their plots until collected: a bound.
    static constexpr std::size_t kMaxUncollected = 16;

    QStringList *m_written = nullptr;
    const std::shared_ptr<QSemaphore> m_running; // a permit per thread of the pool
    std::deque<Out> m_out;
    std::optional<Error> m_failed;
    std::shared_ptr<std::atomic_bool> m_stop = std::make_shared<std::atomic_bool>(false);
    std::map<FigureKind, double> m_jobMs;
};

} // namespace

void FigureExporter::renderFigure(FigureKind kind, const AnalysisRun &run, QCustomPlot *plot,
    const PlotStyle &style, int page, double resolution)
{
    plot->setBackground(Qt::white);
    figureInfo(kind).build(plot, run, style, page, resolution);
}

int FigureExporter::pageCount(FigureKind kind, const AnalysisRun &run)
{
    const FigureInfo &figure = figureInfo(kind);
    return figure.pages ? std::max(1, figure.pages(run)) : 1;
}

QString FigureExporter::fileName(FigureKind kind, FigureFormat format, int page)
{
    return figureFileName(kind, format, page);
}

Expected<QByteArray> FigureExporter::renderFigureData(FigureKind kind, const AnalysisRun &run,
    FigureFormat format, QSizeF sizeInches, int dpi, int page, double resolution)
{
    if (Status s = checkedSize(format, sizeInches, dpi); !s)
        return s.error();
    QCustomPlot plot;
    buildForExport(
        &plot, kind, run, sizeInches, page, resolutionFor(dpi, resolution), segmentPaletteFor(run.project));
    return render(&plot, format, sizeInches, dpi, figureTitle(kind, run));
}

Status FigureExporter::exportFigure(FigureKind kind, const AnalysisRun &run, const QString &path,
    FigureFormat format, QSizeF sizeInches, int dpi, int page, double resolution)
{
    return writeRendered(renderFigureData(kind, run, format, sizeInches, dpi, page, resolution), kind, path);
}

QSizeF FigureExporter::figureSize(FigureKind kind, const AnalysisRun &run, QSizeF requested, int page)
{
    const FigureInfo &figure = figureInfo(kind);
    return figure.pageSize ? figure.pageSize(run, requested, page) : requested;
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
    return writeRendered(render(plot, format, pageSize, dpi, figureTitle(kind, run)), kind, path);
}

namespace {

// Builds every page of one figure on this (the GUI) thread and hands each to the pipeline; adds the
// building time to *buildMs.
Status submitFigure(PagePipeline &pipeline, FigureKind kind, const AnalysisRun &run, const QDir &out,
    const QList<FigureFormat> &formats, QSizeF sizeInches, int dpi, double resolution, double *buildMs)
{
    for (int page = 0; page < FigureExporter::pageCount(kind, run); ++page) {
        QElapsedTimer timer;
        timer.start();
        PagePipeline::Page p;
        p.kind = kind;
        p.size = FigureExporter::figureSize(kind, run, sizeInches, page);
        p.dpi = dpi;
        p.title = figureTitle(kind, run);
        p.formats = formats;
        for (FigureFormat format : formats) {
            p.names << FigureExporter::fileName(kind, format, page);
            p.paths << out.absoluteFilePath(p.names.back());
        }
        // Built once, rendered to every format.
        auto plot = FigureExporter::buildPage(kind, run, p.size, dpi, page, formats, resolution);
        if (!plot) {
            Error e = plot.error();
            e.file = out.absoluteFilePath(e.file);
            return e;
        }
        p.plot = std::move(plot).value();
        *buildMs += timer.nsecsElapsed() / 1e6;
        if (Status s = pipeline.submit(std::move(p)); !s)
            return s;
    }
    return Ok {};
}

} // namespace

Status FigureExporter::exportFigureFiles(FigureKind kind, const AnalysisRun &run, const QString &dir,
    const QList<FigureFormat> &formats, QSizeF sizeInches, int dpi, QStringList *written, double resolution)
{
    PagePipeline pipeline(written);
    double buildMs = 0;
    if (Status s
        = submitFigure(pipeline, kind, run, QDir(dir), formats, sizeInches, dpi, resolution, &buildMs);
        !s) {
        (void)pipeline.finish(); // the pages already out are written (or removed again) first
        return s;
    }
    return pipeline.finish();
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
    // One pipeline for all figures: the pages of the next figure are built while the last ones of
    // the previous are still painted.
    PagePipeline pipeline(written);
    std::map<FigureKind, double> buildMs;
    QList<FigureKind> kinds;
    for (FigureKind kind : allFigureKinds()) {
        if (const FigureInfo &figure = figureInfo(kind); figure.skip && figure.skip(run))
            continue;
        kinds << kind;
        if (Status s = submitFigure(
                pipeline, kind, run, QDir(dir), parsed, sizeInches, dpi, resolution, &buildMs[kind]);
            !s) {
            (void)pipeline.finish();
            return s;
        }
    }
    if (Status s = pipeline.finish(); !s)
        return s;
    if (msPerFigure)
        for (FigureKind kind : kinds) {
            const auto job = pipeline.jobMs().find(kind);
            msPerFigure->append(
                { kind, buildMs[kind] + (job != pipeline.jobMs().end() ? job->second : 0.0) });
        }
    return Ok {};
}

} // namespace skytrace
