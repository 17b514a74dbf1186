// End-to-end tests of `skytrace --headless`: the real binary, real files on disk, exit codes and the
// one-line messages of DESIGN §9.

#include "headlessrunner.h"
#include "outputstage.h"
#ifdef SKYTRACE_WITH_GUI
#include "analysis/analysisrun.h"
#include "analysis/strategies.h"
#include "export/strategytables.h"
#include "figures/figureexporter.h"
#endif

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>

#include <cmath>

using namespace skytrace;

namespace {

const QString kBinary = QStringLiteral(SKYTRACE_BINARY_DIR "/app/skytrace");

struct Run
{
    int exitCode = -1;
    QString out;
    QString err;
};

Run runSkytrace(const QStringList &args)
{
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    p.setProcessEnvironment(env);
    p.start(kBinary, args);
    if (!p.waitForFinished(120000))
        return {};
    return { p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2,
        QString::fromUtf8(p.readAllStandardOutput()), QString::fromUtf8(p.readAllStandardError()) };
}

void writeFile(const QString &path, const QByteArray &data)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(data);
}

// A straight east-bound flight at 10 m/s near Raleigh, truth at 10 Hz for 60 s; estimates at 1 Hz with
// a fixed north offset of `offsetDeg` (and one big glitch), so every error is known in closed form.
QByteArray truthCsv()
{
    QByteArray csv = "time,lat,lon,alt\n";
    for (int i = 0; i <= 600; ++i) {
        const double t = i * 0.1;
        const double lon = -78.66 + t * 10.0 / 90000.0; // ~ 0.9 m per 1e-5 deg at 35.77 N
        csv += QStringLiteral("2024-05-14T14:00:%1Z,35.77,%2,100\n")
                   .arg(t, 6, 'f', 3, QLatin1Char('0'))
                   .arg(lon, 0, 'f', 9)
                   .toUtf8();
    }
    return csv;
}

QByteArray estimatesCsv(double offsetDeg, bool glitch)
{
    QByteArray csv = "time,lat,lon\n";
    for (int i = 1; i < 60; ++i) {
        const double t = i + 0.05;
        const double lon = -78.66 + t * 10.0 / 90000.0;
        const double lat = 35.77 + offsetDeg + ((glitch && i == 30) ? 0.0015 : 0.0);
        csv += QStringLiteral("2024-05-14T14:00:%1Z,%2,%3\n")
                   .arg(t, 6, 'f', 3, QLatin1Char('0'))
                   .arg(lat, 0, 'f', 9)
                   .arg(lon, 0, 'f', 9)
                   .toUtf8();
    }
    return csv;
}

QByteArray projectJson(const QString &truth, const QString &estimates, const QString &extra = {})
{
    return QStringLiteral(R"({"skytrace": 1, "truth": {"path": "%1"}, "estimates": {"path": "%2"},
        "sensors": [{"name": "A", "lat": 35.769, "lon": -78.661}, {"name": "B", "lat": 35.771, "lon": -78.659}]%3})")
        .arg(truth, estimates, extra)
        .toUtf8();
}

// The demo project with absolute input paths, its segments replaced by `segments` and `extra`
// top-level keys merged in, written into dir as name.skytrace.json.
QString demoVariant(const QTemporaryDir &dir, const QString &name, const QJsonObject &extra)
{
    const QString demo = QStringLiteral(SKYTRACE_SOURCE_DIR "/resources/demo/demo.skytrace.json");
    QFile f(demo);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    QJsonObject root = QJsonDocument::fromJson(f.readAll()).object();
    const QDir demoDir = QFileInfo(demo).absoluteDir();
    for (const char *key : { "truth", "estimates", "sensors" }) {
        QJsonObject input = root.value(QLatin1String(key)).toObject();
        if (!input.contains(QStringLiteral("path")))
            continue; // inline sensors
        input.insert(
            QStringLiteral("path"), demoDir.absoluteFilePath(input.value(QStringLiteral("path")).toString()));
        root.insert(QLatin1String(key), input);
    }
    for (auto it = extra.begin(); it != extra.end(); ++it)
        root.insert(it.key(), it.value());
    const QString path = dir.filePath(name + QStringLiteral(".skytrace.json"));
    writeFile(path, QJsonDocument(root).toJson());
    return path;
}

// A minute of truth, RF estimates with clean errors and one CV segment: p.skytrace.json in dir.
void writeOneSegmentExperiment(const QTemporaryDir &dir)
{
    writeFile(dir.filePath(QStringLiteral("gps.csv")), truthCsv());
    writeFile(dir.filePath(QStringLiteral("rf.csv")), estimatesCsv(0.0001, false));
    writeFile(dir.filePath(QStringLiteral("p.skytrace.json")),
        projectJson(QStringLiteral("gps.csv"), QStringLiteral("rf.csv"),
            QStringLiteral(R"(, "segments": [{"name": "S1", "start_s": 0, "end_s": 59.5, "model": "CV"}])")));
}

QJsonObject readReport(const QString &out)
{
    QFile f(out + QStringLiteral("/report.json"));
    return f.open(QIODevice::ReadOnly) ? QJsonDocument::fromJson(f.readAll()).object() : QJsonObject();
}

} // namespace

class TestHeadless : public QObject
{
    Q_OBJECT
private slots:
    void helpAndVersion()
    {
        const Run help = runSkytrace({ QStringLiteral("--help") });
        QCOMPARE(help.exitCode, 0);
        QVERIFY(help.out.contains(QStringLiteral("--headless")));
        // The program's name, not Qt's placeholder for a parser used before the application exists.
        QVERIFY2(help.out.startsWith(QStringLiteral("Usage: skytrace ")), qPrintable(help.out.left(80)));
        QVERIFY(!help.out.contains(QStringLiteral("<executable_name>")));
        const Run version = runSkytrace({ QStringLiteral("--version") });
        QCOMPARE(version.exitCode, 0);
        QVERIFY(version.out.startsWith(QStringLiteral("skytrace ")));
        QCOMPARE(runSkytrace({ QStringLiteral("--headless") }).exitCode, 1);
        QCOMPARE(runSkytrace({ QStringLiteral("--bogus") }).exitCode, 1);
        QCOMPARE(
            runSkytrace({ QStringLiteral("--headless"), QStringLiteral("--demo"), QStringLiteral("--out"),
                            QStringLiteral("/tmp/x"), QStringLiteral("--formats"), QStringLiteral("bmp") })
                .exitCode,
            1);
    }

    void analysisOfAKnownExperiment()
    {
        QTemporaryDir dir;
        writeFile(dir.filePath(QStringLiteral("gps.csv")), truthCsv());
        writeFile(dir.filePath(QStringLiteral("rf.csv")), estimatesCsv(0.0001, true)); // ≈ 11.09 m north
        writeFile(dir.filePath(QStringLiteral("p.skytrace.json")),
            projectJson(QStringLiteral("gps.csv"), QStringLiteral("rf.csv"),
                QStringLiteral(
                    R"(, "segments": [{"name": "S1", "start_s": 0, "end_s": 59.5, "model": "CV"}])")));
        const QString out = dir.filePath(QStringLiteral("out"));
        const Run r = runSkytrace({ QStringLiteral("--headless"), QStringLiteral("--project"),
            dir.filePath(QStringLiteral("p.skytrace.json")), QStringLiteral("--out"), out,
            QStringLiteral("--formats"), QStringLiteral("png") });
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));

        QFile reportFile(out + QStringLiteral("/report.json"));
        QVERIFY(reportFile.open(QIODevice::ReadOnly));
        const QJsonObject report = QJsonDocument::fromJson(reportFile.readAll()).object();
        const QJsonObject counts = report.value(QStringLiteral("counts")).toObject();
        QCOMPARE(counts.value(QStringLiteral("truth_samples")).toInt(), 601);
        QCOMPARE(counts.value(QStringLiteral("estimates")).toInt(), 59);
        QCOMPARE(counts.value(QStringLiteral("paired")).toInt(), 59);
        QCOMPARE(counts.value(QStringLiteral("unpaired")).toInt(), 0);
        QCOMPARE(counts.value(QStringLiteral("cleaned_away")).toInt(), 1); // the glitch (≈ 177 m)

        // Independent number: 0.0001° of latitude at 35.77° N on WGS84 is M·Δφ with the meridian radius
        // M = a(1−e²)/(1−e² sin²φ)^1.5 → 11.0935 m (the local frame is at height 0, no altitude).
        const double a = 6378137.0, f = 1 / 298.257223563, e2 = f * (2 - f);
        const double s = std::sin(35.77 * M_PI / 180);
        const double meridian = a * (1 - e2) / std::pow(1 - e2 * s * s, 1.5);
        const double expected = meridian * 0.0001 * M_PI / 180;
        const QJsonObject clean
            = report.value(QStringLiteral("overall")).toObject().value(QStringLiteral("rf_clean")).toObject();
        QCOMPARE(clean.value(QStringLiteral("n")).toInt(), 58);
        QVERIFY2(std::abs(clean.value(QStringLiteral("mean")).toDouble() - expected) < 0.02,
            qPrintable(QString::number(clean.value(QStringLiteral("mean")).toDouble())));
        QVERIFY(clean.value(QStringLiteral("std")).toDouble() < 0.02);
        const QJsonObject raw
            = report.value(QStringLiteral("overall")).toObject().value(QStringLiteral("rf_raw")).toObject();
        QVERIFY(std::abs(raw.value(QStringLiteral("max")).toDouble() - meridian * 0.0016 * M_PI / 180) < 0.1);

        QFile points(out + QStringLiteral("/points.csv"));
        QVERIFY(points.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = points.readAll().split('\n');
        QCOMPARE(lines.front(),
            QByteArray("k,t_s,time_utc,segment,model,gps_x_m,gps_y_m,rf_x_m,rf_y_m,rf_err_m,clean,"
                       "ekf_raw_x_m,ekf_raw_y_m,ekf_raw_err_m,ekf_clean_x_m,ekf_clean_y_m,"
                       "ekf_clean_err_m,gated"));
        QCOMPARE(lines.size(), 59 + 2); // header, 59 rows, trailing empty
        const QList<QByteArray> first = lines[1].split(',');
        QCOMPARE(first.size(), 18);
        QCOMPARE(first[0], QByteArray("1"));
        QCOMPARE(first[2], QByteArray("2024-05-14T14:00:01.050Z"));
        QCOMPARE(first[3], QByteArray("S1"));
        QCOMPARE(first[10], QByteArray("1"));
        QCOMPARE(lines[30].split(',')[10], QByteArray("0")); // the glitch is not clean
        QVERIFY(QFile::exists(out + QStringLiteral("/segments.tex")));
        QVERIFY(QFile::exists(out + QStringLiteral("/segments.md")));
    }

    void gatedRunInTheReport()
    {
        // The same flight with NIS gating on: report.json gets overall and per-segment ekf_gated, the
        // paper's ekf_raw is the ungated run, and points.csv flags the 177 m glitch (row k = 30).
        QTemporaryDir dir;
        writeFile(dir.filePath(QStringLiteral("gps.csv")), truthCsv());
        writeFile(dir.filePath(QStringLiteral("rf.csv")), estimatesCsv(0.0001, true));
        const auto runWith = [&](bool gating) {
            const QString name = gating ? QStringLiteral("gated") : QStringLiteral("plain");
            writeFile(dir.filePath(name + QStringLiteral(".skytrace.json")),
                projectJson(QStringLiteral("gps.csv"), QStringLiteral("rf.csv"),
                    QStringLiteral(
                        R"(, "segments": [{"name": "S1", "start_s": 0, "end_s": 59.5, "model": "CV"}],
                        "filter": {"gating": {"enabled": %1}})")
                        .arg(gating ? QStringLiteral("true") : QStringLiteral("false"))));
            const QString out = dir.filePath(name);
            const Run r = runSkytrace({ QStringLiteral("--headless"), QStringLiteral("--project"),
                dir.filePath(name + QStringLiteral(".skytrace.json")), QStringLiteral("--out"), out,
                QStringLiteral("--formats"), QStringLiteral("svg") });
            if (r.exitCode != 0)
                qWarning("%s", qPrintable(r.err));
            return out;
        };
        const QString plain = runWith(false);
        const QString gated = runWith(true);
        const auto report = [](const QString &out) {
            QFile f(out + QStringLiteral("/report.json"));
            return f.open(QIODevice::ReadOnly) ? QJsonDocument::fromJson(f.readAll()).object()
                                               : QJsonObject();
        };
        const QJsonObject a = report(plain).value(QStringLiteral("overall")).toObject();
        const QJsonObject b = report(gated).value(QStringLiteral("overall")).toObject();
        QVERIFY(!a.contains(QStringLiteral("ekf_gated")));
        QVERIFY(b.contains(QStringLiteral("ekf_gated")));
        QCOMPARE(b.value(QStringLiteral("ekf_raw")), a.value(QStringLiteral("ekf_raw")));
        const QJsonObject g = b.value(QStringLiteral("ekf_gated")).toObject();
        QCOMPARE(g.value(QStringLiteral("n")).toInt(), 59);
        QVERIFY(g.value(QStringLiteral("max")).toDouble()
            < b.value(QStringLiteral("ekf_raw")).toObject().value(QStringLiteral("max")).toDouble());
        QCOMPARE(
            report(gated).value(QStringLiteral("counts")).toObject().value(QStringLiteral("gated")).toInt(),
            1);
        QVERIFY(report(gated)
                    .value(QStringLiteral("segments"))
                    .toArray()
                    .at(0)
                    .toObject()
                    .contains(QStringLiteral("ekf_gated")));
        QFile points(gated + QStringLiteral("/points.csv"));
        QVERIFY(points.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = points.readAll().split('\n');
        // The gated flag in DESIGN §9's column, the gated run's positions after the documented columns.
        const QList<QByteArray> header = lines[0].split(',');
        const qsizetype flag = header.indexOf("gated");
        QCOMPARE(flag, 17);
        QCOMPARE(header.mid(18), (QList<QByteArray> { "ekf_gated_x_m", "ekf_gated_y_m", "ekf_gated_err_m" }));
        for (int k = 1; k <= 59; ++k) {
            const QList<QByteArray> cells = lines[k].split(',');
            QCOMPARE(cells[flag], QByteArray(k == 30 ? "1" : "0"));
            QVERIFY(!cells[header.indexOf("ekf_gated_err_m")].isEmpty());
        }
    }

    void badInput_data()
    {
        QTest::addColumn<QByteArray>("truth");
        QTest::addColumn<QByteArray>("estimates");
        QTest::addColumn<QString>("extra");
        QTest::addColumn<QString>("file"); // the file the message must name
        QTest::addColumn<QString>("problem"); // a word of the problem
        QTest::addColumn<QString>("line"); // ":N" when a line applies

        const QByteArray truth = truthCsv();
        const QByteArray est = estimatesCsv(0.0001, false);
        QTest::newRow("empty truth") << QByteArray() << est << QString() << "gps.csv"
                                     << "empty" << QString();
        QTest::newRow("header only") << QByteArray("time,lat,lon\n") << est << QString() << "gps.csv"
                                     << "row" << QString();
        QTest::newRow("missing lat") << QByteArray("time,lon\n2024-05-14T14:00:00Z,-78.6\n") << est
                                     << QString() << "gps.csv"
                                     << "lat"
                                     << ":1";
        QTest::newRow("missing lon") << truth << QByteArray("time,lat\n2024-05-14T14:00:01Z,35.77\n")
                                     << QString() << "rf.csv"
                                     << "lon"
                                     << ":1";
        QTest::newRow("missing time")
            << QByteArray("lat,lon\n35.77,-78.66\n") << est << QString() << "gps.csv"
            << "time"
            << ":1";
        QTest::newRow("unparseable time")
            << QByteArray("time,lat,lon\nyesterday,35.77,-78.66\nlater,35.77,-78.66\n") << est << QString()
            << "gps.csv"
            << "time"
            << ":2";
        QByteArray outOfRange = "time,lat,lon\n";
        for (int i = 0; i < 10; ++i)
            outOfRange += QStringLiteral("2024-05-14T14:00:0%1Z,%2,-78.66\n")
                              .arg(i)
                              .arg(i < 5 ? 95.0 : 35.77)
                              .toUtf8();
        QTest::newRow("lat out of range") << outOfRange << est << QString() << "gps.csv"
                                          << "lat"
                                          << ":2";
        QByteArray lonOut = "time,lat,lon\n";
        for (int i = 0; i < 10; ++i)
            lonOut += QStringLiteral("2024-05-14T14:00:0%1Z,35.77,%2\n")
                          .arg(i)
                          .arg(i < 5 ? 200.0 : -78.66)
                          .toUtf8();
        QTest::newRow("lon out of range") << truth << lonOut << QString() << "rf.csv"
                                          << "lon"
                                          << ":2";
        QByteArray later = estimatesCsv(0.0001, false);
        later.replace("2024-05-14", "2024-05-15");
        QTest::newRow("no overlap") << truth << later << QString() << "rf.csv"
                                    << "overlap" << QString();
        QTest::newRow("unknown version") << truth << est << QStringLiteral("VERSION") << "p.skytrace.json"
                                         << "newer" << QString();
        QTest::newRow("missing file") << truth << est << QStringLiteral("MISSING") << "nothere.csv"
                                      << "not found" << QString();
        QTest::newRow("bad track tolerance") << truth << est << QStringLiteral("EXPORT") << "p.skytrace.json"
                                             << "export.track_tolerance_m" << QString();
    }
    void badInput()
    {
        QFETCH(QByteArray, truth);
        QFETCH(QByteArray, estimates);
        QFETCH(QString, extra);
        QFETCH(QString, file);
        QFETCH(QString, problem);
        QFETCH(QString, line);
        QTemporaryDir dir;
        writeFile(dir.filePath(QStringLiteral("gps.csv")), truth);
        writeFile(dir.filePath(QStringLiteral("rf.csv")), estimates);
        QByteArray project = projectJson(QStringLiteral("gps.csv"),
            extra == QLatin1String("MISSING") ? QStringLiteral("nothere.csv") : QStringLiteral("rf.csv"),
            extra == QLatin1String("EXPORT") ? QStringLiteral(R"(, "export": {"track_tolerance_m": -1})")
                                             : QString());
        if (extra == QLatin1String("VERSION"))
            project.replace("\"skytrace\": 1", "\"skytrace\": 7");
        writeFile(dir.filePath(QStringLiteral("p.skytrace.json")), project);
        const Run r = runSkytrace({ QStringLiteral("--headless"), QStringLiteral("--project"),
            dir.filePath(QStringLiteral("p.skytrace.json")), QStringLiteral("--out"),
            dir.filePath(QStringLiteral("out")) });
        QCOMPARE(r.exitCode, 2);
        const QStringList errLines = r.err.trimmed().split(QLatin1Char('\n'));
        QCOMPARE(errLines.size(), 1);
        const QString message = errLines.front();
        QVERIFY2(message.contains(file), qPrintable(message));
        QVERIFY2(message.contains(problem, Qt::CaseInsensitive), qPrintable(message));
        if (!line.isEmpty())
            QVERIFY2(message.contains(file + line), qPrintable(message));
        QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("out/report.json"))));
    }

    // "segmentation": {"mode": "auto"} and "tuning" reach the headless binary (issue #15): the
    // report's segments are the segmenter's (the same as runAnalysis in this process), and tuned
    // segments lower the EKF clean mean over the same points.
    void automaticSegmentsAndTuningInTheBinary()
    {
        QTemporaryDir dir;
        const QStringList args { QStringLiteral("--headless"), QStringLiteral("--formats"),
            QStringLiteral("svg"), QStringLiteral("--out") };
        const QString autoProject = demoVariant(dir, QStringLiteral("auto"),
            { { QStringLiteral("segments"), QJsonArray() },
                { QStringLiteral("segmentation"),
                    QJsonObject { { QStringLiteral("mode"), QStringLiteral("auto") } } } });
        const Run autoRun
            = runSkytrace(args + QStringList { dir.filePath(QStringLiteral("auto")), autoProject });
        QVERIFY2(autoRun.exitCode == 0, qPrintable(autoRun.err));
        const QJsonArray segments
            = readReport(dir.filePath(QStringLiteral("auto"))).value(QStringLiteral("segments")).toArray();
        auto project = loadProject(autoProject);
        QVERIFY(project);
        auto inProcess = runAnalysis(*project);
        QVERIFY(inProcess);
        QVERIFY(inProcess->project.segments.size() > 3);
        QCOMPARE(std::size_t(segments.size()), inProcess->project.segments.size());
        for (int i = 0; i < segments.size(); ++i)
            QCOMPARE(segments.at(i).toObject().value(QStringLiteral("name")).toString(),
                inProcess->project.segments[std::size_t(i)].name);

        const QString plainProject = demoVariant(dir, QStringLiteral("plain"), {});
        const QString tunedProject = demoVariant(dir, QStringLiteral("tuned"),
            { { QStringLiteral("tuning"),
                QJsonObject { { QStringLiteral("objective"), QStringLiteral("oracle") } } } });
        const Run plain
            = runSkytrace(args + QStringList { dir.filePath(QStringLiteral("plain")), plainProject });
        const Run tuned
            = runSkytrace(args + QStringList { dir.filePath(QStringLiteral("tuned")), tunedProject });
        QVERIFY2(plain.exitCode == 0 && tuned.exitCode == 0, qPrintable(plain.err + tuned.err));
        const QJsonObject plainReport = readReport(dir.filePath(QStringLiteral("plain")));
        const QJsonObject tunedReport = readReport(dir.filePath(QStringLiteral("tuned")));
        QVERIFY(!plainReport.contains(QStringLiteral("tuning")));
        const QJsonObject tuning = tunedReport.value(QStringLiteral("tuning")).toObject();
        QCOMPARE(tuning.value(QStringLiteral("objective")).toString(), QStringLiteral("oracle"));
        const QJsonArray fits = tuning.value(QStringLiteral("segments")).toArray();
        QCOMPARE(fits.size(), tunedReport.value(QStringLiteral("segments")).toArray().size());
        int tunedCount = 0;
        for (const QJsonValue &v : fits) {
            const QJsonObject fit = v.toObject();
            if (!fit.value(QStringLiteral("tuned")).toBool())
                continue;
            ++tunedCount;
            QVERIFY(fit.value(QStringLiteral("after")).toDouble()
                <= fit.value(QStringLiteral("before")).toDouble());
            QVERIFY(fit.value(QStringLiteral("q")).toObject().value(QStringLiteral("x")).toDouble() > 0.0);
        }
        QVERIFY(tunedCount > 0);
        const auto cleanMean = [](const QJsonObject &report, const char *what) {
            return report.value(QStringLiteral("overall"))
                .toObject()
                .value(QLatin1String("ekf_clean"))
                .toObject()
                .value(QLatin1String(what))
                .toDouble();
        };
        QCOMPARE(cleanMean(tunedReport, "n"), cleanMean(plainReport, "n"));
        QVERIFY2(cleanMean(tunedReport, "mean") < cleanMean(plainReport, "mean"),
            qPrintable(QStringLiteral("%1 vs %2")
                           .arg(cleanMean(tunedReport, "mean"))
                           .arg(cleanMean(plainReport, "mean"))));
    }

    void demoRun()
    {
        QTemporaryDir dir;
        const QString out = dir.filePath(QStringLiteral("demo"));
        const Run r = runSkytrace({ QStringLiteral("--headless"), QStringLiteral("--demo"),
            QStringLiteral("--out"), out, QStringLiteral("--formats"), QStringLiteral("png") });
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        // The console summary compares RF with the EKF over the same points, with their n (#10).
        const int n = QJsonDocument::fromJson([&] {
            QFile f(out + QStringLiteral("/report.json"));
            return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
        }())
                          .object()
                          .value(QStringLiteral("overall"))
                          .toObject()
                          .value(QStringLiteral("compared"))
                          .toObject()
                          .value(QStringLiteral("clean"))
                          .toObject()
                          .value(QStringLiteral("n"))
                          .toInt();
        QVERIFY2(n > 0 && r.out.contains(QStringLiteral("clean, same %1 points: RF mean").arg(n)),
            qPrintable(r.out));
        QFile reportFile(out + QStringLiteral("/report.json"));
        QVERIFY(reportFile.open(QIODevice::ReadOnly));
        const QJsonObject report = QJsonDocument::fromJson(reportFile.readAll()).object();
        const int paired
            = report.value(QStringLiteral("counts")).toObject().value(QStringLiteral("paired")).toInt();
        QVERIFY2(paired > 150 && paired < 400, qPrintable(QString::number(paired)));
        // DESIGN §11 shape: ~10 % glitches, clean mean and p90 of the paper's order, raw max ~200 m.
        const QJsonObject overall = report.value(QStringLiteral("overall")).toObject();
        const int cleanedAway
            = report.value(QStringLiteral("counts")).toObject().value(QStringLiteral("cleaned_away")).toInt();
        QVERIFY(cleanedAway > paired * 0.05 && cleanedAway < paired * 0.15);
        const QJsonObject clean = overall.value(QStringLiteral("rf_clean")).toObject();
        QVERIFY(clean.value(QStringLiteral("mean")).toDouble() > 5
            && clean.value(QStringLiteral("mean")).toDouble() < 11);
        QVERIFY(clean.value(QStringLiteral("p90")).toDouble() > 10
            && clean.value(QStringLiteral("p90")).toDouble() < 18);
        const double rawMax
            = overall.value(QStringLiteral("rf_raw")).toObject().value(QStringLiteral("max")).toDouble();
        QVERIFY(rawMax > 150 && rawMax < 260);
        // Eleven filtered segments S1..S11 with the paper's models.
        QStringList models;
        for (const QJsonValue &v : report.value(QStringLiteral("segments")).toArray()) {
            const QJsonObject s = v.toObject();
            if (s.value(QStringLiteral("model")).toString() != QLatin1String("excluded"))
                models << s.value(QStringLiteral("name")).toString() + QLatin1Char(':')
                        + s.value(QStringLiteral("model")).toString();
        }
        QCOMPARE(models,
            QStringList({ QStringLiteral("S1:CT"), QStringLiteral("S2:CT"), QStringLiteral("S3:CV"),
                QStringLiteral("S4:CA"), QStringLiteral("S5:CA"), QStringLiteral("S6:CV"),
                QStringLiteral("S7:CA"), QStringLiteral("S8:CV"), QStringLiteral("S9:CV"),
                QStringLiteral("S10:CV"), QStringLiteral("S11:CV") }));
        // points.csv: one row per paired point.
        QFile points(out + QStringLiteral("/points.csv"));
        QVERIFY(points.open(QIODevice::ReadOnly));
        QCOMPARE(points.readAll().count('\n'), paired + 1);
    }

    // --timings: one line of stage times on stdout and report.json "timings"; without it neither
    // (the golden outputs stay as they are).
    void timings()
    {
        QTemporaryDir dir;
        writeOneSegmentExperiment(dir);
        const auto report = [](const QString &path) {
            QFile f(path);
            return f.open(QIODevice::ReadOnly) ? QJsonDocument::fromJson(f.readAll()).object()
                                               : QJsonObject();
        };
        const QStringList args { QStringLiteral("--headless"), QStringLiteral("--project"),
            dir.filePath(QStringLiteral("p.skytrace.json")), QStringLiteral("--formats"),
            QStringLiteral("png"), QStringLiteral("--dpi"), QStringLiteral("50"), QStringLiteral("--out") };

        const Run plain = runSkytrace(args + QStringList { dir.filePath(QStringLiteral("plain")) });
        QVERIFY2(plain.exitCode == 0, qPrintable(plain.err));
        QVERIFY(!plain.out.contains(QStringLiteral("timings")));
        const QJsonObject plainReport = report(dir.filePath(QStringLiteral("plain/report.json")));
        QVERIFY(!plainReport.isEmpty());
        QVERIFY(!plainReport.contains(QStringLiteral("timings")));

        const Run timed = runSkytrace(
            args + QStringList { dir.filePath(QStringLiteral("timed")), QStringLiteral("--timings") });
        QVERIFY2(timed.exitCode == 0, qPrintable(timed.err));
        const QString line = timed.out.trimmed().split(QLatin1Char('\n')).back().trimmed();
        QVERIFY2(line.startsWith(QStringLiteral("timings (ms): read ")), qPrintable(timed.out));
        const QStringList stages { QStringLiteral("read"), QStringLiteral("prepare"),
            QStringLiteral("analyze"), QStringLiteral("tables"), QStringLiteral("tracks"),
            QStringLiteral("figures") };
        // The figures' pages run side by side: each figure's time on all threads is a part of the
        // "figures" stage, in parentheses after it.
        const QStringList figures { QStringLiteral("figure_trajectory"), QStringLiteral("figure_speed"),
            QStringLiteral("figure_cdf"), QStringLiteral("figure_segments") };
        QJsonObject timedReport = report(dir.filePath(QStringLiteral("timed/report.json")));
        const QJsonObject t = timedReport.take(QStringLiteral("timings")).toObject();
        double sum = 0;
        for (const QString &stage : stages) {
            const QJsonValue v = t.value(stage + QStringLiteral("_ms"));
            QVERIFY2(v.isDouble() && v.toDouble() >= 0, qPrintable(stage));
            QVERIFY2(
                line.contains(QString(stage).replace(QLatin1Char('_'), QLatin1Char(' ')) + QLatin1Char(' ')),
                qPrintable(line));
            sum += v.toDouble();
        }
        // The stages follow each other: together no longer than the whole run until the report.
        QVERIFY2(
            sum <= t.value(QStringLiteral("total_ms")).toDouble() + 0.01, qPrintable(QString::number(sum)));
        const double figuresMs = t.value(QStringLiteral("figures_ms")).toDouble();
        QVERIFY(figuresMs > 0);
        for (const QString &figure : figures) {
            const double ms = t.value(figure + QStringLiteral("_ms")).toDouble(-1);
            QVERIFY2(ms > 0 && ms <= figuresMs * QThread::idealThreadCount() + 1, qPrintable(figure));
            QVERIFY2(
                line.contains(QString(figure).replace(QLatin1Char('_'), QLatin1Char(' ')) + QLatin1Char(' ')),
                qPrintable(line));
        }
        QVERIFY2(line.contains(QStringLiteral(", figures "))
                && line.contains(QStringLiteral(" (on all threads: figure trajectory ")),
            qPrintable(line));
        QVERIFY(line.contains(QStringLiteral(", commit ")) && line.contains(QStringLiteral(", total ")));
        // Apart from the timings the reports are the same (but for the output folder's name).
        QCOMPARE(QJsonDocument(timedReport).toJson().replace("timed", "plain"),
            QJsonDocument(plainReport).toJson());
    }

    // The "wrote …" line: a figure written as several pages is one entry with its first and last
    // file; tables that share its stem and one-page figures are listed as they are.
    void writtenLineSummarizesPages()
    {
        QStringList names { QStringLiteral("report.json"), QStringLiteral("segments.csv"),
            QStringLiteral("segments.md"), QStringLiteral("segments.tex"), QStringLiteral("tracks.gpx"),
            QStringLiteral("speed.png"), QStringLiteral("speed.pdf") };
        for (int page = 1; page <= 12; ++page)
            for (const char *ext : { "png", "pdf" })
                names << (page == 1 ? QStringLiteral("segments.%1").arg(QLatin1String(ext))
                                    : QStringLiteral("segments-%1.%2").arg(page).arg(QLatin1String(ext)));
        QCOMPARE(summarizeFileNames(names),
            QStringLiteral("report.json, segments.csv, segments.md, segments.tex, tracks.gpx, speed.png, "
                           "speed.pdf, segments.png … segments-12.pdf (12 pages)"));
        // One page: every name.
        const QStringList onePage { QStringLiteral("cdf.png"), QStringLiteral("segments.png"),
            QStringLiteral("segments.svg") };
        QCOMPARE(summarizeFileNames(onePage), onePage.join(QStringLiteral(", ")));
        QCOMPARE(summarizeFileNames({}), QString());
    }

    // --formats none: every output but the figures; "none" with a format is refused.
    void formatsNone()
    {
        QTemporaryDir dir;
        writeOneSegmentExperiment(dir);
        const QString out = dir.filePath(QStringLiteral("out"));
        const QStringList args { QStringLiteral("--headless"), QStringLiteral("--project"),
            dir.filePath(QStringLiteral("p.skytrace.json")), QStringLiteral("--out"), out,
            QStringLiteral("--formats") };
        const Run r = runSkytrace(args + QStringList { QStringLiteral("None") });
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QStringList files = QDir(out).entryList(QDir::Files);
        QVERIFY2(
            files.contains(QStringLiteral("report.json")) && files.contains(QStringLiteral("points.csv")),
            qPrintable(files.join(u' ')));
        for (const QString &f : files)
            QVERIFY2(!f.endsWith(QLatin1String(".png")) && !f.endsWith(QLatin1String(".pdf"))
                    && !f.endsWith(QLatin1String(".svg")),
                qPrintable(f));
        const Run mixed = runSkytrace(args + QStringList { QStringLiteral("none,png") });
        QCOMPARE(mixed.exitCode, 1);
        QVERIFY2(mixed.err.contains(QStringLiteral("\"none\"")), qPrintable(mixed.err));
    }

    // --strategies writes the three strategy tables of the demo, as compareStrategies computes them
    // in this process; without it they are not written.
    void strategiesInTheBinary()
    {
        QTemporaryDir dir;
        const QStringList args { QStringLiteral("--headless"), QStringLiteral("--demo"),
            QStringLiteral("--formats"), QStringLiteral("png"), QStringLiteral("--dpi"), QStringLiteral("50"),
            QStringLiteral("--out") };
        const Run plain = runSkytrace(args + QStringList { dir.filePath(QStringLiteral("plain")) });
        QVERIFY2(plain.exitCode == 0, qPrintable(plain.err));
        QVERIFY(!QFileInfo::exists(dir.filePath(QStringLiteral("plain/strategies.csv"))));
        const Run r = runSkytrace(
            args + QStringList { dir.filePath(QStringLiteral("s")), QStringLiteral("--strategies") });
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        for (const char *name : { "strategies.csv", "strategies.md", "strategies.tex" })
            QVERIFY2(QFileInfo(dir.filePath(QStringLiteral("s/") + QLatin1String(name))).size() > 100, name);
        auto project = loadProject(QStringLiteral(SKYTRACE_SOURCE_DIR "/resources/demo/demo.skytrace.json"));
        QVERIFY(project);
        auto run = runAnalysis(*project);
        QVERIFY(run);
        QFile csv(dir.filePath(QStringLiteral("s/strategies.csv")));
        QVERIFY(csv.open(QIODevice::ReadOnly));
        QCOMPARE(csv.readAll(), strategiesCsv(compareStrategies(*run->data, run->project)));
    }

    // The output stage knows the outputs' names (an input with such a name in --out refuses the run;
    // the manifest lists nothing else): every name the exporters write is one of them, and the user's
    // own files are not.
    void outputNamesAreKnown()
    {
        for (const QString &name : { QStringLiteral("report.json"), QStringLiteral("points.csv"),
                 QStringLiteral("segments.csv"), QStringLiteral("overall.csv"), QStringLiteral("segments.md"),
                 QStringLiteral("segments.tex"), QStringLiteral("tracks.gpx"), QStringLiteral("tracks.kml"),
                 QStringLiteral("tracks.geojson"), QStringLiteral("strategies.csv"),
                 QStringLiteral("strategies.md"), QStringLiteral("strategies.tex") })
            QVERIFY2(OutputStage::isRunOutputName(name), qPrintable(name));
#ifdef SKYTRACE_WITH_GUI
        for (const FigureKind kind : allFigureKinds())
            for (const FigureFormat format : { FigureFormat::Png, FigureFormat::Pdf, FigureFormat::Svg })
                for (const int page : { 0, 1, 11 })
                    QVERIFY2(OutputStage::isRunOutputName(FigureExporter::fileName(kind, format, page)),
                        qPrintable(FigureExporter::fileName(kind, format, page)));
#endif
        for (const QString &name : { QStringLiteral("notes.txt"), QStringLiteral("trajectory.jpg"),
                 QStringLiteral("my-trajectory.png"), QStringLiteral("report.json.bak"),
                 QStringLiteral("cdf-.png"), QStringLiteral("segments-1.png"),
                 QStringLiteral("segments-02.png"), QStringLiteral("speed.PNG") })
            QVERIFY2(!OutputStage::isRunOutputName(name), qPrintable(name));
    }

    void cannotWriteOutput()
    {
        QTemporaryDir dir;
        writeFile(dir.filePath(QStringLiteral("gps.csv")), truthCsv());
        writeFile(dir.filePath(QStringLiteral("rf.csv")), estimatesCsv(0.0001, false));
        writeFile(dir.filePath(QStringLiteral("p.skytrace.json")),
            projectJson(QStringLiteral("gps.csv"), QStringLiteral("rf.csv")));
        writeFile(dir.filePath(QStringLiteral("blocker")), "a file, not a folder");
        const Run r = runSkytrace({ QStringLiteral("--headless"), QStringLiteral("--project"),
            dir.filePath(QStringLiteral("p.skytrace.json")), QStringLiteral("--out"),
            dir.filePath(QStringLiteral("blocker/out")) });
        QCOMPARE(r.exitCode, 3);
        QVERIFY(r.err.contains(QStringLiteral("blocker")));
    }
};

QTEST_GUILESS_MAIN(TestHeadless)
#include "tst_headless.moc"
