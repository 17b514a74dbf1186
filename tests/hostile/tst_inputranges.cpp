// Issue #29, "nothing absurd is ever printed as a result": input that was accepted and produced
// silent nonsense with exit 0, against the real `skytrace --headless` binary. Each bad value is now
// refused with the one line of DESIGN §9 (exit 2) naming the file and the reason; a flight across
// midnight in hh:mm:ss times lasts its minute; repeated per-segment warnings are one line; and a
// filter whose state still turns non-finite stops, says so and keeps its NaN out of the statistics.

#include "analysis/analysis.h"
#include "hostilerun.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <limits>

namespace {

using namespace skytrace::test;

// The test flight's 60 s in hh:mm:ss times from 23:59:30 (truth at 10 Hz, estimates at 1 Hz, as
// truthCsv / estimatesCsv): midnight is half way. `ms` after 23:59:30.000.
QByteArray clock(int ms)
{
    const int t = (86370000 + ms) % 86400000;
    return QStringLiteral("%1:%2:%3.%4")
        .arg(t / 3600000, 2, 10, QLatin1Char('0'))
        .arg(t / 60000 % 60, 2, 10, QLatin1Char('0'))
        .arg(t / 1000 % 60, 2, 10, QLatin1Char('0'))
        .arg(t % 1000, 3, 10, QLatin1Char('0'))
        .toUtf8();
}

QByteArray truthAcrossMidnight()
{
    QByteArray csv = "time,lat,lon,alt\n";
    for (int i = 0; i <= 600; ++i)
        csv += clock(100 * i) + ",35.77," + QByteArray::number(-78.66 + i * 0.1 * 10.0 / 90000.0, 'f', 9)
            + ",100\n";
    return csv;
}

QByteArray estimatesAcrossMidnight()
{
    QByteArray csv = "time,lat,lon\n";
    for (int i = 1; i < 60; ++i)
        csv += clock(1000 * i + 50) + ",35.7701,"
            + QByteArray::number(-78.66 + (i + 0.05) * 10.0 / 90000.0, 'f', 9) + "\n";
    return csv;
}

QJsonObject readJson(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QJsonDocument::fromJson(f.readAll()).object();
}

} // namespace

class TestInputRanges : public QObject
{
    Q_OBJECT
    QTemporaryDir m_root;
    int m_case = 0;

    // A fresh folder with the good truth and estimates files and a project with `extra` (JSON after
    // the sensors), the given truth object and "estimates" key.
    QString caseProject(const QString &extra, const QString &truth = QStringLiteral(R"({"path": "gps.csv"})"),
        const QString &estimates = QStringLiteral(R"("estimates": {"path": "rf.csv"})"))
    {
        const QString dir = m_root.filePath(QString::number(++m_case));
        QDir().mkpath(dir);
        writeFile(dir + QStringLiteral("/gps.csv"), truthCsv());
        writeFile(dir + QStringLiteral("/rf.csv"), estimatesCsv());
        QByteArray json = projectJson(truth, extra);
        json.replace(R"("estimates": {"path": "rf.csv"})", estimates.toUtf8());
        writeFile(dir + QStringLiteral("/p.skytrace.json"), json);
        return dir + QStringLiteral("/p.skytrace.json");
    }

    Run headless(const QString &project, const QString &out)
    {
        return runSkytrace(
            { QStringLiteral("--headless"), QStringLiteral("--project"), project, QStringLiteral("--out"),
                out, QStringLiteral("--formats"), QStringLiteral("none") },
            60000);
    }

private slots:
    void initTestCase()
    {
        QVERIFY(m_root.isValid());
        QVERIFY2(QFile::exists(kBinary), qPrintable(kBinary));
    }

    // Each was exit 0 with numbers printed: now exit 2 and one line naming the file and the reason.
    void refused_data()
    {
        QTest::addColumn<QString>("project");
        QTest::addColumn<QString>("file"); // the line must name it
        QTest::addColumn<QString>("problem"); // and say this

        const QString p = QStringLiteral("p.skytrace.json");
        // Two roles, one column: lat and lon both read from "lat" (a track along the diagonal).
        QTest::newRow("estimates: lat and lon from one column")
            << caseProject({}, QStringLiteral(R"({"path": "gps.csv"})"),
                   QStringLiteral(
                       R"("estimates": {"path": "rf.csv", "columns": {"lat": "lat", "lon": "lat"}})"))
            << p << "\"estimates.columns\": column \"lat\" is given for both lat and lon";
        QTest::newRow("truth: lat and lon from one column")
            << caseProject(
                   {}, QStringLiteral(R"({"path": "gps.csv", "columns": {"lon": "lat", "lat": "lat"}})"))
            << p << "\"truth.columns\": column \"lat\" is given for both lat and lon";
        // The same column through another spelling, or given for one role and found for another: the
        // reader refuses it against the data file.
        QTest::newRow("estimates: lon given the detected lat column")
            << caseProject({}, QStringLiteral(R"({"path": "gps.csv"})"),
                   QStringLiteral(R"("estimates": {"path": "rf.csv", "columns": {"lon": "LAT"}})"))
            << "rf.csv:1"
            << "column \"lat\" is given for lon but is the lat column (found by its name)";
        // τ = 1e-300 made the Singer filter NaN from k = 2 and printed "EKF mean 11.10 m".
        const QString segment
            = QStringLiteral(R"(, "segments": [{"name": "S1", "start_s": 0, "end_s": 60, %1}])");
        QTest::newRow("Singer tau 1e-300")
            << caseProject(
                   segment.arg(QStringLiteral(R"("model": "Singer", "q": {"x": 1, "y": 1, "tau": 1e-300})")))
            << p << "segments[0] \"S1\": q.tau must be from 0.001 to 1e+06, got 1e-300";
        QTest::newRow("CA q 1e-300") << caseProject(
            segment.arg(QStringLiteral(R"("model": "CA", "q": {"x": 1e-300, "y": 1})")))
                                     << p << "segments[0] \"S1\": q.x must be from 1e-12 to 1e+12";
        QTest::newRow("CT r 1e-300") << caseProject(
            segment.arg(QStringLiteral(R"("model": "CT", "r": {"x": 1e-300, "y": 1})")))
                                     << p << "segments[0] \"S1\": r.x must be from 1e-08 to 1e+12";
        QTest::newRow("max_error_m 1e300")
            << caseProject(QStringLiteral(R"(, "cleaning": {"max_error_m": 1e300})")) << p
            << "\"cleaning.max_error_m\" must be a positive number of metres of at most 1e+07";
        QTest::newRow("gating probability 5 (gating off)")
            << caseProject(QStringLiteral(R"(, "filter": {"gating": {"probability": 5}})")) << p
            << "\"filter.gating.probability\" must lie strictly between 0 and 1, got 5";
    }

    void refused()
    {
        QFETCH(QString, project);
        QFETCH(QString, file);
        QFETCH(QString, problem);
        const QString out = QFileInfo(project).absolutePath() + QStringLiteral("/out");
        const Run r = headless(project, out);
        QVERIFY2(
            r.exitCode == 2, qPrintable(QStringLiteral("exit %1: %2").arg(r.exitCode).arg(r.err.left(600))));
        checkOneLine(r, file, problem);
        QVERIFY2(!QFileInfo::exists(out), "an output folder was left behind");
    }

    // hh:mm:ss times on a configured date, 23:59:30 → 00:00:30: the rows were "sorted" and the 60 s
    // flight became 0 … 86,399.5 s with its second half first. Now it is the minute it was.
    void flightAcrossMidnight()
    {
        const QString dir = m_root.filePath(QStringLiteral("midnight"));
        QDir().mkpath(dir);
        writeFile(dir + QStringLiteral("/gps.csv"), truthAcrossMidnight());
        writeFile(dir + QStringLiteral("/rf.csv"), estimatesAcrossMidnight());
        QByteArray json = projectJson(
            QStringLiteral(R"({"path": "gps.csv", "time_format": "hms", "date": "2024-05-14"})"),
            QStringLiteral(R"(, "segments": [{"name": "S1", "start_s": 0, "end_s": 60, "model": "CV"}])"));
        json.replace(
            R"("estimates": {"path": "rf.csv"})", R"("estimates": {"path": "rf.csv", "date": "2024-05-14"})");
        writeFile(dir + QStringLiteral("/p.skytrace.json"), json);
        const QString out = dir + QStringLiteral("/out");
        const Run r = headless(dir + QStringLiteral("/p.skytrace.json"), out);
        checkWarning(
            r, QStringLiteral("gps.csv"), QStringLiteral("the times of day pass midnight at line 302"));
        checkWarning(r, QStringLiteral("rf.csv"), QStringLiteral("taken as on the next day (2024-05-15)"));
        QVERIFY2(!r.err.contains(QLatin1String("sorted")), qPrintable(r.err));

        const QJsonObject report = readJson(out + QStringLiteral("/report.json"));
        QVERIFY(!report.isEmpty());
        QCOMPARE(report[QStringLiteral("frame")][QStringLiteral("t0_utc")].toString(),
            QStringLiteral("2024-05-14T23:59:30.000Z"));
        const QJsonObject inputs = report[QStringLiteral("inputs")].toObject();
        for (const char *input : { "truth", "estimates" })
            QVERIFY2(!inputs[QLatin1String(input)][QStringLiteral("sorted")].toBool(), input);
        QCOMPARE(report[QStringLiteral("counts")][QStringLiteral("paired")].toInt(), 59);
        const QJsonObject s1 = report[QStringLiteral("segments")].toArray().at(0).toObject();
        QCOMPARE(s1[QStringLiteral("n")].toInt(), 59);
        // The points' times: 1.05 … 59.05 s, in order.
        QFile points(out + QStringLiteral("/points.csv"));
        QVERIFY(points.open(QIODevice::ReadOnly));
        const QList<QByteArray> rows = points.readAll().trimmed().split('\n');
        QCOMPARE(rows.size(), 60);
        QCOMPARE(rows.at(1).split(',').at(1).toDouble(), 1.05);
        QCOMPARE(rows.last().split(',').at(1).toDouble(), 59.05);
        QCOMPARE(rows.last().split(',').at(2), QByteArray("2024-05-15T00:00:29.050Z"));
    }

    // 10,000 hand-made segments, 9,998 of them outside the data: 9,998 warning lines before, one now,
    // with the count and the first names.
    void repeatedSegmentWarningsAreOneLine()
    {
        QString segments = QStringLiteral(R"({"name": "S1", "start_s": 0, "end_s": 29}, )"
                                          R"({"name": "S2", "start_s": 30, "end_s": 60})");
        for (int i = 3; i <= 10000; ++i)
            segments += QStringLiteral(R"(, {"name": "S%1", "start_s": %2, "end_s": %3})")
                            .arg(i)
                            .arg(1000 + 2 * i)
                            .arg(1001 + 2 * i);
        const QString project = caseProject(QStringLiteral(R"(, "segments": [%1])").arg(segments));
        const Run r = headless(project, QFileInfo(project).absolutePath() + QStringLiteral("/out"));
        QVERIFY2(
            r.exitCode == 0, qPrintable(QStringLiteral("exit %1: %2").arg(r.exitCode).arg(r.err.left(600))));
        const QStringList lines = r.err.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QCOMPARE(lines,
            QStringList { QStringLiteral("warning: 9998 segments (\"S3\", \"S4\", \"S5\" and 9995 more): "
                                         "0 paired points inside; at least 2 are needed to filter") });

        // A few of one kind stay a line each, as before.
        const QString few = caseProject(QStringLiteral(
            R"(, "segments": [{"name": "S1", "start_s": 0, "end_s": 60}, {"name": "S2", "start_s": 100, "end_s": 101},
                {"name": "S3", "start_s": 200, "end_s": 201}])"));
        const Run f = headless(few, QFileInfo(few).absolutePath() + QStringLiteral("/out"));
        QCOMPARE(f.err.split(QLatin1Char('\n'), Qt::SkipEmptyParts),
            QStringList({ QStringLiteral("warning: segment \"S2\": 0 paired points inside; at least 2 are "
                                         "needed to filter"),
                QStringLiteral(
                    "warning: segment \"S3\": 0 paired points inside; at least 2 are needed to filter") }));
    }

    // The second line of defence, in the analysis itself: a run whose state turns non-finite (here a
    // NaN estimate, which no reader lets through) stops there; its segment lost track with the reason
    // "non-finite state at k = …", the run's warnings say so in one line, and the points from there
    // have no EKF output instead of a NaN in the statistics.
    void nonFiniteStateStopsTheSegment()
    {
        using namespace skytrace;
        PreparedData data;
        for (int i = 0; i <= 200; ++i) {
            data.truthT.push_back(i * 0.1);
            data.truthX.push_back(i * 1.0);
            data.truthY.push_back(0.0);
            data.truthAlt.push_back(0.0);
            data.truthTimes.push_back(TimeNs(i) * 100 * kNsPerMs);
        }
        for (int k = 0; k < 20; ++k) {
            PairedPoint p;
            p.estimateIndex = k;
            p.t = TimeNs(k) * kNsPerSecond;
            p.truth = Eigen::Vector2d(k * 10.0, 0.0);
            p.estimate = p.truth + Eigen::Vector2d(1.0, -1.0);
            if (k == 12)
                p.estimate.x() = std::numeric_limits<double>::quiet_NaN();
            data.alignment.pairs.push_back(p);
        }
        Project project;
        Segment s;
        s.name = QStringLiteral("S1");
        s.startS = 0;
        s.endS = 19;
        s.model = MotionModel::CV;
        project.segments.push_back(s);
        const AnalysisResult result = analyze(data, project);
        const SegmentResult &sr = result.segments.at(0);
        QCOMPARE(sr.consistencyRaw.lostTrack.reason, DivergenceReason::NonFinite);
        QCOMPARE(sr.consistencyRaw.lostTrack.firstK, 13);
        QCOMPARE(sr.consistencyRaw.lostTrack.description(), QStringLiteral("non-finite state at k = 13"));
        QCOMPARE(result.divergedRaw, 1);
        QVERIFY(!sr.consistencyClean.lost()); // the NaN point is no clean point
        QVERIFY(result.warnings.contains(QStringLiteral(
            "segment \"S1\": the EKF stopped on a non-finite state (raw run at k = 13); the points from "
            "there have no EKF output")));
        for (const PointResult &p : result.points)
            QCOMPARE(p.output(Estimator::EkfRaw).has_value(), p.k < 13);
        QCOMPARE(result.run(Estimator::EkfRaw).stats.n, 12);
        QVERIFY(std::isfinite(result.run(Estimator::EkfRaw).stats.mean));
        QCOMPARE(result.run(Estimator::EkfClean).stats.n, 19);
    }
};

QTEST_GUILESS_MAIN(TestInputRanges)
#include "tst_inputranges.moc"
