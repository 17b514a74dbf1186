// The export dialog writes what the user selects, at the chosen size and resolution, and the files
// open: PNG pixel size = inches × dpi, SVG is XML, tables and tracks are there.

#include "dialogs/exportdialog.h"

#include <QApplication>
#include <QFile>
#include <QImage>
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

private:
    std::shared_ptr<const AnalysisRun> m_run;
};

QTEST_MAIN(TestExportDialog)
#include "tst_exportdialog.moc"
