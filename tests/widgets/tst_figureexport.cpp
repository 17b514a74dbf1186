// FigureExporter: what is written is opened again — PNG size = inches × DPI, PDF structure and a
// pdftoppm render, SVG well-formed with vector paths — and failures leave no file behind.

#include "figures/figureexporter.h"

#include <QImage>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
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
    QCOMPARE(allFigureKinds().size(), 4);
    for (FigureKind k : allFigureKinds())
        QCOMPARE(parseFigureKind(figureKindName(k)), k);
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
    QCOMPARE(written.size(), 12);
    for (const QString &name : written)
        QVERIFY2(QFileInfo(dir.filePath(name)).size() > 1000, qPrintable(name));
    // The segment grid keeps the width and takes the height its rows need.
    QImage grid(dir.filePath(QStringLiteral("segments.png")));
    QCOMPARE(grid.width(), 350);
    QVERIFY(grid.height() > 260);
    // No temporary files left beside the figures.
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files).size(), 12);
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

QTEST_MAIN(TestFigureExport)
#include "tst_figureexport.moc"
