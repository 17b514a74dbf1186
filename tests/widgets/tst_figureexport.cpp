// FigureExporter: what is written is opened again — PNG size = inches × DPI, PDF structure and a
// pdftoppm render, SVG well-formed with vector paths — and failures leave no file behind. The segment
// grid of a flight with 50 segments is three pages (24 + 24 + 2 panels) in three files per format,
// each opened and measured; a figure built once and rendered to every format gives the same PNG as
// one built for that format alone.

#include "figures/figureexporter.h"
#include "figures/figureregistry.h"
#include "figures/pngencoder.h"
#include "plots/nisplot.h"
#include "plots/qcpinclude.h"
#include "plots/segmentgridplot.h"
#include "tracking/chisquare.h"

#include "imagecompare.h"

#include <QImage>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QThread>
#include <QThreadPool>
#include <QXmlStreamReader>
#include <QtTest>

#include <memory>

using namespace skytrace;

namespace {

QString demoProjectPath() { return QStringLiteral(SKYTRACE_SOURCE_DIR "/resources/demo/demo.skytrace.json"); }

// Fraction of pixels that are not (nearly) white: a drawn figure has axes, text and data.
double inkFraction(const QImage &image)
{
    const QImage img = image.convertToFormat(QImage::Format_RGB32);
    qint64 ink = 0;
    for (int y = 0; y < img.height(); ++y) {
        const auto *line = reinterpret_cast<const QRgb *>(img.constScanLine(y));
        for (int x = 0; x < img.width(); ++x)
            if (qGray(line[x]) < 200)
                ++ink;
    }
    return double(ink) / (double(img.width()) * img.height());
}

// Distinct non-grey colours: the data series are coloured, so a figure without them fails.
int colourfulPixels(const QImage &image)
{
    const QImage img = image.convertToFormat(QImage::Format_RGB32);
    int n = 0;
    for (int y = 0; y < img.height(); ++y) {
        const auto *line = reinterpret_cast<const QRgb *>(img.constScanLine(y));
        for (int x = 0; x < img.width(); ++x) {
            const int r = qRed(line[x]), g = qGreen(line[x]), b = qBlue(line[x]);
            if (std::max({ r, g, b }) - std::min({ r, g, b }) > 60)
                ++n;
        }
    }
    return n;
}

// The inflated zlib streams of a PDF written by Qt (page contents), one after the other.
QByteArray pdfPageContent(const QByteArray &pdf)
{
    QByteArray content;
    for (qsizetype at = pdf.indexOf("stream\n"); at >= 0; at = pdf.indexOf("stream\n", at)) {
        at += 7;
        const qsizetype end = pdf.indexOf("endstream", at);
        if (end < 0)
            break;
        if (pdf.at(at) != '\x78') { // not a zlib stream (fonts, pattern data)
            at = end + 9; // past "endstream", which holds "stream" too
            continue;
        }
        // qUncompress wants the size first (a hint: it grows its buffer as needed).
        QByteArray z("\x00\x10\x00\x00", 4);
        z += pdf.mid(at, end - at);
        content += qUncompress(z);
        at = end + 9;
    }
    return content;
}

} // namespace

class TestFigureExport : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void kindsAndFormats();
    void pngSizeMatchesInchesTimesDpi_data();
    void pngSizeMatchesInchesTimesDpi();
    void pdfIsValidAndRenders_data();
    void pdfIsValidAndRenders();
    void svgIsWellFormedVector_data();
    void svgIsWellFormedVector();
    void failedRenderLeavesNoFile();
    void existingFileSurvivesFailedRender();
    void exportAllWritesEveryKindAndFormat();
    void unknownFormatIsAnError();
    void pagesWrittenInTheBackgroundReportTheirFailure();
    void pngPaintedOnAPoolThread();
    void pngEncoderKeepsEveryPixel_data();
    void pngEncoderKeepsEveryPixel();
    void segmentGridIsPaginated();
    void builtOnceRendersAsBuiltAlone();
    void nisFigureShowsEachSegmentsConsistency();
    void nisFigureSkippedWithoutFilteredSegments();
    void demoFiguresLookAsBefore_data();
    void demoFiguresLookAsBefore();

private:
    std::unique_ptr<AnalysisRun> m_run;
    QTemporaryDir m_dir;
};

void TestFigureExport::initTestCase()
{
    QVERIFY(m_dir.isValid());
    auto project = loadProject(demoProjectPath());
    QVERIFY2(project, project ? "" : qPrintable(project.error().toString()));
    auto run = runAnalysis(*project);
    QVERIFY2(run, run ? "" : qPrintable(run.error().toString()));
    m_run = std::make_unique<AnalysisRun>(std::move(*run));
    QVERIFY(m_run->result.paired > 100);
}

void TestFigureExport::kindsAndFormats()
{
    QCOMPARE(allFigureKinds().size(), int(figureNames().size()));
    for (FigureKind k : allFigureKinds()) {
        QCOMPARE(parseFigureKind(figureKindName(k)), k);
        // Every figure has its registry row, with a builder.
        QCOMPARE(figureInfo(k).kind, k);
        QVERIFY(figureInfo(k).build != nullptr);
        QVERIFY(!figureKindTitle(k).isEmpty());
        // File names: the first page is the stem, later ones numbered from 2; all recognised.
        QCOMPARE(figureFileName(k, FigureFormat::Svg, 0), figureKindName(k) + QStringLiteral(".svg"));
        QCOMPARE(figureFileName(k, FigureFormat::Png, 2), figureKindName(k) + QStringLiteral("-3.png"));
        QVERIFY(isFigureFileName(figureFileName(k, FigureFormat::Pdf, 11)));
        QVERIFY(!isFigureFileName(figureKindName(k) + QStringLiteral("-1.png")));
        QVERIFY(!isFigureFileName(figureKindName(k) + QStringLiteral("-02.png")));
        QVERIFY(!isFigureFileName(figureKindName(k) + QStringLiteral(".PNG")));
    }
    QCOMPARE(parseFigureFormat(QStringLiteral("PDF")), FigureFormat::Pdf);
    QCOMPARE(parseFigureFormat(QStringLiteral("eps")), std::nullopt);
    const auto presets = figureSizePresets();
    QCOMPARE(presets.size(), 2);
    QCOMPARE(presets[0].inches.width(), 3.5);
    QCOMPARE(presets[1].inches.width(), 7.16);
}

void TestFigureExport::pngSizeMatchesInchesTimesDpi_data()
{
    QTest::addColumn<int>("kind");
    QTest::addColumn<QSizeF>("inches");
    QTest::addColumn<int>("dpi");
    for (FigureKind k : allFigureKinds()) {
        const QByteArray name = figureKindName(k).toUtf8();
        QTest::newRow(name + "-single-300") << int(k) << QSizeF(3.5, 2.6) << 300;
        QTest::newRow(name + "-double-150") << int(k) << QSizeF(7.16, 4.0) << 150;
        QTest::newRow(name + "-custom-97") << int(k) << QSizeF(5.13, 3.07) << 97;
    }
}

void TestFigureExport::pngSizeMatchesInchesTimesDpi()
{
    QFETCH(int, kind);
    QFETCH(QSizeF, inches);
    QFETCH(int, dpi);
    const QString path = m_dir.filePath(QStringLiteral("fig-%1-%2.png").arg(kind).arg(dpi));
    const Status s
        = FigureExporter::exportFigure(FigureKind(kind), *m_run, path, FigureFormat::Png, inches, dpi);
    QVERIFY2(s, s ? "" : qPrintable(s.error().toString()));
    QImage image;
    QVERIFY(image.load(path, "PNG"));
    QCOMPARE(image.width(), qRound(inches.width() * dpi));
    QCOMPARE(image.height(), qRound(inches.height() * dpi));
    QCOMPARE(qRound(image.dotsPerMeterX() * 0.0254), dpi);
    const double ink = inkFraction(image);
    QVERIFY2(ink > 0.01 && ink < 0.6, qPrintable(QString::number(ink)));
    QVERIFY(colourfulPixels(image) > 50);
}

void TestFigureExport::pdfIsValidAndRenders_data()
{
    QTest::addColumn<int>("kind");
    for (FigureKind k : allFigureKinds())
        QTest::newRow(figureKindName(k).toUtf8()) << int(k);
}

void TestFigureExport::pdfIsValidAndRenders()
{
    QFETCH(int, kind);
    const QSizeF inches(3.5, 2.6);
    const QString path = m_dir.filePath(QStringLiteral("fig-%1.pdf").arg(kind));
    const Status s
        = FigureExporter::exportFigure(FigureKind(kind), *m_run, path, FigureFormat::Pdf, inches, 300);
    QVERIFY2(s, s ? "" : qPrintable(s.error().toString()));
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray pdf = f.readAll();
    QVERIFY(pdf.startsWith("%PDF-1."));
    QVERIFY(pdf.trimmed().endsWith("%%EOF"));
    QVERIFY(pdf.contains("startxref"));
    QVERIFY(pdf.contains("/Type /Page") || pdf.contains("/Type/Page"));
    // The page is the figure size in points.
    const QRegularExpression box(QStringLiteral("/MediaBox \\[\\s*0 0 ([0-9.]+) ([0-9.]+)\\s*\\]"));
    const auto m = box.match(QString::fromLatin1(pdf));
    QVERIFY2(m.hasMatch(), "no MediaBox");
    QVERIFY(qAbs(m.captured(1).toDouble() - inches.width() * 72) < 1.0);
    QVERIFY(qAbs(m.captured(2).toDouble() - inches.height() * 72) < 1.0);
    // Vector: no embedded raster image.
    QVERIFY(!pdf.contains("/Subtype /Image") && !pdf.contains("/Subtype/Image"));
    // The dotted grid is stroked as a dashed PDF line, not written as one filled path a dot (which Qt
    // does for a pen that is not opaque: OpaqueGridPens).
    const QByteArray content = pdfPageContent(pdf);
    QVERIFY(!content.isEmpty());
    QVERIFY2(QRegularExpression(QStringLiteral("\\[[0-9.]+( [0-9.]+)+ ?\\] ?[0-9.]+ +d\\b"))
                 .match(QString::fromLatin1(content))
                 .hasMatch(),
        "no dashed stroke in the page content");

    const QString pdftoppm = QStandardPaths::findExecutable(QStringLiteral("pdftoppm"));
    if (pdftoppm.isEmpty())
        QSKIP("pdftoppm not installed: structure checked, render skipped");
    const QString prefix = m_dir.filePath(QStringLiteral("render-%1").arg(kind));
    QProcess p;
    p.start(pdftoppm,
        { QStringLiteral("-r"), QStringLiteral("100"), QStringLiteral("-png"), QStringLiteral("-singlefile"),
            path, prefix });
    QVERIFY(p.waitForFinished(60000));
    QCOMPARE(p.exitCode(), 0);
    QImage rendered;
    QVERIFY(rendered.load(prefix + QStringLiteral(".png")));
    QVERIFY(qAbs(rendered.width() - 350) <= 1);
    QVERIFY(qAbs(rendered.height() - 260) <= 1);
    const double ink = inkFraction(rendered);
    QVERIFY2(ink > 0.01 && ink < 0.6, qPrintable(QString::number(ink)));
    QVERIFY(colourfulPixels(rendered) > 20);
}

void TestFigureExport::svgIsWellFormedVector_data() { pdfIsValidAndRenders_data(); }

void TestFigureExport::svgIsWellFormedVector()
{
    QFETCH(int, kind);
    const QString path = m_dir.filePath(QStringLiteral("fig-%1.svg").arg(kind));
    const Status s = FigureExporter::exportFigure(
        FigureKind(kind), *m_run, path, FigureFormat::Svg, QSizeF(7.16, 4.0), 300);
    QVERIFY2(s, s ? "" : qPrintable(s.error().toString()));
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QXmlStreamReader xml(&f);
    int paths = 0, images = 0, texts = 0, elements = 0;
    QString rootWidth;
    while (!xml.atEnd()) {
        if (xml.readNext() != QXmlStreamReader::StartElement)
            continue;
        if (elements++ == 0) {
            QCOMPARE(xml.name(), QLatin1String("svg"));
            rootWidth = xml.attributes().value(QLatin1String("width")).toString();
        }
        if (xml.name() == QLatin1String("path") || xml.name() == QLatin1String("polyline"))
            ++paths;
        else if (xml.name() == QLatin1String("image"))
            ++images;
        else if (xml.name() == QLatin1String("text"))
            ++texts;
    }
    QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
    QCOMPARE(images, 0);
    QVERIFY2(paths > 20, qPrintable(QString::number(paths)));
    QVERIFY(texts > 5); // tick labels as text, not outlines or pixels
    QVERIFY(rootWidth.endsWith(QLatin1String("mm")));
    QVERIFY(qAbs(rootWidth.chopped(2).toDouble() - 7.16 * 25.4) < 1.0);
}

void TestFigureExport::failedRenderLeavesNoFile()
{
    const QString path = m_dir.filePath(QStringLiteral("huge.png"));
    Status s = FigureExporter::exportFigure(
        FigureKind::Trajectory, *m_run, path, FigureFormat::Png, QSizeF(40, 40), 2400);
    QVERIFY(!s);
    QVERIFY(s.error().file == path);
    QVERIFY(!QFileInfo::exists(path));

    const QString bad = m_dir.filePath(QStringLiteral("no/such/dir/cdf.pdf"));
    s = FigureExporter::exportFigure(FigureKind::Cdf, *m_run, bad, FigureFormat::Pdf, QSizeF(3.5, 2.6), 300);
    QVERIFY(!s);
    QVERIFY(s.error().toString().contains(bad));

    s = FigureExporter::exportFigure(FigureKind::Cdf, *m_run, path, FigureFormat::Png, QSizeF(0, 2), 300);
    QVERIFY(!s);
    QVERIFY(!QFileInfo::exists(path));
}

void TestFigureExport::existingFileSurvivesFailedRender()
{
    const QString path = m_dir.filePath(QStringLiteral("keep.png"));
    QVERIFY(
        FigureExporter::exportFigure(FigureKind::Cdf, *m_run, path, FigureFormat::Png, QSizeF(3.5, 2.6), 72));
    const qint64 before = QFileInfo(path).size();
    QVERIFY(before > 1000);
    QVERIFY(!FigureExporter::exportFigure(
        FigureKind::Cdf, *m_run, path, FigureFormat::Png, QSizeF(3.5, 2.6), 9999));
    QCOMPARE(QFileInfo(path).size(), before);
}

void TestFigureExport::exportAllWritesEveryKindAndFormat()
{
    QTemporaryDir dir;
    QStringList written;
    const Status s = FigureExporter::exportAllFigures(*m_run, dir.path(),
        { QStringLiteral("png"), QStringLiteral("pdf"), QStringLiteral("svg") }, QSizeF(3.5, 2.6), 100,
        &written);
    QVERIFY2(s, s ? "" : qPrintable(s.error().toString()));
    QCOMPARE(written.size(), 15); // five figures, one page each, three formats
    for (const QString &name : written)
        QVERIFY2(QFileInfo(dir.filePath(name)).size() > 1000, qPrintable(name));
    // The segment grid keeps the width and takes the height its rows need.
    QImage grid(dir.filePath(QStringLiteral("segments.png")));
    QCOMPARE(grid.width(), 350);
    QVERIFY(grid.height() > 260);
    // No temporary files left beside the figures.
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files).size(), 15);
}

// The pages are painted, encoded and written by jobs on Qt's global pool while the next pages are
// built (PagePipeline): the written list keeps the order of the figures and formats, and a PNG that
// cannot be written (here its name is taken by a folder) stops the export with an error naming it,
// is not listed, and the files of the pages that were out beside it are removed again: the folder
// holds the listed files and nothing else.
void TestFigureExport::pagesWrittenInTheBackgroundReportTheirFailure()
{
    const QStringList formats { QStringLiteral("png"), QStringLiteral("pdf"), QStringLiteral("svg") };
    {
        QTemporaryDir dir;
        QStringList written;
        QVERIFY(
            FigureExporter::exportAllFigures(*m_run, dir.path(), formats, QSizeF(3.5, 2.6), 100, &written));
        QCOMPARE(written.mid(0, 6),
            QStringList({ QStringLiteral("trajectory.png"), QStringLiteral("trajectory.pdf"),
                QStringLiteral("trajectory.svg"), QStringLiteral("speed.png"), QStringLiteral("speed.pdf"),
                QStringLiteral("speed.svg") }));
    }
    QTemporaryDir dir;
    QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("speed.png")));
    QStringList written;
    const Status s
        = FigureExporter::exportAllFigures(*m_run, dir.path(), formats, QSizeF(3.5, 2.6), 100, &written);
    QVERIFY(!s);
    QVERIFY2(s.error().file.endsWith(QLatin1String("speed.png")), qPrintable(s.error().toString()));
    QVERIFY(!written.contains(QStringLiteral("speed.png")));
    QVERIFY(written.contains(QStringLiteral("trajectory.png")));
    QVERIFY(QImage(dir.filePath(QStringLiteral("trajectory.png"))).width() == 350);
    QVERIFY(QFileInfo(dir.filePath(QStringLiteral("speed.png"))).isDir()); // left as it was
    QStringList files = QDir(dir.path()).entryList(QDir::Files);
    files.sort();
    written.sort();
    QCOMPARE(files, written);
}

namespace {

// An item that notes the thread that draws it.
class ThreadNotingItem : public QCPItemText
{
public:
    using QCPItemText::QCPItemText;
    QThread *drawnOn = nullptr;

protected:
    void draw(QCPPainter *painter) override
    {
        drawnOn = QThread::currentThread();
        QCPItemText::draw(painter);
    }
};

} // namespace

// A PNG written from the GUI thread (the export dialog's step) is painted on a thread of Qt's global
// pool while the GUI thread waits (Qt's raster engine then fills without handing pieces to that
// pool); a PDF is written on the calling thread.
void TestFigureExport::pngPaintedOnAPoolThread()
{
    QTemporaryDir dir;
    const QSizeF size(3.5, 2.6);
    auto plot = FigureExporter::buildPage(FigureKind::Speed, *m_run, size, 100, 0, { FigureFormat::Png }, 0);
    QVERIFY(plot);
    auto *item = new ThreadNotingItem(plot->get());
    item->setText(QStringLiteral("thread"));
    QVERIFY(FigureExporter::writePage(plot->get(), FigureKind::Speed, *m_run, FigureFormat::Png, size, 100,
        dir.filePath(QStringLiteral("speed.png"))));
    QVERIFY(item->drawnOn && item->drawnOn != QThread::currentThread());
    QVERIFY(QThreadPool::globalInstance()->contains(item->drawnOn));
    QVERIFY(!QImage(dir.filePath(QStringLiteral("speed.png"))).isNull());
    QVERIFY(FigureExporter::writePage(plot->get(), FigureKind::Speed, *m_run, FigureFormat::Pdf, size, 100,
        dir.filePath(QStringLiteral("speed.pdf"))));
    QCOMPARE(item->drawnOn, QThread::currentThread());
}

// The encoder writes the rows of 32-bit images as they are (it drops the alpha byte and orders
// the colours) and converts other formats: decoded again, every pixel is the source's, and the
// resolution is the one asked for.
void TestFigureExport::pngEncoderKeepsEveryPixel_data()
{
    QTest::addColumn<int>("format");
    QTest::newRow("premultiplied ARGB32 (the figures)") << int(QImage::Format_ARGB32_Premultiplied);
    QTest::newRow("ARGB32") << int(QImage::Format_ARGB32);
    QTest::newRow("RGB32") << int(QImage::Format_RGB32);
    QTest::newRow("RGB888 (converted)") << int(QImage::Format_RGB888);
}

void TestFigureExport::pngEncoderKeepsEveryPixel()
{
    QFETCH(int, format);
    QImage source(37, 23, QImage::Format_RGB32); // odd sizes: no row happens to be aligned
    for (int y = 0; y < source.height(); ++y)
        for (int x = 0; x < source.width(); ++x)
            source.setPixel(x, y, qRgb((x * 7) & 255, (y * 11) & 255, (x * y + 3) & 255));
    const QImage image = source.convertToFormat(QImage::Format(format));
    const Expected<QByteArray> bytes = encodePng(image, 300);
    QVERIFY(bytes);
    const QImage decoded = QImage::fromData(*bytes, "PNG");
    QCOMPARE(decoded.size(), source.size());
    for (int y = 0; y < source.height(); ++y)
        for (int x = 0; x < source.width(); ++x)
            QCOMPARE(QColor(decoded.pixel(x, y)), QColor(source.pixel(x, y)));
    QCOMPARE(qRound(decoded.dotsPerMeterX() * 0.0254), 300);
    QVERIFY(!encodePng(QImage(), 300));
}

void TestFigureExport::unknownFormatIsAnError()
{
    QTemporaryDir dir;
    const Status s = FigureExporter::exportAllFigures(
        *m_run, dir.path(), { QStringLiteral("eps") }, QSizeF(3.5, 2.6), 100);
    QVERIFY(!s);
    QVERIFY(s.error().message.contains(QLatin1String("eps")));
    QVERIFY(QDir(dir.path()).entryList(QDir::Files).isEmpty());
}

// The demo split into 50 CV segments of equal length: 24 + 24 + 2 panels.
void TestFigureExport::segmentGridIsPaginated()
{
    Project project = m_run->project;
    const double start = project.segments.front().startS;
    const double end = project.segments.back().endS;
    project.segments.clear();
    for (int i = 0; i < 50; ++i)
        project.segments.push_back({ QStringLiteral("P%1").arg(i + 1), start + (end - start) * i / 50.0,
            start + (end - start) * (i + 1) / 50.0 - 1e-3, MotionModel::CV, {}, {}, {} });
    auto run = runAnalysis(project);
    QVERIFY2(run, run ? "" : qPrintable(run.error().toString()));
    QCOMPARE(segmentGridPanelCount(run->result), 50);
    QCOMPARE(FigureExporter::pageCount(FigureKind::Segments, *run), 3);
    QCOMPARE(FigureExporter::pageCount(FigureKind::Segments, *m_run), 1); // the demo's 11 panels
    QCOMPARE(FigureExporter::pageCount(FigureKind::Trajectory, *run), 1);
    QCOMPARE(
        FigureExporter::fileName(FigureKind::Segments, FigureFormat::Png, 0), QStringLiteral("segments.png"));
    QCOMPARE(FigureExporter::fileName(FigureKind::Segments, FigureFormat::Pdf, 2),
        QStringLiteral("segments-3.pdf"));

    QTemporaryDir dir;
    QStringList written;
    const QSizeF requested(7.16, 4.0);
    const Status s = FigureExporter::exportFigureFiles(FigureKind::Segments, *run, dir.path(),
        { FigureFormat::Png, FigureFormat::Pdf, FigureFormat::Svg }, requested, 50, &written);
    QVERIFY2(s, s ? "" : qPrintable(s.error().toString()));
    QCOMPARE(written,
        QStringList(
            { QStringLiteral("segments.png"), QStringLiteral("segments.pdf"), QStringLiteral("segments.svg"),
                QStringLiteral("segments-2.png"), QStringLiteral("segments-2.pdf"),
                QStringLiteral("segments-2.svg"), QStringLiteral("segments-3.png"),
                QStringLiteral("segments-3.pdf"), QStringLiteral("segments-3.svg") }));
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files).size(), 9);
    // 4 columns at 7.16 in: 6 rows on the full pages, 1 on the last; height = rows × (w/4 × 0.92 + 0.16).
    const double rowHeight = 7.16 / 4 * 0.92 + 0.16;
    const int rows[] = { 6, 6, 1 };
    for (int page = 0; page < 3; ++page) {
        const QSizeF inches = FigureExporter::figureSize(FigureKind::Segments, *run, requested, page);
        QCOMPARE(inches.width(), 7.16);
        QVERIFY(qAbs(inches.height() - std::max(1.0, rows[page] * rowHeight)) < 1e-9);
        const QImage png(
            dir.filePath(FigureExporter::fileName(FigureKind::Segments, FigureFormat::Png, page)));
        QCOMPARE(png.width(), qRound(7.16 * 50));
        QCOMPARE(png.height(), qRound(inches.height() * 50));
        QVERIFY(inkFraction(png) > 0.01);
        QFile pdf(dir.filePath(FigureExporter::fileName(FigureKind::Segments, FigureFormat::Pdf, page)));
        QVERIFY(pdf.open(QIODevice::ReadOnly));
        const QString text = QString::fromLatin1(pdf.readAll());
        QCOMPARE(
            text.count(QRegularExpression(QStringLiteral("/Type\\s*/Page[^s]"))), 1); // one page per file
        const auto box = QRegularExpression(QStringLiteral("/MediaBox \\[\\s*0 0 ([0-9.]+) ([0-9.]+)\\s*\\]"))
                             .match(text);
        QVERIFY(box.hasMatch());
        QVERIFY(qAbs(box.captured(2).toDouble() - inches.height() * 72) < 1.0);
        // The panels of the page, in order: P1–P24, P25–P48, P49–P50.
        QCustomPlot plot;
        plot.resize(688, int(inches.height() * 96));
        FigureExporter::renderFigure(FigureKind::Segments, *run, &plot, PlotStyle::printStyle(7.16), page);
        QCOMPARE(plot.axisRectCount(), page < 2 ? 24 : 2);
        QStringList titles;
        for (QCPLayoutElement *e : plot.plotLayout()->elements(true))
            if (auto *title = qobject_cast<QCPTextElement *>(e))
                titles << title->text().section(QStringLiteral(" · "), 0, 0);
        QCOMPARE(titles.front(), QStringLiteral("P%1").arg(page * 24 + 1));
        QCOMPARE(titles.back(), QStringLiteral("P%1").arg(std::min(50, page * 24 + 24)));
    }
}

void TestFigureExport::builtOnceRendersAsBuiltAlone()
{
    QTemporaryDir dir;
    for (FigureKind kind : allFigureKinds()) {
        const QSizeF size = FigureExporter::figureSize(kind, *m_run, QSizeF(3.5, 2.6));
        QVERIFY(FigureExporter::exportFigureFiles(kind, *m_run, dir.path(),
            { FigureFormat::Svg, FigureFormat::Pdf, FigureFormat::Png }, size, 100));
        const auto alone = FigureExporter::renderFigureData(kind, *m_run, FigureFormat::Png, size, 100);
        QVERIFY(alone);
        const QImage once(dir.filePath(FigureExporter::fileName(kind, FigureFormat::Png)));
        QVERIFY(!once.isNull());
        QCOMPARE(once.convertToFormat(QImage::Format_RGB32),
            QImage::fromData(*alone).convertToFormat(QImage::Format_RGB32));
    }
}

// The NIS figure (figureregistry.cpp's row, plots/nisplot.h): one filled dot per filtered segment at
// its clean run's mean NIS, one hollow at the raw run's, over the interval of the verdict's mean test
// (α/4 in each tail, α = 0.01), recomputed here from the χ² quantiles; segment names on the x axis.
// Where the verdict found the clean run's mean outside that interval, the dot is outside its bar.
void TestFigureExport::nisFigureShowsEachSegmentsConsistency()
{
    const AnalysisResult &result = m_run->result;
    const double alpha = m_run->project.filter.divergence.falseAlarm;
    QCOMPARE(alpha, 0.01);
    const std::vector<SegmentNis> rows = segmentNis(result, alpha);
    int expected = 0;
    for (const SegmentResult &s : result.segments)
        expected += s.filtered() && s.consistencyClean.testedNisCount > 0 ? 1 : 0;
    QCOMPARE(int(rows.size()), expected);
    QCOMPARE(expected, 11); // the demo's filtered segments
    int rawAbove = 0;
    for (const SegmentNis &r : rows) {
        const SegmentResult &s = result.segments[std::size_t(r.segment)];
        QCOMPARE(r.name, s.segment.name);
        QCOMPARE(r.clean, s.consistencyClean.testedNisMean);
        QCOMPARE(r.n, s.consistencyClean.testedNisCount);
        QCOMPARE(r.raw, s.consistencyRaw.nisMean);
        const int dof = 2 * r.n;
        QVERIFY(std::abs(r.lower - chiSquareQuantile(dof, alpha / 4) / r.n) < 1e-9);
        QVERIFY(std::abs(r.upper - chiSquareQuantile(dof, 1 - alpha / 4) / r.n) < 1e-9);
        const DivergenceReason reason = s.consistencyClean.inconsistent.reason;
        // The dot is outside its bar exactly where the verdict found the mean outside (the same test).
        QCOMPARE(r.clean < r.lower, reason == DivergenceReason::NisMeanLow);
        QCOMPARE(r.clean > r.upper, reason == DivergenceReason::NisMeanHigh);
        if (reason == DivergenceReason::NisMeanLow || reason == DivergenceReason::NisMeanHigh)
            QVERIFY(std::abs(r.clean - s.consistencyClean.inconsistent.value) < 1e-12);
        QVERIFY(r.lower < 2.0 && 2.0 < r.upper);
        rawAbove += r.raw > r.upper ? 1 : 0;
    }
    // The glitches push the raw run's NIS up in most segments that have them (8 of the 11).
    QVERIFY2(rawAbove >= 4, qPrintable(QString::number(rawAbove)));

    QCustomPlot plot;
    plot.resize(700, 400);
    FigureExporter::renderFigure(FigureKind::Nis, *m_run, &plot, PlotStyle::printStyle(7.16));
    QCPGraph *clean = nullptr;
    QCPGraph *raw = nullptr;
    for (int i = 0; i < plot.graphCount(); ++i) {
        if (plot.graph(i)->objectName() == QLatin1String("nisClean"))
            clean = plot.graph(i);
        if (plot.graph(i)->objectName() == QLatin1String("nisRaw"))
            raw = plot.graph(i);
    }
    QVERIFY(clean && raw);
    QCOMPARE(clean->dataCount(), expected);
    for (int i = 0; i < clean->dataCount(); ++i) {
        QCOMPARE(clean->data()->at(i)->key, double(i + 1));
        QCOMPARE(clean->data()->at(i)->value, rows[std::size_t(i)].clean);
    }
    QVERIFY(raw->dataCount() > 0);
    QCOMPARE(plot.yAxis->scaleType(), QCPAxis::stLogarithmic);
    const auto ticker = plot.xAxis->ticker().dynamicCast<QCPAxisTickerText>();
    QVERIFY(ticker);
    QCOMPARE(ticker->ticks().value(1.0), rows.front().name);
    QCOMPARE(plot.xAxis->label(), QStringLiteral("Segment"));
}

// With no filtered segment the registry row skips the figure: "all figures" write no nis.*.
void TestFigureExport::nisFigureSkippedWithoutFilteredSegments()
{
    AnalysisRun run = *m_run;
    QVERIFY(!figureInfo(FigureKind::Nis).skip(run));
    for (SegmentResult &s : run.result.segments)
        s.model = SegmentModel::Excluded;
    QVERIFY(segmentNis(run.result, 0.01).empty());
    QVERIFY(figureInfo(FigureKind::Nis).skip(run));
    QTemporaryDir dir;
    QStringList written;
    const Status s = FigureExporter::exportAllFigures(
        run, dir.path(), { QStringLiteral("png") }, QSizeF(3.5, 2.6), 72, &written);
    QVERIFY2(s, s ? "" : qPrintable(s.error().toString()));
    QVERIFY(!written.contains(QStringLiteral("nis.png")));
    QVERIFY(written.contains(QStringLiteral("speed.png")));
}

void TestFigureExport::demoFiguresLookAsBefore_data()
{
    QTest::addColumn<FigureKind>("kind");
    for (FigureKind kind :
        { FigureKind::Trajectory, FigureKind::Speed, FigureKind::Cdf, FigureKind::Segments, FigureKind::Nis })
        QTest::newRow(qPrintable(figureKindName(kind))) << kind;
}

// The demo's PNG figures (7.16 × 4 in at 100 dpi, as `skytrace --headless --demo --dpi 100` writes
// them) against the images committed in tests/data/figures/ before issue #13 changed how figures
// are drawn (lines stroked in pieces) and encoded (libpng directly): every pixel has one of about
// the same colour within a pixel in the other image, but for 0.05 %. Rendered by commit da7bc5e
// (the speed figure again after the verdicts of issue #27: only S2's band is hatched now, for a
// lost track, where nine were for "diverged"); an intended change of a figure's look regenerates
// them (SKYTRACE_KEEP_TEST_FILES=1 keeps the new renderings).
void TestFigureExport::demoFiguresLookAsBefore()
{
    QFETCH(FigureKind, kind);
    const QString name = figureKindName(kind);
    const QString path = m_dir.filePath(QStringLiteral("demo-%1-100dpi.png").arg(name));
    const QSizeF size = FigureExporter::figureSize(kind, *m_run, QSizeF(7.16, 4.0), 0); // as headless
    const Status s = FigureExporter::exportFigure(kind, *m_run, path, FigureFormat::Png, size, 100);
    QVERIFY2(s, s ? "" : qPrintable(s.error().toString()));
    const QImage now = QImage(path).convertToFormat(QImage::Format_RGB32);
    const QImage before
        = QImage(QStringLiteral(SKYTRACE_SOURCE_DIR "/tests/data/figures/demo-%1-100dpi.png").arg(name))
              .convertToFormat(QImage::Format_RGB32);
    QVERIFY(!before.isNull());
    QCOMPARE(now.size(), before.size());
    const qint64 pixels = qint64(now.width()) * now.height();
    const qint64 unmatched = test::unmatchedPixels(now, before);
    qInfo("%s: %lld of %lld pixels differ, %lld with no match within 1 px", qPrintable(name),
        test::differingPixels(now, before), pixels, unmatched);
    if (qEnvironmentVariableIsSet("SKYTRACE_KEEP_TEST_FILES"))
        m_dir.setAutoRemove(false);
    QVERIFY2(unmatched <= pixels / 2000, qPrintable(QString::number(unmatched)));
}

QTEST_MAIN(TestFigureExport)
#include "tst_figureexport.moc"
