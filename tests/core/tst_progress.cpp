// Progress and cancel of the readers (ProgressReporter): reading generated large files (CSV through
// the own reader, GPX through GDAL, KML through QXmlStreamReader) reports fractions that never
// decrease, stay in [0, 1] and end at 1; a cancel asked for from the callback stops the read before
// the end with the "cancelled" error; loadExperiment() reports the truth, the estimates and the
// sensors in this order, each with its share of the bytes; the reporter maps nested ranges.

#include "analysis/experiment.h"
#include "io/trackreader.h"
#include "util/progress.h"

#include "testfiles.h"

#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

using namespace skytrace;
using skytrace::test::writeTestFile;

namespace {

constexpr int kCsvRows = 300000;
constexpr int kPoints = 20000; // GPX and KML

// 10 Hz from 2024-05-14T10:00:00Z, a slow circle near the demo field; `i` → "hh:mm:ss.mmm".
void clockText(int i, char *out, std::size_t size)
{
    const int ms = i * 100;
    const int s = ms / 1000;
    std::snprintf(out, size, "%02d:%02d:%02d.%03d", 10 + s / 3600, s / 60 % 60, s % 60, ms % 1000);
}

double latAt(int i) { return 35.7708 + 1e-3 * std::sin(i * 1e-3); }
double lonAt(int i) { return -78.6565 + 1e-3 * std::cos(i * 1e-3); }

QByteArray truthCsv(int rows)
{
    QByteArray csv = "time,lat,lon,alt\n";
    csv.reserve(rows * 52);
    char clock[32];
    char line[128];
    for (int i = 0; i < rows; ++i) {
        clockText(i, clock, sizeof clock);
        const int n = std::snprintf(line, sizeof line, "2024-05-14T%sZ,%.8f,%.8f,%.2f\n", clock, latAt(i),
            lonAt(i), 90.0 + (i % 100) * 0.1);
        csv.append(line, n);
    }
    return csv;
}

QByteArray trackGpx(int points)
{
    QByteArray gpx = "<?xml version=\"1.0\"?>\n<gpx version=\"1.1\" creator=\"test\" "
                     "xmlns=\"http://www.topografix.com/GPX/1/1\">\n<trk><trkseg>\n";
    char clock[32];
    char line[192];
    for (int i = 0; i < points; ++i) {
        clockText(i * 10, clock, sizeof clock); // 1 Hz
        const int n = std::snprintf(line, sizeof line,
            "<trkpt lat=\"%.8f\" lon=\"%.8f\"><ele>95</ele><time>2024-05-14T%sZ</time></trkpt>\n",
            latAt(i * 10), lonAt(i * 10), clock);
        gpx.append(line, n);
    }
    return gpx + "</trkseg></trk></gpx>\n";
}

QByteArray trackKml(int points)
{
    QByteArray kml
        = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<kml xmlns=\"http://www.opengis.net/kml/2.2\" "
          "xmlns:gx=\"http://www.google.com/kml/ext/2.2\">\n<Document><Placemark><gx:Track>\n";
    char clock[32];
    char line[128];
    for (int i = 0; i < points; ++i) {
        clockText(i, clock, sizeof clock);
        const int n = std::snprintf(line, sizeof line, "<when>2024-05-14T%sZ</when>\n", clock);
        kml.append(line, n);
    }
    for (int i = 0; i < points; ++i) {
        const int n
            = std::snprintf(line, sizeof line, "<gx:coord>%.8f %.8f 95</gx:coord>\n", lonAt(i), latAt(i));
        kml.append(line, n);
    }
    return kml + "</gx:Track></Placemark></Document></kml>\n";
}

QByteArray sensorsKml()
{
    return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n"
           "<Document>\n"
           "<Placemark><name>RF1</name><Point><coordinates>-78.6589,35.7687,96</coordinates></Point></"
           "Placemark>\n"
           "<Placemark><name>RF2</name><Point><coordinates>-78.6554,35.7689,97</coordinates></Point></"
           "Placemark>\n"
           "<Placemark><name>RF3</name><Point><coordinates>-78.6560,35.7730,95</coordinates></Point></"
           "Placemark>\n"
           "</Document></kml>\n";
}

struct Report
{
    double fraction;
    QString stage;
};

// Records every callback; optionally cancels at the first report for which `cancelWhen` holds.
struct Recorder
{
    std::vector<Report> reports;
    std::function<bool(const Report &)> cancelWhen;
    ProgressReporter progress { [this](double fraction, const QString &stage) {
        reports.push_back({ fraction, stage });
        if (cancelWhen && cancelWhen(reports.back()))
            progress.cancel();
    } };

    bool monotoneInUnitRange() const
    {
        double last = 0.0;
        for (const Report &r : reports) {
            if (!(r.fraction >= last && r.fraction <= 1.0))
                return false;
            last = r.fraction;
        }
        return true;
    }
    double last() const { return reports.empty() ? -1.0 : reports.back().fraction; }
};

QString describe(const std::vector<Report> &reports)
{
    QStringList parts;
    for (const Report &r : reports)
        parts << QStringLiteral("%1 %2").arg(r.fraction).arg(r.stage);
    return parts.join(QStringLiteral("; "));
}

} // namespace

class TestProgress : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;
    QString m_csv, m_gpx, m_kml, m_sensors;

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_csv = writeTestFile(m_dir, QStringLiteral("truth.csv"), truthCsv(kCsvRows));
        m_gpx = writeTestFile(m_dir, QStringLiteral("estimates.gpx"), trackGpx(kPoints));
        m_kml = writeTestFile(m_dir, QStringLiteral("track.kml"), trackKml(kPoints));
        m_sensors = writeTestFile(m_dir, QStringLiteral("sensors.kml"), sensorsKml());
        // The CSV spans several 4 MiB blocks, so there is something to report in between.
        QVERIFY(QFileInfo(m_csv).size() > qint64(3) * (4 << 20));
    }

    void reporterMapsNestedRanges()
    {
        Recorder r;
        {
            ProgressReporter::Range outer(&r.progress, 0.5, 1.0, QStringLiteral("outer"));
            ProgressReporter::Range inner(&r.progress, 0.0, 0.5);
            r.progress.report(0.5); // half of the inner range = 0.5 + 0.25 · 0.5
        }
        QCOMPARE(r.reports.size(), std::size_t(2));
        QCOMPARE(r.reports[0].fraction, 0.5); // the start of the stage
        QCOMPARE(r.reports[0].stage, QStringLiteral("outer"));
        QCOMPARE(r.reports[1].fraction, 0.625);
        // Outside every range, fractions are overall again; going back is clamped to the last.
        r.progress.report(0.25);
        QCOMPARE(r.progress.fraction(), 0.625);
        r.progress.report(1.0);
        QCOMPARE(r.last(), 1.0);
        QVERIFY(r.monotoneInUnitRange());

        // An enclosing range's own stage comes back when an inner one ends; without one, the last stays.
        Recorder s;
        {
            ProgressReporter::Range outer(&s.progress, 0.0, 1.0, QStringLiteral("A"));
            {
                ProgressReporter::Range inner(&s.progress, 0.0, 0.5, QStringLiteral("B"));
            }
            s.progress.report(0.75);
        }
        {
            ProgressReporter::Range untitled(&s.progress, 0.8, 1.0);
            s.progress.finish();
        }
        QStringList stages;
        for (const Report &report : s.reports)
            stages << report.stage;
        QCOMPARE(stages,
            QStringList(
                { QStringLiteral("A"), QStringLiteral("B"), QStringLiteral("A"), QStringLiteral("A") }));
        QCOMPARE(s.reports[2].fraction, 0.75);
        QCOMPARE(s.last(), 1.0);
    }

    void reporterThrottlesTinySteps()
    {
        Recorder r;
        constexpr int kReports = 100000;
        for (int i = 0; i <= kReports; ++i)
            r.progress.report(double(i) / kReports);
        // About one callback per 1/1000, the last one at exactly 1.
        QVERIFY2(r.reports.size() <= 1002 && r.reports.size() >= 900,
            qPrintable(QString::number(r.reports.size())));
        QCOMPARE(r.last(), 1.0);
        QVERIFY(r.monotoneInUnitRange());
        ProgressReporter none;
        none.report(0.5); // no callback: nothing happens
        QCOMPARE(none.fraction(), 0.5);
    }

    void csvReportsBlocksAndEndsAtOne()
    {
        Recorder r;
        ReadOptions options;
        options.progress = &r.progress;
        ReadReport report;
        auto track = readTrack(m_csv, InputRole::Truth, options, &report);
        QVERIFY2(track, qPrintable(track ? QString() : track.error().toString()));
        QCOMPARE(track->fixes.size(), std::size_t(kCsvRows));
        QVERIFY2(r.reports.size() >= 4, qPrintable(describe(r.reports))); // 0, blocks …, 1
        QVERIFY2(r.monotoneInUnitRange(), qPrintable(describe(r.reports)));
        QCOMPARE(r.last(), 1.0);
        // In between, the fractions are the bytes consumed: strictly inside (0, 1).
        QVERIFY(r.reports[1].fraction > 0.0 && r.reports[1].fraction < 1.0);
    }

    void csvCancelStopsTheRead_data()
    {
        QTest::addColumn<bool>("atFirstReport");
        QTest::newRow("at the first report") << true;
        QTest::newRow("at the first block boundary") << false;
    }

    void csvCancelStopsTheRead()
    {
        QFETCH(bool, atFirstReport);
        Recorder r;
        r.cancelWhen
            = [atFirstReport](const Report &report) { return atFirstReport || report.fraction > 0.0; };
        ReadOptions options;
        options.progress = &r.progress;
        ReadReport report;
        auto track = readTrack(m_csv, InputRole::Truth, options, &report);
        QVERIFY(!track);
        QCOMPARE(track.error().message, QStringLiteral("cancelled"));
        QVERIFY(track.error().cancelled);
        QVERIFY(isCancelled(track.error()));
        QCOMPARE(track.error().file, m_csv);
        QVERIFY(report.rowsRead < kCsvRows);
        if (!atFirstReport)
            QVERIFY(report.rowsRead > 0); // one block was read
        QVERIFY(r.last() < 1.0);
        // Not every error is a cancel.
        QVERIFY(!isCancelled(makeError(QStringLiteral("bad"))));
    }

    void gpxReportsAndCancels()
    {
        {
            Recorder r;
            ReadOptions options;
            options.progress = &r.progress;
            ReadReport report;
            auto track = readTrack(m_gpx, InputRole::Estimates, options, &report);
            QVERIFY2(track, qPrintable(track ? QString() : track.error().toString()));
            QCOMPARE(track->fixes.size(), std::size_t(kPoints));
            QVERIFY2(r.reports.size() >= 3, qPrintable(describe(r.reports)));
            QVERIFY2(r.monotoneInUnitRange(), qPrintable(describe(r.reports)));
            QVERIFY(r.reports.front().fraction > 0.0 && r.reports.front().fraction < 1.0);
            QCOMPARE(r.last(), 1.0);
        }
        Recorder r;
        r.cancelWhen = [](const Report &) { return true; };
        ReadOptions options;
        options.progress = &r.progress;
        ReadReport report;
        auto track = readTrack(m_gpx, InputRole::Estimates, options, &report);
        QVERIFY(!track);
        QCOMPARE(track.error().message, QStringLiteral("cancelled"));
        QVERIFY(track.error().cancelled);
        QVERIFY(report.rowsRead < kPoints);
        QCOMPARE(r.reports.size(), std::size_t(1));
    }

    void kmlReportsAndCancels()
    {
        {
            Recorder r;
            ReadOptions options;
            options.progress = &r.progress;
            auto track = readTrack(m_kml, InputRole::Truth, options);
            QVERIFY2(track, qPrintable(track ? QString() : track.error().toString()));
            QCOMPARE(track->fixes.size(), std::size_t(kPoints));
            QVERIFY2(r.reports.size() >= 5, qPrintable(describe(r.reports)));
            QVERIFY2(r.monotoneInUnitRange(), qPrintable(describe(r.reports)));
            QCOMPARE(r.last(), 1.0);
        }
        Recorder r;
        r.cancelWhen = [](const Report &) { return true; };
        ReadOptions options;
        options.progress = &r.progress;
        auto track = readTrack(m_kml, InputRole::Truth, options);
        QVERIFY(!track);
        QCOMPARE(track.error().message, QStringLiteral("cancelled"));
        QVERIFY(track.error().cancelled);
        QCOMPARE(r.reports.size(), std::size_t(1));
        QVERIFY(r.last() < 0.7); // still parsing the XML
    }

    void loadExperimentReportsEachFileInOrder()
    {
        Project project;
        project.truth.path = m_csv;
        project.estimates.path = m_gpx;
        project.sensorsFile.path = m_sensors;
        Recorder r;
        auto experiment = loadExperiment(project, &r.progress);
        QVERIFY2(experiment, qPrintable(experiment ? QString() : experiment.error().toString()));
        QCOMPARE(experiment->truth.fixes.size(), std::size_t(kCsvRows));
        QCOMPARE(experiment->estimates.fixes.size(), std::size_t(kPoints));
        QCOMPARE(experiment->sensors.size(), std::size_t(3));
        QVERIFY2(r.monotoneInUnitRange(), qPrintable(describe(r.reports)));
        QCOMPARE(r.last(), 1.0);

        // The stages, in order, each appearing once as a run.
        QStringList stages;
        for (const Report &report : r.reports)
            if (stages.isEmpty() || stages.back() != report.stage)
                stages << report.stage;
        QCOMPARE(stages,
            QStringList({ QStringLiteral("Reading truth.csv"), QStringLiteral("Reading estimates.gpx"),
                QStringLiteral("Reading sensors.kml") }));
        // Each file's share is its share of the bytes: a stage starts where the files before end.
        const double truth = double(QFileInfo(m_csv).size());
        const double estimates = double(QFileInfo(m_gpx).size());
        const double total = truth + estimates + double(QFileInfo(m_sensors).size());
        auto stageStart = [&r](const QString &stage) {
            for (const Report &report : r.reports)
                if (report.stage == stage)
                    return report.fraction;
            return -1.0;
        };
        QCOMPARE(stageStart(QStringLiteral("Reading truth.csv")), 0.0);
        QVERIFY(std::abs(stageStart(QStringLiteral("Reading estimates.gpx")) - truth / total) < 1e-12);
        QVERIFY(std::abs(stageStart(QStringLiteral("Reading sensors.kml")) - (truth + estimates) / total)
            < 1e-12);

        // A cancel while the estimates are read: the sensors are never reached.
        Recorder cancelling;
        cancelling.cancelWhen
            = [](const Report &report) { return report.stage == QStringLiteral("Reading estimates.gpx"); };
        auto cancelled = loadExperiment(project, &cancelling.progress);
        QVERIFY(!cancelled);
        QVERIFY(cancelled.error().cancelled);
        QCOMPARE(cancelled.error().message, QStringLiteral("cancelled"));
        QCOMPARE(cancelling.reports.back().stage, QStringLiteral("Reading estimates.gpx"));
        QVERIFY(cancelling.last() < 1.0);

        // Without a reporter nothing changes.
        auto plain = loadExperiment(project);
        QVERIFY(plain);
        QCOMPARE(plain->truth.fixes.size(), experiment->truth.fixes.size());
    }
};

QTEST_GUILESS_MAIN(TestProgress)
#include "tst_progress.moc"
