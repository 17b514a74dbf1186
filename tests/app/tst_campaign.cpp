// `skytrace --headless --campaign` end to end (issue #26, docs/campaigns.md): three flights simulated
// with skytrace-sim from the shared real flight (different seeds and sensor layouts), the AERPAW
// fixtures in the dataset's folder layout (no sensors, automatic segments), the real binary. Each
// campaign row is its flight's own report.json, the pooled rows are the flights' points.csv pooled,
// --jobs 2 writes the very bytes of --jobs 1, and bad input is one line.

#include "analysis/campaign.h"
#include "analysis/errorstatistics.h"

#include "hostilerun.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>

using namespace skytrace;
using namespace skytrace::test;

namespace {

const QString kSim = QStringLiteral(SKYTRACE_BINARY_DIR "/tools/skytrace-sim");
const QString kFlight = QStringLiteral(SKYTRACE_TEST_DATA_DIR "/flights/dji-air2s-airdata.csv");
const QString kAerpaw = QStringLiteral(SKYTRACE_TEST_DATA_DIR "/aerpaw");
const char *const kCampaignFiles[] = { "campaign.csv", "campaign.md", "campaign.tex", "campaign.json" };

QJsonObject readJson(const QString &path) { return QJsonDocument::fromJson(readFileBytes(path)).object(); }

// points.csv as columns by name (empty cells NaN).
QHash<QString, std::vector<double>> readPoints(const QString &path)
{
    const QStringList lines
        = QString::fromUtf8(readFileBytes(path)).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    QHash<QString, std::vector<double>> columns;
    if (lines.isEmpty())
        return columns;
    const QStringList header = lines.front().split(QLatin1Char(','));
    for (qsizetype i = 1; i < lines.size(); ++i) {
        // The first columns are plain numbers (names and quoted text come last).
        const QStringList cells = lines[i].split(QLatin1Char(','));
        for (qsizetype c = 0; c < header.size() && c < cells.size(); ++c) {
            bool ok = false;
            const double v = cells[c].toDouble(&ok);
            columns[header[c]].push_back(ok ? v : std::nan(""));
        }
    }
    return columns;
}

} // namespace

class TestCampaign : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_campaign; // the three simulated flights, by project file
    QString m_root; // the AERPAW fixtures in the dataset layout

    QString path(const QString &name) const { return m_dir.filePath(name); }

    Run campaign(const QString &what, const QString &out, int jobs = 1, const QStringList &more = {})
    {
        return runSkytrace(QStringList { QStringLiteral("--headless"), QStringLiteral("--campaign"), what,
                               QStringLiteral("--out"), out, QStringLiteral("--formats"),
                               QStringLiteral("none"), QStringLiteral("--jobs"), QString::number(jobs) }
                + more,
            180000);
    }

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        // Three flights from the one real flight: other seeds, sensor layouts and glitch rates.
        const QStringList variants[] = {
            { QStringLiteral("--seed"), QStringLiteral("1") },
            { QStringLiteral("--seed"), QStringLiteral("2"), QStringLiteral("--sensor-layout"),
                QStringLiteral("square:600") },
            { QStringLiteral("--seed"), QStringLiteral("3"), QStringLiteral("--glitch-rate"),
                QStringLiteral("0.2") },
        };
        QJsonArray flights;
        for (int i = 0; i < 3; ++i) {
            const QString out = path(QStringLiteral("sims/f%1").arg(i + 1));
            const Run sim = runProgram(kSim,
                QStringList { QStringLiteral("--truth"), kFlight, QStringLiteral("--out"), out,
                    QStringLiteral("--quiet") }
                    + variants[i]);
            QVERIFY2(sim.exitCode == 0, qPrintable(sim.err));
            flights.append(
                QJsonObject { { QStringLiteral("path"),
                                  QStringLiteral("sims/f%1/dji-air2s-airdata-rf.skytrace.json").arg(i + 1) },
                    { QStringLiteral("name"), QStringLiteral("f%1").arg(i + 1) } });
        }
        const QJsonObject campaign { { QStringLiteral("skytrace_campaign"), 1 },
            { QStringLiteral("name"), QStringLiteral("air2s") }, { QStringLiteral("flights"), flights },
            { QStringLiteral("settings"),
                QJsonObject {
                    { QStringLiteral("cleaning"), QJsonObject { { QStringLiteral("max_error_m"), 50 } } } } },
            { QStringLiteral("overrides"),
                QJsonObject { { QStringLiteral("f3"),
                    QJsonObject { { QStringLiteral("cleaning"),
                        QJsonObject { { QStringLiteral("max_error_m"), 40 } } } } } } } };
        m_campaign = path(QStringLiteral("air2s.skytrace-campaign.json"));
        writeFile(m_campaign, QJsonDocument(campaign).toJson());

        // The dataset layout: <root>/<flight>/ with the Keysight CSV, the vehicle log (Eastern time)
        // and a "rerun" variant beside it; a folder that is no flight.
        m_root = path(QStringLiteral("aadm"));
        QDir().mkpath(m_root + QStringLiteral("/Opt1"));
        QDir().mkpath(m_root + QStringLiteral("/docs"));
        for (const char *name : { "AADM_air2s.csv", "air2s_vehicleOut.txt" })
            QVERIFY(QFile::copy(kAerpaw + QLatin1Char('/') + QLatin1String(name),
                m_root + QStringLiteral("/Opt1/") + QLatin1String(name)));
        QVERIFY(QFile::copy(kAerpaw + QStringLiteral("/AADM_air2s.csv"),
            m_root + QStringLiteral("/Opt1/AADM_air2s_rerun.csv")));
        writeFile(m_root + QStringLiteral("/Opt1/radar_data_1.json"), "{}");
        writeFile(m_root + QStringLiteral("/docs/README.txt"), "not a flight\n");
    }

    // Each row is the flight's own report (the numbers of its report.json, which are those of a
    // single headless run of it); the shared settings and the override reach the flights.
    void rowsAreTheFlightsOwnReports()
    {
        const QString out = path(QStringLiteral("out1"));
        const Run r = campaign(m_campaign, out);
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        for (int i = 1; i <= 3; ++i)
            QVERIFY2(r.err.contains(QStringLiteral("/3] f%1: K = ").arg(i)), qPrintable(r.err));
        const QJsonObject c = readJson(out + QStringLiteral("/campaign.json"));
        const QJsonArray flights = c.value(QStringLiteral("flights")).toArray();
        QCOMPARE(flights.size(), 3);
        for (int i = 0; i < 3; ++i) {
            const QJsonObject row = flights[i].toObject();
            const QString name = QStringLiteral("f%1").arg(i + 1);
            QCOMPARE(row.value(QStringLiteral("flight")).toString(), name);
            QCOMPARE(row.value(QStringLiteral("status")).toString(), QStringLiteral("ok"));
            const QJsonObject report
                = readJson(out + QLatin1Char('/') + name + QStringLiteral("/report.json"));
            QVERIFY(!report.isEmpty());
            const QJsonObject overall = report.value(QStringLiteral("overall")).toObject();
            QCOMPARE(row.value(QStringLiteral("k")).toInt(),
                report.value(QStringLiteral("counts")).toObject().value(QStringLiteral("paired")).toInt(-1));
            for (const char *run : { "raw", "clean" }) {
                const QJsonObject compared = overall.value(QStringLiteral("compared"))
                                                 .toObject()
                                                 .value(QLatin1String(run))
                                                 .toObject();
                const QJsonObject mine = row.value(QLatin1String(run)).toObject();
                QCOMPARE(
                    mine.value(QStringLiteral("n")).toInt(), compared.value(QStringLiteral("n")).toInt());
                QVERIFY(mine.value(QStringLiteral("n")).toInt() > 500);
                for (const char *side : { "rf", "ekf" })
                    for (const char *stat : { "mean", "p90", "max" })
                        QCOMPARE(
                            mine.value(QLatin1String(side)).toObject().value(QLatin1String(stat)).toDouble(),
                            compared.value(QLatin1String(side))
                                .toObject()
                                .value(QLatin1String(stat))
                                .toDouble());
                const double rf = compared.value(QStringLiteral("rf"))
                                      .toObject()
                                      .value(QStringLiteral("mean"))
                                      .toDouble();
                const double ekf = compared.value(QStringLiteral("ekf"))
                                       .toObject()
                                       .value(QStringLiteral("mean"))
                                       .toDouble();
                QCOMPARE(mine.value(QStringLiteral("improvement_pct")).toDouble(), 100.0 * (rf - ekf) / rf);
            }
            const double maxError = report.value(QStringLiteral("cleaning"))
                                        .toObject()
                                        .value(QStringLiteral("max_error_m"))
                                        .toDouble();
            QCOMPARE(maxError, i == 2 ? 40.0 : 50.0);
        }
        // The same flight run alone, with the campaign's setting written into its project: the same numbers.
        const QString project = path(QStringLiteral("sims/f1/dji-air2s-airdata-rf.skytrace.json"));
        QJsonObject p = readJson(project);
        p.insert(QStringLiteral("cleaning"), QJsonObject { { QStringLiteral("max_error_m"), 50 } });
        const QString alone = path(QStringLiteral("sims/f1/alone.skytrace.json"));
        writeFile(alone, QJsonDocument(p).toJson());
        const Run single = runSkytrace(
            { QStringLiteral("--headless"), QStringLiteral("--project"), alone, QStringLiteral("--out"),
                path(QStringLiteral("alone")), QStringLiteral("--formats"), QStringLiteral("none") });
        QVERIFY2(single.exitCode == 0, qPrintable(single.err));
        QCOMPARE(readJson(path(QStringLiteral("alone/report.json"))).value(QStringLiteral("overall")),
            readJson(out + QStringLiteral("/f1/report.json")).value(QStringLiteral("overall")));
        // The CSV row: the flight's name first, numbers to the millimetre.
        const QStringList csv = QString::fromUtf8(readFileBytes(out + QStringLiteral("/campaign.csv")))
                                    .split(QLatin1Char('\n'));
        QVERIFY(csv[0].startsWith(
            QLatin1String("flight,k,n_raw,rf_raw_mean_m,rf_raw_p90_m,rf_raw_max_m,ekf_raw_mean_m,")));
        QVERIFY(csv[0].contains(QLatin1String(",rf_clean_mean_m,"))
            && csv[0].contains(QLatin1String(",ekf_clean_mean_m,")));
        QVERIFY(csv[0].endsWith(QLatin1String(",improvement_clean_pct,note")));
        const QJsonObject f1Clean = flights[0].toObject().value(QStringLiteral("clean")).toObject();
        const QStringList header = csv[0].split(QLatin1Char(','));
        const QStringList row1 = csv[1].split(QLatin1Char(','));
        QCOMPARE(row1[0], QStringLiteral("f1"));
        QCOMPARE(row1[header.indexOf(QStringLiteral("ekf_clean_mean_m"))],
            QString::number(
                f1Clean.value(QStringLiteral("ekf")).toObject().value(QStringLiteral("mean")).toDouble(), 'f',
                3));
        QVERIFY(csv[4].startsWith(QLatin1String("(pooled),")));
        QVERIFY(csv[5].startsWith(QLatin1String("(mean),")));
        QVERIFY(csv[6].startsWith(QLatin1String("(mean_ci95_low),")));
        QVERIFY(csv[7].startsWith(QLatin1String("(mean_ci95_high),")));
    }

    // The pooled rows are every flight's points pooled: recomputed from the points.csv files.
    void pooledRowsAreThePointsOfAllFlights()
    {
        const QString out = path(QStringLiteral("out1"));
        if (!QFileInfo::exists(out + QStringLiteral("/campaign.json")))
            QVERIFY(campaign(m_campaign, out).exitCode == 0);
        std::vector<double> rfRaw, ekfRaw, rfClean, ekfClean;
        int k = 0;
        for (int i = 1; i <= 3; ++i) {
            const auto points = readPoints(out + QStringLiteral("/f%1/points.csv").arg(i));
            const std::vector<double> &rf = points[QStringLiteral("rf_err_m")];
            const std::vector<double> &raw = points[QStringLiteral("ekf_raw_err_m")];
            const std::vector<double> &clean = points[QStringLiteral("ekf_clean_err_m")];
            QVERIFY(!rf.empty() && rf.size() == raw.size() && rf.size() == clean.size());
            k += int(rf.size());
            for (std::size_t j = 0; j < rf.size(); ++j) {
                if (std::isfinite(raw[j])) {
                    rfRaw.push_back(rf[j]);
                    ekfRaw.push_back(raw[j]);
                }
                if (std::isfinite(clean[j])) {
                    rfClean.push_back(rf[j]);
                    ekfClean.push_back(clean[j]);
                }
            }
        }
        const QJsonObject pooled
            = readJson(out + QStringLiteral("/campaign.json")).value(QStringLiteral("pooled")).toObject();
        QCOMPARE(pooled.value(QStringLiteral("k")).toInt(), k);
        const auto check = [&](const char *run, const char *side, const std::vector<double> &errors) {
            const ErrorStatistics s = computeErrorStatistics(errors);
            const QJsonObject o = pooled.value(QLatin1String(run)).toObject();
            QCOMPARE(o.value(QStringLiteral("n")).toInt(), s.n);
            const QJsonObject stats = o.value(QLatin1String(side)).toObject();
            // points.csv has millimetres: the statistics of the rounded errors are within 0.5 mm.
            QVERIFY(std::abs(stats.value(QStringLiteral("mean")).toDouble() - s.mean) < 5e-4);
            QVERIFY(std::abs(stats.value(QStringLiteral("p90")).toDouble() - s.p90) < 5e-4);
            QVERIFY(std::abs(stats.value(QStringLiteral("max")).toDouble() - s.max) < 5e-4);
        };
        check("raw", "rf", rfRaw);
        check("raw", "ekf", ekfRaw);
        check("clean", "rf", rfClean);
        check("clean", "ekf", ekfClean);
        // The across-flight mean is the mean of the rows, inside its interval.
        const QJsonObject c = readJson(out + QStringLiteral("/campaign.json"));
        double sum = 0;
        for (const QJsonValue &f : c.value(QStringLiteral("flights")).toArray())
            sum += f.toObject()
                       .value(QStringLiteral("clean"))
                       .toObject()
                       .value(QStringLiteral("ekf"))
                       .toObject()
                       .value(QStringLiteral("mean"))
                       .toDouble();
        const QJsonObject across = c.value(QStringLiteral("across_flights"))
                                       .toObject()
                                       .value(QStringLiteral("ekf_clean_mean_m"))
                                       .toObject();
        QCOMPARE(across.value(QStringLiteral("n")).toInt(), 3);
        QVERIFY(std::abs(across.value(QStringLiteral("mean")).toDouble() - sum / 3) < 1e-12);
        const QJsonArray ci = across.value(QStringLiteral("ci95")).toArray();
        QVERIFY(ci[0].toDouble() <= sum / 3 && sum / 3 <= ci[1].toDouble());
        QVERIFY(ci[0].toDouble() < ci[1].toDouble());
    }

    // Flights in parallel write the very same files (and the same flight outputs) as one at a time.
    void jobsTwoWritesTheBytesOfJobsOne()
    {
        const QString one = path(QStringLiteral("jobs1")), two = path(QStringLiteral("jobs2"));
        const Run a = campaign(m_campaign, one, 1);
        const Run b = campaign(m_campaign, two, 2);
        QVERIFY2(a.exitCode == 0, qPrintable(a.err));
        QVERIFY2(b.exitCode == 0, qPrintable(b.err));
        for (const char *name : kCampaignFiles) {
            const QByteArray x = readFileBytes(one + QLatin1Char('/') + QLatin1String(name));
            QVERIFY2(!x.isEmpty(), name);
            QVERIFY2(x == readFileBytes(two + QLatin1Char('/') + QLatin1String(name)), name);
        }
        for (const char *name : { "f1/report.json", "f2/points.csv", "f3/segments.csv" })
            QVERIFY2(readFileBytes(one + QLatin1Char('/') + QLatin1String(name))
                    == readFileBytes(two + QLatin1Char('/') + QLatin1String(name)),
                name);
        // A second run into the same folder replaces its own files and nothing else.
        writeFile(two + QStringLiteral("/mine.txt"), "keep\n");
        QVERIFY(campaign(m_campaign, two, 2).exitCode == 0);
        QCOMPARE(readFileBytes(two + QStringLiteral("/mine.txt")), QByteArray("keep\n"));
        QVERIFY(readFileBytes(one + QStringLiteral("/campaign.json"))
            == readFileBytes(two + QStringLiteral("/campaign.json")));
    }

    // A folder in the dataset layout needs no campaign file: the vehicle log (Eastern time) is the
    // truth, the Keysight CSV the estimates (the original, not the rerun), no sensors, segments from
    // the truth. The 1 Hz fixture log needs a wider pairing gap: a campaign file sets it.
    void datasetLayoutWithoutSensors()
    {
        // Without the setting the flight fails alone, as a row with its reason (exit 4).
        const QString bare = path(QStringLiteral("bare"));
        const Run r = campaign(m_root, bare);
        QCOMPARE(r.exitCode, 4);
        QVERIFY2(r.err.contains(QLatin1String("[1/1] Opt1: failed: ")), qPrintable(r.err));
        QVERIFY2(r.err.contains(QLatin1String("sub-folder(s) without a vehicle log"))
                && r.err.contains(QLatin1String("docs")),
            qPrintable(r.err));
        const QStringList rows = QString::fromUtf8(readFileBytes(bare + QStringLiteral("/campaign.csv")))
                                     .split(QLatin1Char('\n'));
        QVERIFY2(rows[1].startsWith(QLatin1String("Opt1,,"))
                && rows[1].contains(QLatin1String("no estimate could be paired")),
            qPrintable(rows[1]));

        const QString file = path(QStringLiteral("aadm.skytrace-campaign.json"));
        writeFile(file, R"({"skytrace_campaign": 1, "flights": ["aadm"],
                            "settings": {"alignment": {"max_gap_s": 1.5}}})");
        const QString out = path(QStringLiteral("aadm-out"));
        const Run ok = campaign(file, out);
        QVERIFY2(ok.exitCode == 0, qPrintable(ok.err));
        QVERIFY2(ok.err.contains(QLatin1String("using AADM_air2s.csv")), qPrintable(ok.err));
        const QJsonObject report = readJson(out + QStringLiteral("/Opt1/report.json"));
        QVERIFY(
            report.value(QStringLiteral("counts")).toObject().value(QStringLiteral("paired")).toInt() > 500);
        QCOMPARE(report.value(QStringLiteral("inputs"))
                     .toObject()
                     .value(QStringLiteral("estimates"))
                     .toObject()
                     .value(QStringLiteral("path"))
                     .toString(),
            m_root + QStringLiteral("/Opt1/AADM_air2s.csv"));
        QVERIFY(!report.value(QStringLiteral("segments")).toArray().isEmpty()); // automatic
        QVERIFY(QFileInfo::exists(out + QStringLiteral("/Opt1/points.csv")));

        // What needs sensors says so, for that flight.
        writeFile(file, R"({"skytrace_campaign": 1, "flights": ["aadm"],
                            "settings": {"alignment": {"max_gap_s": 1.5}},
                            "overrides": {"Opt1": {"cleaning": {"max_predicted_sigma_m": 30}}}})");
        const Run sensors = campaign(file, path(QStringLiteral("aadm-sensors")));
        QCOMPARE(sensors.exitCode, 4);
        QVERIFY2(sensors.err.contains(QLatin1String("needs sensor positions")), qPrintable(sensors.err));
    }

    // Bad input: one line naming the file, exit 2; a flight whose truth does not read is a row with
    // its reason while the others are analysed (exit 4).
    void badInput()
    {
        QDir().mkpath(path(QStringLiteral("empty/nothing")));
        Run r = campaign(path(QStringLiteral("empty")), path(QStringLiteral("o-empty")));
        QCOMPARE(r.exitCode, 2);
        checkOneLine(r, path(QStringLiteral("empty")), QStringLiteral("no flights"));
        QVERIFY(!QFileInfo::exists(path(QStringLiteral("o-empty"))));

        const QString unknown = path(QStringLiteral("unknown.skytrace-campaign.json"));
        writeFile(unknown, R"({"skytrace_campaign": 1, "flights": ["aadm"], "setings": {}})");
        r = campaign(unknown, path(QStringLiteral("o-unknown")));
        QCOMPARE(r.exitCode, 2);
        checkOneLine(r, unknown, QStringLiteral("unknown key \"setings\""));

        const QString twice = path(QStringLiteral("twice.skytrace-campaign.json"));
        writeFile(twice, R"({"skytrace_campaign": 1, "flights": ["aadm/Opt1", "aadm/Opt1"]})");
        r = campaign(twice, path(QStringLiteral("o-twice")));
        QCOMPARE(r.exitCode, 2);
        checkOneLine(r, twice, QStringLiteral("two flights are named \"Opt1\""));

        // Two good flights and one whose vehicle log is not one.
        const QString broken = path(QStringLiteral("broken"));
        QDir().mkpath(broken);
        writeFile(broken + QStringLiteral("/x_vehicleOut.txt"), "this is not a vehicle log\nnor this\n");
        const QString mixed = path(QStringLiteral("mixed.skytrace-campaign.json"));
        writeFile(mixed, R"({"skytrace_campaign": 1, "flights": [
            {"path": "sims/f1/dji-air2s-airdata-rf.skytrace.json", "name": "f1"}, "broken",
            {"path": "sims/f2/dji-air2s-airdata-rf.skytrace.json", "name": "f2"}]})");
        const QString out = path(QStringLiteral("o-mixed"));
        r = campaign(mixed, out, 2);
        QCOMPARE(r.exitCode, 4);
        const QStringList lines = r.err.split(QLatin1Char('\n'));
        const auto failed = std::find_if(lines.begin(), lines.end(),
            [](const QString &l) { return l.contains(QLatin1String("] broken: failed: ")); });
        QVERIFY2(failed != lines.end(), qPrintable(r.err));
        QVERIFY2(failed->contains(broken + QStringLiteral("/x_vehicleOut.txt")), qPrintable(*failed));
        const QJsonArray flights
            = readJson(out + QStringLiteral("/campaign.json")).value(QStringLiteral("flights")).toArray();
        QCOMPARE(flights.size(), 3);
        QCOMPARE(flights[0].toObject().value(QStringLiteral("status")).toString(), QStringLiteral("ok"));
        QCOMPARE(flights[1].toObject().value(QStringLiteral("status")).toString(), QStringLiteral("failed"));
        QVERIFY(!flights[1].toObject().value(QStringLiteral("error")).toString().contains(QLatin1Char('\n')));
        QCOMPARE(flights[2].toObject().value(QStringLiteral("status")).toString(), QStringLiteral("ok"));
        QVERIFY(QFileInfo::exists(out + QStringLiteral("/f2/report.json")));
        QVERIFY(!QFileInfo::exists(out + QStringLiteral("/broken")));
        QCOMPARE(readJson(out + QStringLiteral("/campaign.json"))
                     .value(QStringLiteral("pooled"))
                     .toObject()
                     .value(QStringLiteral("k"))
                     .toInt(),
            flights[0].toObject().value(QStringLiteral("k")).toInt()
                + flights[2].toObject().value(QStringLiteral("k")).toInt());

        // Usage.
        QCOMPARE(
            runSkytrace({ QStringLiteral("--headless"), QStringLiteral("--campaign"), mixed,
                            QStringLiteral("--out"), out, QStringLiteral("--jobs"), QStringLiteral("0") })
                .exitCode,
            1);
        QCOMPARE(runSkytrace({ QStringLiteral("--headless"), QStringLiteral("--campaign"), mixed,
                                 QStringLiteral("--demo"), QStringLiteral("--out"), out })
                     .exitCode,
            1);
    }

    // Leave-one-flight-out: no flight's own data enters its fit. A campaign of f1, f2, f3 and one
    // whose f3 has drastically other estimates (another seed, half of them glitches, 4× the timing
    // noise): f3's held-out q and r do not move (they are f1's and f2's), its in-sample ones do, and
    // so do f1's held-out ones (f3 is in their training). The held-out values are what the flight's
    // own run used (its report.json), its row is that report, the in-sample columns sit beside.
    void leaveOneFlightOutKeepsTheFlightOut()
    {
        // Automatic segments (several models) instead of the simulations' one segment.
        const auto autoProject = [this](const QString &sim) {
            QJsonObject p = readJson(path(sim + QStringLiteral("/dji-air2s-airdata-rf.skytrace.json")));
            p.insert(QStringLiteral("segments"), QJsonArray {});
            writeFile(path(sim + QStringLiteral("/auto.skytrace.json")), QJsonDocument(p).toJson());
            return sim + QStringLiteral("/auto.skytrace.json");
        };
        const Run sim = runProgram(kSim,
            { QStringLiteral("--truth"), kFlight, QStringLiteral("--out"), path(QStringLiteral("sims/f3x")),
                QStringLiteral("--quiet"), QStringLiteral("--seed"), QStringLiteral("4"),
                QStringLiteral("--glitch-rate"), QStringLiteral("0.5"), QStringLiteral("--timing-sigma-ns"),
                QStringLiteral("60") });
        QVERIFY2(sim.exitCode == 0, qPrintable(sim.err));
        const auto write = [&](const QString &file, const QString &third) {
            QJsonArray flights;
            for (const QString &f : { QStringLiteral("sims/f1"), QStringLiteral("sims/f2"), third })
                flights.append(QJsonObject { { QStringLiteral("path"), autoProject(f) },
                    { QStringLiteral("name"), QStringLiteral("f%1").arg(flights.size() + 1) } });
            const QJsonObject campaign { { QStringLiteral("skytrace_campaign"), 1 },
                { QStringLiteral("flights"), flights },
                { QStringLiteral("settings"),
                    QJsonObject { { QStringLiteral("segmentation"),
                                      QJsonObject { { QStringLiteral("mode"), QStringLiteral("auto") } } },
                        { QStringLiteral("cleaning"), QJsonObject { { QStringLiteral("max_error_m"), 50 } } },
                        { QStringLiteral("tuning"),
                            QJsonObject {
                                { QStringLiteral("protocol"), QStringLiteral("leave_one_flight_out") },
                                { QStringLiteral("objective"), QStringLiteral("likelihood") },
                                { QStringLiteral("r"), true } } } } } };
            writeFile(path(file), QJsonDocument(campaign).toJson());
            return path(file);
        };
        const QString outA = path(QStringLiteral("lofo-a")), outB = path(QStringLiteral("lofo-b"));
        const Run a = campaign(
            write(QStringLiteral("lofo-a.skytrace-campaign.json"), QStringLiteral("sims/f3")), outA, 2);
        QVERIFY2(a.exitCode == 0, qPrintable(a.err));
        const Run b = campaign(
            write(QStringLiteral("lofo-b.skytrace-campaign.json"), QStringLiteral("sims/f3x")), outB, 2);
        QVERIFY2(b.exitCode == 0, qPrintable(b.err));
        const QJsonObject ca = readJson(outA + QStringLiteral("/campaign.json"));
        const QJsonObject cb = readJson(outB + QStringLiteral("/campaign.json"));
        QCOMPARE(ca.value(QStringLiteral("tuning")).toObject().value(QStringLiteral("protocol")).toString(),
            QStringLiteral("leave_one_flight_out"));
        const auto flight = [](const QJsonObject &c, int i) {
            return c.value(QStringLiteral("flights")).toArray()[i].toObject();
        };
        const auto fits = [&](const QJsonObject &c, int i, const char *which) {
            return flight(c, i)
                .value(QStringLiteral("tuning"))
                .toObject()
                .value(QLatin1String(which))
                .toArray();
        };
        // Two models fitted, each on the two other flights, with r.
        const QJsonArray heldA = fits(ca, 2, "held_out");
        QVERIFY(heldA.size() >= 2);
        for (const QJsonValue &v : heldA) {
            const QJsonObject fit = v.toObject();
            QVERIFY2(fit.value(QStringLiteral("fitted")).toBool(), QJsonDocument(fit).toJson().constData());
            QCOMPARE(fit.value(QStringLiteral("flights")).toInt(), 2);
            QVERIFY(fit.value(QStringLiteral("r")).isObject());
        }
        // f3 held out: not one bit moves. f3 in-sample and f1 held out: they do.
        QCOMPARE(fits(cb, 2, "held_out"), heldA);
        const auto qx = [](const QJsonArray &a) {
            return a[0]
                .toObject()
                .value(QStringLiteral("q"))
                .toObject()
                .value(QStringLiteral("x"))
                .toDouble();
        };
        const auto rx = [](const QJsonArray &a) {
            return a[0]
                .toObject()
                .value(QStringLiteral("r"))
                .toObject()
                .value(QStringLiteral("x"))
                .toDouble();
        };
        QVERIFY(fits(ca, 2, "in_sample") != fits(cb, 2, "in_sample"));
        QVERIFY(qx(fits(ca, 2, "in_sample")) != qx(fits(cb, 2, "in_sample")));
        QVERIFY(rx(fits(ca, 2, "in_sample")) != rx(fits(cb, 2, "in_sample")));
        QVERIFY(qx(fits(ca, 0, "held_out")) != qx(fits(cb, 0, "held_out")));
        QVERIFY(rx(fits(ca, 0, "held_out")) != rx(fits(cb, 0, "held_out")));
        // An in-sample fit sees its own flight only: f1's does not move.
        QCOMPARE(fits(cb, 0, "in_sample"), fits(ca, 0, "in_sample"));

        // The held-out run used those values: f3's report.json segments carry them.
        const QJsonObject report = readJson(outA + QStringLiteral("/f3/report.json"));
        int checked = 0;
        for (const QJsonValue &v : report.value(QStringLiteral("segments")).toArray()) {
            const QJsonObject seg = v.toObject();
            for (const QJsonValue &f : heldA) {
                if (f.toObject().value(QStringLiteral("model")) != seg.value(QStringLiteral("model")))
                    continue;
                for (const char *key : { "q", "r" })
                    for (const char *axis : { "x", "y" })
                        QCOMPARE(
                            seg.value(QLatin1String(key)).toObject().value(QLatin1String(axis)).toDouble(),
                            f.toObject()
                                .value(QLatin1String(key))
                                .toObject()
                                .value(QLatin1String(axis))
                                .toDouble());
                ++checked;
            }
        }
        QVERIFY(checked >= 4);
        // Its row is its report; the in-sample numbers are over the same points.
        const QJsonObject row = flight(ca, 2);
        const QJsonObject compared
            = report.value(QStringLiteral("overall")).toObject().value(QStringLiteral("compared")).toObject();
        for (const char *stat : { "mean", "p90", "max" })
            QCOMPARE(row.value(QStringLiteral("clean"))
                         .toObject()
                         .value(QStringLiteral("ekf"))
                         .toObject()
                         .value(QLatin1String(stat))
                         .toDouble(),
                compared.value(QStringLiteral("clean"))
                    .toObject()
                    .value(QStringLiteral("ekf"))
                    .toObject()
                    .value(QLatin1String(stat))
                    .toDouble());
        const QJsonObject inSample = row.value(QStringLiteral("in_sample")).toObject();
        QCOMPARE(inSample.value(QStringLiteral("clean")).toObject().value(QStringLiteral("n")),
            row.value(QStringLiteral("clean")).toObject().value(QStringLiteral("n")));
        QCOMPARE(inSample.value(QStringLiteral("clean")).toObject().value(QStringLiteral("rf")),
            row.value(QStringLiteral("clean")).toObject().value(QStringLiteral("rf")));
        // The tables: the in-sample columns after the held-out ones.
        const QStringList csv = QString::fromUtf8(readFileBytes(outA + QStringLiteral("/campaign.csv")))
                                    .split(QLatin1Char('\n'));
        QVERIFY2(csv[0].endsWith(
                     QLatin1String(",improvement_clean_pct,ekf_insample_raw_mean_m,ekf_insample_raw_p90_m,"
                                   "ekf_insample_raw_max_m,improvement_insample_raw_pct,"
                                   "ekf_insample_clean_mean_m,ekf_insample_clean_p90_m,"
                                   "ekf_insample_clean_max_m,improvement_insample_clean_pct,note")),
            qPrintable(csv[0]));
        const QStringList header = csv[0].split(QLatin1Char(','));
        QCOMPARE(csv[3].split(QLatin1Char(','))[header.indexOf(QStringLiteral("ekf_insample_clean_mean_m"))],
            QString::number(inSample.value(QStringLiteral("clean"))
                                .toObject()
                                .value(QStringLiteral("ekf"))
                                .toObject()
                                .value(QStringLiteral("mean"))
                                .toDouble(),
                'f', 3));
        QVERIFY(
            readFileBytes(outA + QStringLiteral("/campaign.md")).contains("EKF in-sample clean mean (m)"));
        qInfo("%s", readFileBytes(outA + QStringLiteral("/campaign.md")).constData());

        // Bad input: one flight, the protocol per flight, a protocol that is none.
        const QString one = path(QStringLiteral("lofo-one.skytrace-campaign.json"));
        writeFile(one,
            R"({"skytrace_campaign": 1, "flights": [{"path": "sims/f1/auto.skytrace.json", "name": "f1"}],
                           "settings": {"tuning": {"protocol": "leave_one_flight_out"}}})");
        Run r = campaign(one, path(QStringLiteral("o-lofo")));
        QCOMPARE(r.exitCode, 2);
        checkOneLine(r, one, QStringLiteral("at least two flights"));
        const QString over = path(QStringLiteral("lofo-over.skytrace-campaign.json"));
        writeFile(over,
            R"({"skytrace_campaign": 1, "flights": [{"path": "sims/f1/auto.skytrace.json", "name": "f1"},
                           {"path": "sims/f2/auto.skytrace.json", "name": "f2"}],
                           "settings": {"tuning": {"protocol": "leave_one_flight_out"}},
                           "overrides": {"f2": {"tuning": {"r": true}}}})");
        r = campaign(over, path(QStringLiteral("o-lofo")));
        QCOMPARE(r.exitCode, 2);
        checkOneLine(r, over, QStringLiteral("\"overrides.f2.tuning\": leave_one_flight_out fits one q"));
        writeFile(over, R"({"skytrace_campaign": 1, "flights": ["aadm"],
                           "settings": {"tuning": {"protocol": "k_fold"}}})");
        r = campaign(over, path(QStringLiteral("o-lofo")));
        QCOMPARE(r.exitCode, 2);
        checkOneLine(
            r, over, QStringLiteral("must be \"in_sample\" or \"leave_one_flight_out\", got \"k_fold\""));
        QVERIFY(!QFileInfo::exists(path(QStringLiteral("o-lofo"))));
    }

    // --shard i/N analyses every N-th flight; --merge-campaign of all the shards writes the very
    // bytes of one run of the whole campaign (in any order of the folders). Bad shards are one line
    // naming the file.
    void shardsMergeIntoTheTablesOfOneRun()
    {
        const QString one = path(QStringLiteral("jobs1"));
        if (!QFileInfo::exists(one + QStringLiteral("/campaign.json")))
            QVERIFY(campaign(m_campaign, one, 1).exitCode == 0);
        const QString s1 = path(QStringLiteral("shard1")), s2 = path(QStringLiteral("shard2"));
        const Run a = campaign(m_campaign, s1, 2, { QStringLiteral("--shard"), QStringLiteral("1/2") });
        QVERIFY2(a.exitCode == 0, qPrintable(a.err));
        const Run b = campaign(m_campaign, s2, 1, { QStringLiteral("--shard"), QStringLiteral("2/2") });
        QVERIFY2(b.exitCode == 0, qPrintable(b.err));
        // Shard 1/2: f1 and f3; 2/2: f2. No tables in a shard's folder.
        QVERIFY(QFileInfo::exists(s1 + QStringLiteral("/f1/report.json")));
        QVERIFY(QFileInfo::exists(s1 + QStringLiteral("/f3/report.json")));
        QVERIFY(!QFileInfo::exists(s1 + QStringLiteral("/f2")));
        QVERIFY(QFileInfo::exists(s2 + QStringLiteral("/f2/report.json")));
        QVERIFY(!QFileInfo::exists(s2 + QStringLiteral("/f1")));
        QVERIFY(!QFileInfo::exists(s1 + QStringLiteral("/campaign.csv")));
        QCOMPARE(readFileBytes(s1 + QStringLiteral("/f3/report.json")),
            readFileBytes(one + QStringLiteral("/f3/report.json")));
        const auto merge = [](const QStringList &args) {
            return runSkytrace(QStringList { QStringLiteral("--merge-campaign") } + args);
        };
        for (const QStringList &order : { QStringList { s1, s2 }, QStringList { s2, s1 } }) {
            const QString merged = path(QStringLiteral("merged-%1").arg(order.front() == s1 ? 12 : 21));
            const Run m = merge(order + QStringList { QStringLiteral("--out"), merged });
            QVERIFY2(m.exitCode == 0, qPrintable(m.err));
            for (const char *name : kCampaignFiles) {
                const QByteArray x = readFileBytes(one + QLatin1Char('/') + QLatin1String(name));
                QVERIFY2(!x.isEmpty(), name);
                QVERIFY2(x == readFileBytes(merged + QLatin1Char('/') + QLatin1String(name)), name);
            }
        }
        const QString out = path(QStringLiteral("o-merge"));
        // A shard missing, one twice, a folder without a shard file.
        Run r = merge({ s1, QStringLiteral("--out"), out });
        QCOMPARE(r.exitCode, 2);
        checkOneLine(r, s1 + QStringLiteral("/campaign-shard.json"),
            QStringLiteral("shard 2/2 of campaign \"air2s\" is missing"));
        r = merge({ s1, s1, s2, QStringLiteral("--out"), out });
        QCOMPARE(r.exitCode, 2);
        checkOneLine(r, s1 + QStringLiteral("/campaign-shard.json"), QStringLiteral("shard 1/2 twice"));
        r = merge({ s1, one, QStringLiteral("--out"), out });
        QCOMPARE(r.exitCode, 2);
        checkOneLine(
            r, one + QStringLiteral("/campaign-shard.json"), QStringLiteral("no campaign-shard.json"));
        // A shard of another campaign (other settings: another file), of another cut.
        QJsonObject other = readJson(m_campaign);
        other.insert(QStringLiteral("settings"), QJsonObject {});
        const QString otherFile = path(QStringLiteral("other.skytrace-campaign.json"));
        writeFile(otherFile, QJsonDocument(other).toJson());
        const QString o2 = path(QStringLiteral("other-shard2"));
        QVERIFY(
            campaign(otherFile, o2, 2, { QStringLiteral("--shard"), QStringLiteral("2/2") }).exitCode == 0);
        r = merge({ s1, o2, QStringLiteral("--out"), out });
        QCOMPARE(r.exitCode, 2);
        checkOneLine(
            r, o2 + QStringLiteral("/campaign-shard.json"), QStringLiteral("a shard of another campaign"));
        const QString t3 = path(QStringLiteral("third-shard3"));
        QVERIFY(
            campaign(m_campaign, t3, 2, { QStringLiteral("--shard"), QStringLiteral("3/3") }).exitCode == 0);
        r = merge({ s1, t3, QStringLiteral("--out"), out });
        QCOMPARE(r.exitCode, 2);
        checkOneLine(r, t3 + QStringLiteral("/campaign-shard.json"),
            QStringLiteral("shard 3/3 of a campaign cut into 3"));
        // A shard file that lost a flight, or holds another's.
        QJsonObject shard = readJson(s1 + QStringLiteral("/campaign-shard.json"));
        QJsonArray summaries = shard.value(QStringLiteral("summaries")).toArray();
        summaries.removeLast();
        shard.insert(QStringLiteral("summaries"), summaries);
        const QString cut = path(QStringLiteral("cut-shard"));
        QDir().mkpath(cut);
        writeFile(cut + QStringLiteral("/campaign-shard.json"), QJsonDocument(shard).toJson());
        r = merge({ cut, s2, QStringLiteral("--out"), out });
        QCOMPARE(r.exitCode, 2);
        checkOneLine(
            r, cut + QStringLiteral("/campaign-shard.json"), QStringLiteral("shard 1/2 lacks flight \"f3\""));
        summaries.append(readJson(s2 + QStringLiteral("/campaign-shard.json"))
                             .value(QStringLiteral("summaries"))
                             .toArray()
                             .first());
        shard.insert(QStringLiteral("summaries"), summaries);
        writeFile(cut + QStringLiteral("/campaign-shard.json"), QJsonDocument(shard).toJson());
        r = merge({ cut, s2, QStringLiteral("--out"), out });
        QCOMPARE(r.exitCode, 2);
        checkOneLine(r, cut + QStringLiteral("/campaign-shard.json"),
            QStringLiteral("shard 1/2 holds flight \"f2\" where flight \"f3\" should be"));
        writeFile(cut + QStringLiteral("/campaign-shard.json"), "{\"skytrace_campaign_shard\": 1, ");
        r = merge({ cut, s2, QStringLiteral("--out"), out });
        QCOMPARE(r.exitCode, 2);
        checkOneLine(
            r, cut + QStringLiteral("/campaign-shard.json"), QStringLiteral("not a campaign shard file"));
        QVERIFY(!QFileInfo::exists(out));
        // Usage: a bad i/N; --shard without --campaign; merge without --out.
        for (const char *bad : { "0/2", "3/2", "1/0", "two", "1/2/3" })
            QCOMPARE(
                campaign(m_campaign, out, 1, { QStringLiteral("--shard"), QLatin1String(bad) }).exitCode, 1);
        QCOMPARE(
            runSkytrace({ QStringLiteral("--headless"), QStringLiteral("--demo"), QStringLiteral("--out"),
                            out, QStringLiteral("--shard"), QStringLiteral("1/2") })
                .exitCode,
            1);
        QCOMPARE(merge({ s1, s2 }).exitCode, 1);
        QVERIFY(!QFileInfo::exists(out));
    }

    // The bootstrap is deterministic and brackets the mean; one flight gives a point interval.
    void bootstrapInterval()
    {
        const AcrossFlights a = acrossFlights({ 1.0, 2.0, 3.0, 10.0 });
        QCOMPARE(a.n, 4);
        QCOMPARE(a.mean, 4.0);
        QVERIFY(a.low < a.mean && a.mean < a.high);
        QVERIFY(a.low >= 1.0 && a.high <= 10.0);
        const AcrossFlights b = acrossFlights({ 1.0, 2.0, 3.0, 10.0 });
        QCOMPARE(b.low, a.low);
        QCOMPARE(b.high, a.high);
        const AcrossFlights one = acrossFlights({ 5.0, std::nan("") });
        QCOMPARE(one.n, 1);
        QCOMPARE(one.low, 5.0);
        QCOMPARE(one.high, 5.0);
        QVERIFY(std::isnan(acrossFlights({}).mean));
    }
};

QTEST_GUILESS_MAIN(TestCampaign)
#include "tst_campaign.moc"
