// A real flight (DJI Air 2S, AirData export of 2021-09-06): the CSV through the AirData preset,
// the GPX through GDAL and the KML through the KML reader must describe the same flight.

#include "geo/localframe.h"
#include "io/trackreader.h"

#include <QTest>

#include <algorithm>
#include <cmath>

using namespace skytrace;

namespace {

QString flightFile(const char *name)
{
    return QStringLiteral(SKYTRACE_TEST_DATA_DIR "/flights/") + QLatin1String(name);
}

struct PairingResult
{
    size_t pairs = 0;
    double median = kNaN;
    double p99 = kNaN;
    double max = kNaN;
};

// For every fix of `a` (time shifted by offsetNs) the nearest fix of `b` within toleranceNs;
// horizontal distances in a local ENU frame at the first fix of `a`.
PairingResult pairByTime(const Track &a, const Track &b, TimeNs offsetNs, TimeNs toleranceNs)
{
    PairingResult out;
    auto frame = LocalFrame::create(FrameSpec {}, a.fixes.front().lat, a.fixes.front().lon);
    if (!frame)
        qFatal("%s", qPrintable(frame.error().toString()));
    std::vector<double> distances;
    for (const GeoFix &fa : a.fixes) {
        const TimeNs t = fa.t + offsetNs;
        const auto it = std::lower_bound(
            b.fixes.begin(), b.fixes.end(), t, [](const GeoFix &f, TimeNs value) { return f.t < value; });
        const GeoFix *best = nullptr;
        for (auto c = it == b.fixes.begin() ? it : it - 1; c != b.fixes.end() && c <= it; ++c)
            if (std::llabs(c->t - t) <= toleranceNs
                && (!best || std::llabs(c->t - t) < std::llabs(best->t - t)))
                best = &*c;
        if (!best)
            continue;
        distances.push_back((frame->toLocal(fa.lat, fa.lon) - frame->toLocal(best->lat, best->lon)).norm());
    }
    out.pairs = distances.size();
    if (distances.empty())
        return out;
    std::sort(distances.begin(), distances.end());
    const size_t n = distances.size();
    out.median = n % 2 ? distances[n / 2] : 0.5 * (distances[n / 2 - 1] + distances[n / 2]);
    out.p99 = distances[std::min(n - 1, size_t(std::ceil(0.99 * double(n))) - 1)];
    out.max = distances.back();
    return out;
}

} // namespace

class TestRealFlight : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase()
    {
        ReadReport csvReport;
        auto csv = readTrack(flightFile("dji-air2s-airdata.csv"), InputRole::Truth, {}, &csvReport);
        QVERIFY2(csv, qPrintable(csv ? QString() : csv.error().toString()));
        m_csv = *csv;
        m_csvReport = csvReport;
        auto gpx = readTrack(flightFile("dji-air2s-airdata.gpx"), InputRole::Truth, {}, &m_gpxReport);
        QVERIFY2(gpx, qPrintable(gpx ? QString() : gpx.error().toString()));
        m_gpx = *gpx;
    }

    void csvUsesTheAirDataPreset()
    {
        QCOMPARE(m_csvReport.preset, QStringLiteral("dji-airdata"));
        QCOMPARE(m_csvReport.rowsRead, 11614);
        QCOMPARE(m_csvReport.noFixDropped, 116); // lat = lon = 0 before the GPS fix
        QCOMPARE(m_csvReport.rowsSkipped, 0); // ... and they are not invalid rows
        QCOMPARE(m_csvReport.duplicatesDropped, 0);
        QCOMPARE(m_csvReport.rowsKept, 11614 - 116);
        QCOMPARE(qint64(m_csv.fixes.size()), m_csvReport.rowsKept);
        QVERIFY(!m_csvReport.warnings.filter(QStringLiteral("116 rows without GPS fix")).isEmpty());
        // First fix: line 118, time(millisecond) 11600, datetime(utc) 2021-09-06 02:48:09 — the anchor of
        // the absolute time (DESIGN §2: the first row WITH a fix; the first row's 02:47:58 runs on
        // another clock and put the log 0.6 s late).
        const GeoFix &first = m_csv.fixes.front();
        QCOMPARE(first.sourceLine, 118);
        QCOMPARE(first.t, qint64(1630896489) * kNsPerSecond);
        QCOMPARE(first.lat, 47.5726823268315);
        QCOMPARE(first.lon, -122.626668724063);
        QVERIFY(std::fabs(first.alt - 28.537283721592 * 0.3048) < 1e-9); // altitude_above_seaLevel(feet) → m
        // Last row: time(millisecond) 1184600, 1173 s after the anchor.
        QCOMPARE(m_csv.fixes.back().t, qint64(1630896489 + 1173) * kNsPerSecond);
        QVERIFY2(m_csvReport.timeAnchor.contains(QStringLiteral("line 118"))
                && m_csvReport.timeAnchor.contains(QStringLiteral("2021-09-06 02:48:09")),
            qPrintable(m_csvReport.timeAnchor));
        QVERIFY(m_csvReport.timeFormat.contains(QStringLiteral("first row with a GPS fix")));
    }

    void gpxLoads()
    {
        QCOMPARE(m_gpxReport.preset, QStringLiteral("gpx"));
        QCOMPARE(m_gpx.fixes.size(), size_t(10817));
        QCOMPARE(m_gpxReport.rowsSkipped, 0);
        const GeoFix &first = m_gpx.fixes.front();
        QCOMPARE(first.t, qint64(1630896489100) * kNsPerMs); // 2021-09-06T02:48:09.100Z
        QCOMPARE(first.lat, 47.5726823293534);
        QCOMPARE(first.lon, -122.626668686453);
        QVERIFY(std::fabs(first.alt - 8.6981638) < 1e-9); // <ele>
    }

    void csvAndGpxAgree()
    {
        // Every CSV fix paired with the nearest GPX fix within 0.05 s is the same point: p99 and max
        // below 5 cm (with the old first-row anchor the p99 was 8.9 m; the median hid it because the
        // drone hovers most of the flight).
        const PairingResult r = pairByTime(m_csv, m_gpx, 0, 50 * kNsPerMs);
        qInfo("CSV vs GPX, nearest within 0.05 s: %zu pairs, median %.4f m, p99 %.4f m, max %.4f m", r.pairs,
            r.median, r.p99, r.max);
        QVERIFY(r.pairs > 10000);
        QVERIFY2(r.p99 < 0.05, qPrintable(QString::number(r.p99)));
        QVERIFY2(r.max < 0.05, qPrintable(QString::number(r.max)));
    }

    void csvAndGpxCoincideToTheMillisecond()
    {
        // Within 1 ms every GPX point has its CSV twin at distance 0: the two logs share one clock.
        const PairingResult r = pairByTime(m_csv, m_gpx, 0, 1 * kNsPerMs);
        qInfo("CSV vs GPX within 1 ms: %zu pairs, max %.6f m", r.pairs, r.max);
        QCOMPARE(r.pairs, size_t(10817));
        QVERIFY(r.max < 1e-6);
    }

    void kmlHasHomePointAndAnUntimedLine()
    {
        ReadReport report;
        auto sensors = readSensors(flightFile("dji-air2s-airdata.kml"), {}, &report);
        QVERIFY2(sensors, qPrintable(sensors ? QString() : sensors.error().toString()));
        QCOMPARE(sensors->size(), size_t(1));
        QCOMPARE(sensors->front().name, QStringLiteral("Home"));
        QCOMPARE(sensors->front().lat, 47.5726823268315);
        QCOMPARE(sensors->front().lon, -122.626668724063);
        auto track = readTrack(flightFile("dji-air2s-airdata.kml"), InputRole::Truth);
        QVERIFY(!track);
        QCOMPARE(track.error().toString(),
            flightFile("dji-air2s-airdata.kml")
                + QStringLiteral(
                    ":38: KML has no timestamps (LineString); export a gx:Track or use CSV/GPX"));
    }

private:
    Track m_csv;
    Track m_gpx;
    ReadReport m_csvReport;
    ReadReport m_gpxReport;
};

QTEST_GUILESS_MAIN(TestRealFlight)
#include "tst_realflight.moc"
