// The export dialog writes what the user selects, at the chosen size and resolution, and the files
// open: PNG pixel size = inches × dpi, SVG is XML, tables and tracks are there.

#include "dialogs/exportdialog.h"
#include "export/reportjson.h"
#include "figures/figureexporter.h"
#include "plots/segmentcolors.h"

#include <QApplication>
#include <QFile>
#include <QImage>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>
#include <QXmlStreamReader>

#include <cmath>

using namespace skytrace;

class TestExportDialog : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase()
    {
        auto project = loadProject(QStringLiteral(SKYTRACE_SOURCE_DIR "/resources/demo/demo.skytrace.json"));
        QVERIFY2(project, qPrintable(project ? QString() : project.error().toString()));
        auto run = runAnalysis(*project);
        QVERIFY(run);
        m_run = std::make_shared<const AnalysisRun>(std::move(run).value());
    }

    void exportsSelection()
    {
        QTemporaryDir dir;
        ExportDialog dialog(m_run);
        dialog.setOutputFolder(dir.path());
        dialog.setFigures({ FigureKind::Cdf, FigureKind::Speed });
        dialog.setFormats({ QStringLiteral("png"), QStringLiteral("svg") });
        dialog.setSizeInches(QSizeF(3.5, 2.5));
        dialog.setDpi(200);
        dialog.setIncludeTablesAndTracks(true);
        const auto written = dialog.exportSelected();
        QVERIFY2(written, qPrintable(written ? QString() : written.error().toString()));
        QVERIFY(written->contains(QStringLiteral("cdf.png")));
        QVERIFY(written->contains(QStringLiteral("speed.svg")));
        QVERIFY(!written->contains(QStringLiteral("trajectory.png")));
        QVERIFY(!written->contains(QStringLiteral("cdf.pdf")));
        const QImage png(dir.filePath(QStringLiteral("cdf.png")));
        QCOMPARE(png.width(), 700);
        QCOMPARE(png.height(), 500);
        QFile svg(dir.filePath(QStringLiteral("speed.svg")));
        QVERIFY(svg.open(QIODevice::ReadOnly));
        QXmlStreamReader xml(&svg);
        int paths = 0;
        while (!xml.atEnd())
            if (xml.readNext() == QXmlStreamReader::StartElement
                && (xml.name() == QLatin1String("path") || xml.name() == QLatin1String("polyline")))
                ++paths;
        QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
        QVERIFY(paths > 10);
        for (const char *name : { "points.csv", "segments.tex", "segments.md", "overall.csv" })
            QVERIFY2(QFile::exists(dir.filePath(QLatin1String(name))), name);
        // report.json too, the one the headless run writes for this run (export/outputfiles.h).
        QFile report(dir.filePath(QStringLiteral("report.json")));
        QVERIFY(report.open(QIODevice::ReadOnly));
        QCOMPARE(QJsonDocument::fromJson(report.readAll()).object(),
            buildReportJson(m_run->project, *m_run->experiment, *m_run->data, m_run->result, m_run->tuning));
        QCOMPARE(written->first(), QStringLiteral("speed.png")); // figures first, then the table rows
        QVERIFY(written->contains(QStringLiteral("report.json")));
        const QStringList kml = written->filter(QStringLiteral(".kml"));
        QVERIFY(!kml.isEmpty());
        QVERIFY(QFile::exists(dir.filePath(kml.front())));
    }

    void unwritableFolderIsAnError()
    {
        QTemporaryDir dir;
        QFile blocker(dir.filePath(QStringLiteral("blocker")));
        QVERIFY(blocker.open(QIODevice::WriteOnly));
        blocker.close();
        ExportDialog dialog(m_run);
        dialog.setOutputFolder(dir.filePath(QStringLiteral("blocker/out")));
        const auto written = dialog.exportSelected();
        QVERIFY(!written);
        QVERIFY(written.error().toString().contains(QStringLiteral("blocker")));
    }

    // Issue #11 item 11: the paper's CT red / CA green / CV yellow stay available as a figure style;
    // Okabe–Ito is the default. Counted in the PNG: pixels of each palette's CT band colour (the
    // registry's colour at the band alpha over white, computed here).
    void paperColoursAreAFigureStyleOption()
    {
        QTemporaryDir okabeDir, paperDir;
        for (const auto &[dir, palette] : { std::pair { &okabeDir, SegmentPalette::OkabeIto },
                 std::pair { &paperDir, SegmentPalette::Paper } }) {
            ExportDialog dialog(m_run);
            if (palette == SegmentPalette::OkabeIto)
                QCOMPARE(dialog.request().palette, SegmentPalette::OkabeIto); // the default
            dialog.setOutputFolder(dir->path());
            dialog.setFigures({ FigureKind::Speed });
            dialog.setFormats({ QStringLiteral("png") });
            dialog.setDpi(100);
            dialog.setIncludeTablesAndTracks(false);
            dialog.setSegmentPalette(palette);
            QVERIFY(dialog.exportSelected());
        }
        const QImage okabe(okabeDir.filePath(QStringLiteral("speed.png")));
        const QImage paper(paperDir.filePath(QStringLiteral("speed.png")));
        const QRgb okabeCt = bandOverWhite(0x0072B2), paperCt = bandOverWhite(0xFD6864);
        QVERIFY(pixelsNear(okabe, okabeCt) > 500);
        QCOMPARE(pixelsNear(okabe, paperCt), 0);
        QVERIFY(pixelsNear(paper, paperCt) > 500);
        QCOMPARE(pixelsNear(paper, okabeCt), 0);

        // The project's "export": {"segment_colours": "paper"} is the dialog's default, and what the
        // headless figures use.
        auto run = std::make_shared<AnalysisRun>(*m_run);
        ExportSettings paperExport;
        paperExport.segmentColours = QStringLiteral("paper");
        run->project.exportSettings = paperExport;
        ExportDialog dialog(run);
        QCOMPARE(dialog.request().palette, SegmentPalette::Paper);
        const auto png = FigureExporter::renderFigureData(
            FigureKind::Speed, *run, FigureFormat::Png, QSizeF(7.16, 3.0), 100);
        QVERIFY(png);
        QImage headless;
        QVERIFY(headless.loadFromData(*png, "PNG"));
        QVERIFY(pixelsNear(headless, paperCt) > 500);
    }

private:
    static QRgb bandOverWhite(QRgb colour)
    {
        const double a = kSegmentBandAlpha / 255.0;
        const auto mix = [a](int c) { return int(std::lround(c * a + 255 * (1 - a))); };
        return qRgb(mix(qRed(colour)), mix(qGreen(colour)), mix(qBlue(colour)));
    }

    static int pixelsNear(const QImage &image, QRgb colour)
    {
        int n = 0;
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x) {
                const QRgb p = image.pixel(x, y);
                n += std::abs(qRed(p) - qRed(colour)) <= 3 && std::abs(qGreen(p) - qGreen(colour)) <= 3
                        && std::abs(qBlue(p) - qBlue(colour)) <= 3
                    ? 1
                    : 0;
            }
        return n;
    }

    std::shared_ptr<const AnalysisRun> m_run;
};

QTEST_MAIN(TestExportDialog)
#include "tst_exportdialog.moc"
