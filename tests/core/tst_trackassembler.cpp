// TrackAssembler and RowProblem: the row policy every reader shares, driven without a file — as a
// reader that only has fixes in UTC (an autopilot log) would drive it — and the problem texts made
// in one place, against the words the readers' messages have always had.

#include "io/rowproblem.h"
#include "io/trackassembler.h"
#include "util/progress.h"

#include <QTest>

#include <cmath>

using namespace skytrace;

namespace {

// 2021-09-06T02:47:58Z in ns.
constexpr TimeNs kT0 = 1630896478LL * kNsPerSecond;

SourceRow utcRow(qint64 line, TimeNs t, double lat = 47.5, double lon = 8.5)
{
    return { .place = line, .lat = lat, .lon = lon, .alt = 400.0, .time = RowTime::fromUtc(t) };
}

std::string_view view(const char *text) { return std::string_view(text); }

} // namespace

class TestTrackAssembler : public QObject
{
    Q_OBJECT

private slots:
    void problemTexts_data()
    {
        QTest::addColumn<int>("problem");
        QTest::addColumn<bool>("feature");
        QTest::addColumn<QString>("reason");
        QTest::addColumn<QString>("text");
        const auto row = [](const char *name, RowProblem p, bool feature, const char *reason,
                             const char *text) {
            QTest::newRow(name) << int(p) << feature << QString::fromUtf8(reason) << QString::fromUtf8(text);
        };
        row("ragged", RowProblem::RaggedRow, false, "ragged row", "ragged row: 2 fields, the header has 3");
        row("missing", RowProblem::MissingValue, false, "missing value", "missing value: lat is empty");
        row("number", RowProblem::BadNumber, false, "bad number", "bad number: lat \"x\" is not a number");
        row("coordinates", RowProblem::BadCoordinates, false, "bad number",
            "bad number: coordinates \"1 x\" are not lon lat [alt]");
        row("nan", RowProblem::CoordinatesNotNumbers, true, "bad number",
            "bad number: feature 7: coordinates are not numbers");
        row("geometry", RowProblem::BadGeometry, true, "bad geometry",
            "bad geometry: feature 7: no geometry");
        row("lat", RowProblem::LatitudeOutOfRange, false, "latitude out of range",
            "latitude out of range: 91 is not in [-90, 90]");
        row("lon", RowProblem::LongitudeOutOfRange, false, "longitude out of range",
            "longitude out of range: 91 is not in [-180, 180]");
        row("time", RowProblem::BadTime, false, "bad time",
            "bad time: lat \"x\" does not parse as a time (format iso)");
        row("gap", RowProblem::TimeInDstGap, false, "local time in a daylight-saving gap",
            "local time in a daylight-saving gap: lat \"x\" does not exist in Europe/Berlin (the clocks skip "
            "it)");
        row("range", RowProblem::TimeOutOfRange, true, "time out of range",
            "time out of range: feature 7: the time is not between 1900-01-01 and 2099-12-31 UTC");
        row("sigma", RowProblem::BadUncertainty, false, "bad uncertainty",
            "bad uncertainty: the uncertainty 91 m is not a length ≥ 0");
        row("sensors", RowProblem::BadSensorCount, false, "bad sensor count",
            "bad sensor count: lat 91 is not a number of sensors");
    }
    void problemTexts()
    {
        QFETCH(int, problem);
        QFETCH(bool, feature);
        QFETCH(QString, reason);
        QFETCH(QString, text);
        const RowProblem p = RowProblem(problem);
        const RowFacts facts { .field
            = p == RowProblem::BadCoordinates ? QStringLiteral("lon lat [alt]") : QStringLiteral("lat"),
            .value = p == RowProblem::BadCoordinates ? QStringLiteral(" 1\n x ")
                : p == RowProblem::BadGeometry       ? QStringLiteral("no geometry")
                                                     : QStringLiteral("x"),
            .format = QStringLiteral("iso"),
            .zone = QStringLiteral("Europe/Berlin"),
            .number = 91,
            .count = 2,
            .expected = 3 };
        QCOMPARE(rowProblemReason(p), reason);
        QCOMPARE(rowProblemText(p, feature ? RowPlace::feature(7) : RowPlace(12), facts), text);
    }

    // A reader with fixes in UTC: out of order and with a repeated time, they come back sorted, the
    // first of equal times kept, each step said in the report.
    void utcFixesAreSortedAndFreedOfDuplicates()
    {
        ReadReport report;
        TrackAssembler assembler(QStringLiteral("log.ulg"), ReadOptions {}, &report);
        const TimeNs times[] = { kT0 + 2 * kNsPerSecond, kT0, kT0 + kNsPerSecond, kT0 + kNsPerSecond };
        for (qint64 i = 0; i < 4; ++i) {
            assembler.countRow();
            QVERIFY(assembler.add(utcRow(i + 1, times[i], 47.5 + 0.001 * double(i))));
        }
        auto track = assembler.finishTrack();
        QVERIFY(track);
        QCOMPARE(track->fixes.size(), size_t(3));
        QCOMPARE(track->fixes[0].t, kT0);
        QCOMPARE(track->fixes[1].sourceLine, qint64(3)); // the first of the two at t0 + 1 s
        QCOMPARE(track->fixes[2].t, kT0 + 2 * kNsPerSecond);
        QCOMPARE(track->fixes[0].alt, 400.0);
        QVERIFY(report.wasSorted);
        QCOMPARE(report.duplicatesDropped, qint64(1));
        QCOMPARE(report.rowsKept, qint64(3));
        QCOMPARE(report.warnings.size(), 2);
    }

    // Positions are checked in one place: NaN, then latitude, then longitude; the count per reason,
    // and the first problem named even when rows have no line (features).
    void positionsAreChecked()
    {
        ReadReport report;
        TrackAssembler assembler(QStringLiteral("f.gpkg"), ReadOptions {}, &report);
        const double bad[][2] = { { 91, 0 }, { 0, -180.5 }, { std::nan(""), 0 } };
        qint64 n = 0;
        for (const auto &p : bad) {
            assembler.countRow();
            SourceRow row = utcRow(0, kT0 + n, p[0], p[1]);
            row.place = RowPlace::feature(++n);
            QVERIFY(!assembler.add(row));
        }
        assembler.countRow();
        QVERIFY(assembler.add(utcRow(9, kT0 + 10)));
        QCOMPARE(report.skippedByReason.value(QStringLiteral("latitude out of range")), qint64(1));
        QCOMPARE(report.skippedByReason.value(QStringLiteral("longitude out of range")), qint64(1));
        QCOMPARE(report.skippedByReason.value(QStringLiteral("bad number")), qint64(1));
        QCOMPARE(report.messages.value(1),
            QStringLiteral("f.gpkg: longitude out of range: feature 2: -180.5 is not in [-180, 180]"));
        const auto track = assembler.finishTrack();
        QVERIFY(!track);
        QCOMPARE(track.error().message,
            QStringLiteral("3 of 4 rows (75.0 %) are invalid, more than the allowed 5 % (max_bad_rows); the "
                           "first: latitude out of range: feature 1: 91 is not in [-90, 90]"));
    }

    // Text times go through the configured parser: a local time in a daylight-saving gap is refused
    // as such, a time that does not parse is a bad time in the format, and times of day that pass
    // midnight are put on the next day with one note.
    void textTimes()
    {
        ReadOptions options;
        options.timezone = QStringLiteral("Europe/Berlin");
        ReadReport report;
        TrackAssembler assembler(QStringLiteral("t.csv"), options, &report);
        QVERIFY(assembler.setUpTime(QStringLiteral("time")));
        QVERIFY(assembler.resolveTimeFormat({ view("2024-03-31 01:59:00") }, QStringLiteral("time column")));
        QCOMPARE(report.timeFormat, QStringLiteral("datetime"));
        TimeNs t = 0;
        QVERIFY(assembler.time(2, RowTime::fromText(view("2024-03-31 01:59:00")), t));
        QCOMPARE(t, TimeNs(1711846740) * kNsPerSecond); // 00:59 UTC (CET, UTC+1)
        QVERIFY(!assembler.time(3, RowTime::fromText(view("2024-03-31 02:30:00")), t));
        QVERIFY(!assembler.time(4, RowTime::fromText(view("yesterday")), t));
        QCOMPARE(report.messages.value(0),
            QStringLiteral(
                "t.csv:3: local time in a daylight-saving gap: time \"2024-03-31 02:30:00\" does not "
                "exist in Europe/Berlin (the clocks skip it)"));
        QCOMPARE(report.messages.value(1),
            QStringLiteral(
                "t.csv:4: bad time: time \"yesterday\" does not parse as a time (format datetime)"));

        ReadOptions hms;
        hms.date = QDate(2021, 9, 6);
        ReadReport hmsReport;
        TrackAssembler days(QStringLiteral("h.csv"), hms, &hmsReport);
        QVERIFY(days.setUpTime(QStringLiteral("time")));
        QVERIFY(days.resolveTimeFormat({ view("23:59:59"), view("00:00:01") }, QStringLiteral("time")));
        const char *const clock[] = { "23:59:58", "23:59:59", "00:00:01" };
        for (qint64 i = 0; i < 3; ++i) {
            days.countRow();
            QVERIFY(
                days.add({ .place = i + 2, .lat = 1, .lon = 2, .time = RowTime::fromText(view(clock[i])) }));
        }
        const auto track = days.finishTrack();
        QVERIFY(track);
        QCOMPARE(track->fixes.back().t - track->fixes.front().t, 3 * kNsPerSecond);
        QCOMPARE(hmsReport.warnings.value(0),
            QStringLiteral(
                "h.csv: the times of day pass midnight at line 4; the rows from there are taken as "
                "on the next day (2021-09-07)"));
    }

    // Altitude and σ come in the source's units: metres by one factor each, a CEP as a σ; a negative
    // σ skips the row.
    void unitsAndSigma()
    {
        QCOMPARE(metresPerUnit(QStringLiteral("ft")), 0.3048);
        QCOMPARE(metresPerUnit(QStringLiteral("feet")), 0.3048);
        QCOMPARE(metresPerUnit(QStringLiteral("km")), 1000.0);
        QCOMPARE(metresPerUnit(QStringLiteral("m")), 1.0);
        // σ = CEP / √(2 ln 2)
        QVERIFY(std::abs(sigmaPerValue(QStringLiteral("cep"), {}) - 1.0 / std::sqrt(2.0 * std::log(2.0)))
            < 1e-12);
        QCOMPARE(sigmaPerValue(QStringLiteral("sigma_m"), {}), 1.0);

        ReadReport report;
        TrackAssembler assembler(QStringLiteral("e.csv"), ReadOptions {}, &report);
        assembler.setUnits(0.3048, sigmaPerValue(QStringLiteral("cep"), {}));
        SourceRow row = utcRow(2, kT0);
        row.alt = 1000.0;
        row.sigma = 11.774100225154747;
        assembler.countRow();
        QVERIFY(assembler.add(row));
        row = utcRow(3, kT0 + kNsPerSecond);
        row.sigma = -1;
        assembler.countRow();
        QVERIFY(!assembler.add(row));
        QCOMPARE(report.skippedByReason.value(QStringLiteral("bad uncertainty")), qint64(1));
        assembler.countRow();
        QVERIFY(assembler.add(utcRow(4, kT0 + 2 * kNsPerSecond)));
        const auto track = assembler.finishTrack();
        QVERIFY(!track); // 1 of 3 invalid: more than 5 %
        QCOMPARE(track.error().line, qint64(3));
    }

    void keptFixesHaveMetres()
    {
        ReadOptions options;
        options.maxBadRowFraction = 1.0;
        TrackAssembler assembler(QStringLiteral("e.csv"), options, nullptr);
        assembler.setUnits(0.3048, 1.0 / kCepPerSigma);
        SourceRow row = utcRow(2, kT0);
        row.alt = 1000.0;
        row.sigma = kCepPerSigma * 10.0;
        assembler.countRow();
        QVERIFY(assembler.add(row));
        assembler.countRow();
        QVERIFY(assembler.add(utcRow(3, kT0 + kNsPerSecond)));
        const auto track = assembler.finishTrack();
        QVERIFY(track);
        QVERIFY(std::abs(track->fixes[0].alt - 304.8) < 1e-9);
        QVERIFY(std::abs(track->fixes[0].sigma - 10.0) < 1e-12);
        QCOMPARE(track->fixes[1].alt, 400.0 * 0.3048);
    }

    // Every 4096 rows the fraction is reported and a cancel is noticed.
    void progressAndCancel()
    {
        ProgressReporter progress;
        ReadOptions options;
        options.progress = &progress;
        TrackAssembler assembler(QStringLiteral("big.gpkg"), options, nullptr);
        QVERIFY(assembler.continueReading(4096, 8192));
        QCOMPARE(progress.fraction(), 0.5);
        progress.cancel();
        QVERIFY(assembler.continueReading(4095, 8192)); // not a multiple: not even looked at
        QVERIFY(!assembler.continueReading(8192, 8192));
    }

    void noRowsIsAnError()
    {
        TrackAssembler assembler(QStringLiteral("empty.ulg"), ReadOptions {}, nullptr);
        const auto track = assembler.finishTrack();
        QVERIFY(!track);
        QCOMPARE(track.error().toString(), QStringLiteral("empty.ulg: no data rows"));
    }
};

QTEST_GUILESS_MAIN(TestTrackAssembler)
#include "tst_trackassembler.moc"
