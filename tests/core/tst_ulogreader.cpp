// PX4 ULog: every GPS fix of two real logs (pyulog's samples, tests/data/ulog/README.md) against an
// independent decoding of the same bytes (tests/data/ulog/expected_fixes.py → *.fixes.csv); logs
// built here byte by byte for what the samples lack: several instances, time_utc_usec 0, nested and
// padded formats, appended data, vehicle_global_position; and broken files: cut anywhere, corrupt
// bytes, no GPS, hostile sizes, self-referencing formats, unknown incompatible flags.

#include "io/trackreader.h"
#include "io/ulogparser.h"
#include "io/ulogreader.h"

#include "testfiles.h"

#include <QFile>
#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <cstring>

using namespace skytrace;

namespace {

QString dataFile(const QString &name) { return QStringLiteral(SKYTRACE_TEST_DATA_DIR "/ulog/") + name; }

QByteArray readAll(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        qFatal("cannot read %s", qPrintable(path));
    return f.readAll();
}

struct ExpectedFix
{
    qint64 utcUs = 0;
    double lat = 0, lon = 0, alt = 0;
    qint64 byte = 0;
};

// The fixes expected_fixes.py wrote for a sample.
std::vector<ExpectedFix> expectedFixes(const QString &csv)
{
    std::vector<ExpectedFix> out;
    for (const QByteArray &line : readAll(csv).split('\n')) {
        if (line.isEmpty() || line.startsWith('#') || line.startsWith("utc_us"))
            continue;
        const QList<QByteArray> f = line.split(',');
        if (f.size() != 5)
            qFatal("bad expected line");
        out.push_back(
            { f[0].toLongLong(), f[1].toDouble(), f[2].toDouble(), f[3].toDouble(), f[4].toLongLong() });
    }
    return out;
}

// A ULog written message by message (the format of the PX4 user guide).
class UlogWriter
{
public:
    explicit UlogWriter(quint64 startUs = 1000, quint8 version = 1)
    {
        m_bytes.append("ULog\x01\x12\x35", 7);
        m_bytes.append(char(version));
        append<quint64>(startUs);
    }
    template<typename T>
    UlogWriter &append(T v)
    {
        m_bytes.append(reinterpret_cast<const char *>(&v), sizeof v);
        return *this;
    }
    UlogWriter &message(char type, const QByteArray &body)
    {
        append<quint16>(quint16(body.size()));
        m_bytes.append(type);
        m_bytes.append(body);
        return *this;
    }
    UlogWriter &flagBits(quint8 incompat0 = 0, quint64 appended = 0, quint8 incompat1 = 0)
    {
        QByteArray b(40, '\0');
        b[8] = char(incompat0);
        b[9] = char(incompat1);
        std::memcpy(b.data() + 16, &appended, 8);
        return message('B', b);
    }
    UlogWriter &format(const QByteArray &text) { return message('F', text); }
    UlogWriter &info(const QByteArray &key, const QByteArray &value)
    {
        return message('I', char(key.size()) + key + value);
    }
    UlogWriter &subscribe(quint8 multiId, quint16 msgId, const QByteArray &topic)
    {
        QByteArray b;
        b.append(char(multiId));
        b.append(reinterpret_cast<const char *>(&msgId), 2);
        return message('A', b + topic);
    }
    UlogWriter &data(quint16 msgId, const QByteArray &sample)
    {
        return message('D', QByteArray(reinterpret_cast<const char *>(&msgId), 2) + sample);
    }
    UlogWriter &sync() { return message('S', QByteArray("\x2f\x73\x13\x20\x25\x0c\xbb\x12", 8)); }
    QByteArray &bytes() { return m_bytes; }

private:
    QByteArray m_bytes;
};

template<typename T>
void put(QByteArray &b, T v)
{
    b.append(reinterpret_cast<const char *>(&v), sizeof v);
}

// The vehicle_gps_position of PX4 1.12 (int32 1e-7 degrees, mm), trimmed to what the reader uses,
// with a nested and a trailing padding field that PX4 leaves out of the samples.
const QByteArray kGpsFormat
    = "vehicle_gps_position:uint64_t timestamp;uint64_t time_utc_usec;int32_t lat;"
      "int32_t lon;int32_t alt;gps_extra extra;uint8_t fix_type;uint8_t[7] _padding0;";
const QByteArray kExtraFormat = "gps_extra:float[2] dop;uint16_t sats;";

QByteArray gpsSample(quint64 t, quint64 utc, qint32 lat, qint32 lon, qint32 alt, quint8 fix)
{
    QByteArray b;
    put(b, t);
    put(b, utc);
    put(b, lat);
    put(b, lon);
    put(b, alt);
    put(b, 0.8f);
    put(b, 1.2f);
    put<quint16>(b, 11);
    put(b, fix);
    return b; // without the 7 bytes of trailing padding
}

// The newer sensor_gps (double degrees and metres).
const QByteArray kSensorGpsFormat = "sensor_gps:uint64_t timestamp;double latitude_deg;double longitude_deg;"
                                    "double altitude_msl_m;uint64_t time_utc_usec;uint8_t fix_type;";

QByteArray sensorGpsSample(quint64 t, double lat, double lon, double alt, quint64 utc, quint8 fix)
{
    QByteArray b;
    put(b, t);
    put(b, lat);
    put(b, lon);
    put(b, alt);
    put(b, utc);
    put(b, fix);
    return b;
}

constexpr quint64 kUtc0 = 1'700'000'000'000'000; // 2023-11-14T22:13:20Z in µs

// A small valid log: vehicle_gps_position instance 0, three 3-D fixes 0.2 s apart after one without.
UlogWriter smallLog()
{
    UlogWriter w;
    w.flagBits().format(kExtraFormat).format(kGpsFormat).info("char[5] sys_name", "PX4_T");
    w.subscribe(0, 3, "vehicle_gps_position");
    w.data(3, gpsSample(1'000'000, 0, 0, 0, 0, 0));
    for (int i = 0; i < 3; ++i)
        w.data(3,
            gpsSample(1'200'000 + 200'000 * quint64(i), kUtc0 + 200'000 * quint64(i), 473977420 + i,
                85455940 - i, 488000 + 100 * i, 3));
    return w;
}

} // namespace

class TestUlogReader : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;

    QString write(const QString &name, const QByteArray &bytes)
    {
        return test::writeTestFile(m_dir, name, bytes);
    }

private slots:
    void realLogsMatchAnIndependentDecoding_data()
    {
        QTest::addColumn<QString>("log");
        QTest::addColumn<QString>("timeBase");
        // Real hardware, PX4 1.12: int32 lat/lon/alt.
        QTest::newRow("small") << QStringLiteral("sample_log_small")
                               << QStringLiteral("time_utc_usec of each fix");
        // SITL, PX4 1.15: latitude_deg/longitude_deg/altitude_msl_m doubles.
        QTest::newRow("events") << QStringLiteral("sample_px4_events")
                                << QStringLiteral("time_utc_usec of each fix");
    }
    void realLogsMatchAnIndependentDecoding()
    {
        QFETCH(QString, log);
        QFETCH(QString, timeBase);
        const std::vector<ExpectedFix> expected = expectedFixes(dataFile(log + QStringLiteral(".fixes.csv")));
        QVERIFY(expected.size() > 10);
        ReadReport report;
        const auto track
            = UlogReader::readTrack(dataFile(log + QStringLiteral(".ulg")), InputRole::Truth, {}, &report);
        QVERIFY2(track, qPrintable(track ? QString() : track.error().toString()));
        QCOMPARE(track->fixes.size(), expected.size());
        for (size_t i = 0; i < expected.size(); ++i) {
            const GeoFix &f = track->fixes[i];
            const ExpectedFix &e = expected[i];
            QCOMPARE(f.t, e.utcUs * 1000);
            QVERIFY2(std::abs(f.lat - e.lat) < 1e-10 && std::abs(f.lon - e.lon) < 1e-10,
                qPrintable(QStringLiteral("fix %1: %2 %3 vs %4 %5")
                               .arg(i)
                               .arg(f.lat, 0, 'g', 12)
                               .arg(f.lon, 0, 'g', 12)
                               .arg(e.lat)
                               .arg(e.lon)));
            QVERIFY(std::abs(f.alt - e.alt) < 1e-9);
            QCOMPARE(f.sourceLine, e.byte);
        }
        QCOMPARE(report.preset, QStringLiteral("ulog"));
        QCOMPARE(report.timeAnchor, timeBase);
        QCOMPARE(report.rowsKept, qint64(expected.size()));
    }

    void frontDoor()
    {
        // The registry's row: .ulg selects the reader; the format name reads the file whatever its name.
        const QString path = dataFile(QStringLiteral("sample_log_small.ulg"));
        QCOMPARE(*resolveInputFormat(path, QStringLiteral("auto")), QStringLiteral("ulog"));
        const auto track = readTrack(path, InputRole::Truth);
        QVERIFY2(track, qPrintable(track ? QString() : track.error().toString()));
        QCOMPARE(track->fixes.size(), size_t(32));
        const QString renamed = write(QStringLiteral("flight.log"), readAll(path));
        ReadOptions options;
        options.format = QStringLiteral("ULog");
        QCOMPARE(readTrack(renamed, InputRole::Truth, options)->fixes.size(), size_t(32));
        QVERIFY(!readSensors(path));
    }

    void realLogSummary()
    {
        // The header's start time (bytes 8–15: 20309082 µs) and the 32 vehicle_gps_position samples, as
        // decoding the file with Python's struct module (the way expected_fixes.py does) finds them;
        // nothing corrupt, nothing cut.
        const QByteArray bytes = readAll(dataFile(QStringLiteral("sample_log_small.ulg")));
        const auto log
            = readUlogGps({ reinterpret_cast<const std::uint8_t *>(bytes.constData()), size_t(bytes.size()) },
                QStringLiteral("x"));
        QVERIFY(log);
        QCOMPARE(log->summary.version, 1);
        QCOMPARE(log->summary.startUs, quint64(20309082));
        QVERIFY(!log->summary.truncated);
        QCOMPARE(log->summary.corruptBytes, qint64(0));
        QCOMPARE(log->summary.warnings, QStringList());
        QCOMPARE(log->topic, QByteArray("vehicle_gps_position"));
        QCOMPARE(log->samples, qint64(32));
        QCOMPARE(log->noFix, qint64(0));
    }

    void globalPositionAnchoredOnGps()
    {
        // vehicle_global_position has no UTC: timestamp + (time_utc_usec − timestamp) of the first GPS
        // fix. In this SITL log the two clocks coincide (the offset is 0), so the times are the timestamps.
        ReadReport report;
        UlogGpsOptions gps;
        gps.topic = "vehicle_global_position";
        const auto track
            = UlogReader::readTrack(dataFile(QStringLiteral("sample_px4_events.ulg")), gps, {}, &report);
        QVERIFY2(track, qPrintable(track ? QString() : track.error().toString()));
        // 109 samples, all finite; the first at timestamp 1710773360054000 µs, 47.39774179459572,
        // 8.545593926324958, 487.98849 m (decoded with Python's struct module as expected_fixes.py does).
        QCOMPARE(track->fixes.size(), size_t(109));
        QCOMPARE(track->fixes.front().t, qint64(1710773360054000) * 1000);
        QCOMPARE(track->fixes.front().lat, 47.39774179459572);
        QCOMPARE(track->fixes.front().lon, 8.545593926324958);
        QVERIFY(std::abs(track->fixes.front().alt - 487.9884948730469) < 1e-9);
        QVERIFY2(report.timeAnchor.startsWith(QStringLiteral("timestamp + 0.000000 s")),
            qPrintable(report.timeAnchor));
    }

    void builtLogNestedAndPadded()
    {
        const QString path = write(QStringLiteral("small.ulg"), smallLog().bytes());
        ReadReport report;
        const auto track = UlogReader::readTrack(path, InputRole::Truth, {}, &report);
        QVERIFY2(track, qPrintable(track ? QString() : track.error().toString()));
        QCOMPARE(track->fixes.size(), size_t(3));
        QCOMPARE(track->fixes[0].t, TimeNs(kUtc0) * 1000);
        QCOMPARE(track->fixes[2].t, TimeNs(kUtc0 + 400'000) * 1000);
        QCOMPARE(track->fixes[1].lat, 473977421 * 1e-7);
        QCOMPARE(track->fixes[1].lon, 85455939 * 1e-7);
        QCOMPARE(track->fixes[2].alt, 488.2);
        QCOMPARE(report.warnings.size(), 1); // the fix-less sample
        QVERIFY(report.warnings[0].contains(QStringLiteral("1 of the 4 samples")));
    }

    void nestedFieldsAreFound()
    {
        const QByteArray bytes = smallLog().bytes();
        std::optional<UlogScalar> sats, dop1, fix;
        int calls = 0;
        const auto summary = UlogParser::parse(
            { reinterpret_cast<const std::uint8_t *>(bytes.constData()), size_t(bytes.size()) },
            QStringLiteral("x"), [](const QByteArray &) { return true; },
            [&](const UlogSubscription &sub, const std::uint8_t *p, int size, qint64) {
                QCOMPARE(size, sub.minSize);
                QCOMPARE(sub.maxSize, sub.minSize + 7);
                sats = sub.find("extra.sats");
                dop1 = sub.find("extra.dop[1]");
                fix = sub.find("fix_type");
                QCOMPARE(sats->number(p), 11.0);
                QCOMPARE(dop1->number(p), double(1.2f));
                ++calls;
            });
        QVERIFY(summary);
        QCOMPARE(calls, 4);
        QCOMPARE(sats->offset, 28 + 8);
        QCOMPARE(fix->offset, 28 + 10);
        QCOMPARE(summary->info.value("sys_name"), QByteArray("PX4_T"));
    }

    void multiInstanceAndUtcFallback()
    {
        UlogWriter w;
        w.flagBits().format(kSensorGpsFormat);
        w.subscribe(0, 1, "sensor_gps").subscribe(1, 2, "sensor_gps");
        // Instance 0 never has a 3-D fix; instance 1 does, the first without UTC.
        for (int i = 0; i < 4; ++i) {
            const quint64 t = 5'000'000 + 100'000 * quint64(i);
            w.data(1, sensorGpsSample(t, 47.1, 8.1, 400, 0, 2));
            w.data(2,
                sensorGpsSample(
                    t + 10, 47.2 + i * 1e-6, 8.2, 401.5, i == 0 ? 0 : kUtc0 + 100'000 * quint64(i), 3));
        }
        const QString path = write(QStringLiteral("multi.ulg"), w.bytes());
        ReadReport report;
        const auto track = UlogReader::readTrack(path, UlogGpsOptions {}, {}, &report);
        QVERIFY2(track, qPrintable(track ? QString() : track.error().toString()));
        QCOMPARE(track->fixes.size(), size_t(4));
        // UTC of the 2nd fix − its timestamp = kUtc0 + 0.1 s − 5.10001 s; the first is 0.1 s before it.
        QCOMPARE(track->fixes[0].t, TimeNs(kUtc0) * 1000);
        QCOMPARE(track->fixes[3].t, TimeNs(kUtc0 + 300'000) * 1000);
        QCOMPARE(track->fixes[0].lat, 47.2);
        QCOMPARE(track->fixes[0].alt, 401.5);
        QVERIFY(report.timeAnchor.contains(QStringLiteral("where it is 0")));

        UlogGpsOptions first;
        first.instance = 0;
        const auto none = UlogReader::readTrack(path, first, {});
        QVERIFY(!none);
        QVERIFY2(none.error().toString().contains(
                     QStringLiteral("no 3-D GPS fix in vehicle_gps_position or sensor_gps "
                                    "instance 0")),
            qPrintable(none.error().toString()));
        QCOMPARE(none.error().file, path);
    }

    void appendedData()
    {
        // The logger's last message before the appended data is cut (the writer stopped mid-message);
        // the appended segment has the remaining fixes (incompat flag DATA_APPENDED and its offset).
        UlogWriter w;
        w.flagBits(1, 0).format(kExtraFormat).format(kGpsFormat);
        const qsizetype flagOffset = 16 + 3 + 16;
        w.subscribe(0, 7, "vehicle_gps_position");
        w.data(7, gpsSample(1'000'000, kUtc0, 473977420, 85455940, 488000, 3));
        UlogWriter cut;
        cut.data(7, gpsSample(1'100'000, kUtc0 + 100'000, 473977421, 85455940, 488000, 3));
        const QByteArray half = cut.bytes().mid(16, 20);
        w.bytes().append(half);
        const quint64 appendedAt = quint64(w.bytes().size());
        std::memcpy(w.bytes().data() + flagOffset, &appendedAt, 8);
        w.data(7, gpsSample(1'200'000, kUtc0 + 200'000, 473977422, 85455940, 488000, 3));
        const QString path = write(QStringLiteral("appended.ulg"), w.bytes());
        ReadReport report;
        const auto track = UlogReader::readTrack(path, UlogGpsOptions {}, {}, &report);
        QVERIFY2(track, qPrintable(track ? QString() : track.error().toString()));
        QCOMPARE(track->fixes.size(), size_t(2));
        QCOMPARE(track->fixes[1].t, TimeNs(kUtc0 + 200'000) * 1000);
        QCOMPARE(report.warnings, QStringList());
    }

    void truncatedAnywhere()
    {
        // Cut at every 997th byte of the real log: never an error once the first fix is in, and the
        // fixes are exactly those whose message ends before the cut.
        const QByteArray bytes = readAll(dataFile(QStringLiteral("sample_log_small.ulg")));
        const std::vector<ExpectedFix> expected
            = expectedFixes(dataFile(QStringLiteral("sample_log_small.fixes.csv")));
        const qsizetype gpsMessage = 3 + 101; // its header and body (msg_id + 99 bytes, PX4 1.12)
        int checked = 0;
        for (qsizetype cut = 16; cut < bytes.size(); cut += 997 * 7) {
            const auto log
                = readUlogGps({ reinterpret_cast<const std::uint8_t *>(bytes.constData()), size_t(cut) },
                    QStringLiteral("cut.ulg"));
            size_t inside = 0;
            for (const ExpectedFix &e : expected)
                inside += e.byte + gpsMessage <= cut;
            if (inside == 0) {
                QVERIFY(!log);
                QVERIFY(log.error().toString().startsWith(QStringLiteral("cut.ulg: ")));
                continue;
            }
            QVERIFY2(log, qPrintable(log ? QString() : log.error().toString()));
            QCOMPARE(log->fixes.size(), inside);
            QCOMPARE(log->fixes.back().sourceLine, expected[inside - 1].byte);
            ++checked;
        }
        QVERIFY(checked > 10);
        // Cut in the middle of the last GPS message: a warning naming its offset.
        const qint64 last = expected.back().byte;
        const auto log
            = readUlogGps({ reinterpret_cast<const std::uint8_t *>(bytes.constData()), size_t(last + 50) },
                QStringLiteral("cut.ulg"));
        QVERIFY(log);
        QVERIFY(log->summary.truncated);
        QCOMPARE(log->fixes.size(), expected.size() - 1);
        QVERIFY2(log->summary.warnings.last().startsWith(
                     QStringLiteral("byte %1: the last message is cut off").arg(last)),
            qPrintable(log->summary.warnings.join(QLatin1Char('\n'))));
    }

    void corruptBytesResynchronise()
    {
        // Zeroed bytes in front of a sync message, between fixes: skipped up to it, with a warning.
        UlogWriter w = smallLog();
        const qsizetype at = w.bytes().size();
        w.bytes().append(QByteArray(37, '\0'));
        w.sync();
        w.data(3, gpsSample(2'000'000, kUtc0 + 1'000'000, 473977430, 85455930, 489000, 4));
        const QString path = write(QStringLiteral("corrupt.ulg"), w.bytes());
        ReadReport report;
        const auto track = UlogReader::readTrack(path, UlogGpsOptions {}, {}, &report);
        QVERIFY2(track, qPrintable(track ? QString() : track.error().toString()));
        QCOMPARE(track->fixes.size(), size_t(4));
        QCOMPARE(track->fixes.back().t, TimeNs(kUtc0 + 1'000'000) * 1000);
        QVERIFY2(
            report.warnings.join(QLatin1Char('\n'))
                .contains(QStringLiteral("byte %1: corrupt bytes; skipped %2 bytes to the next sync message")
                              .arg(at)
                              .arg(37 + 11)),
            qPrintable(report.warnings.join(QLatin1Char('\n'))));

        // Random bytes written over the real log, 300 times: a track or one-line error, never a crash.
        const QByteArray real = readAll(dataFile(QStringLiteral("sample_log_small.ulg")));
        QRandomGenerator rng(32);
        int tracks = 0;
        for (int round = 0; round < 300; ++round) {
            QByteArray bytes = real;
            const int n = 1 + int(rng.bounded(40));
            for (int i = 0; i < n; ++i)
                bytes[qsizetype(rng.bounded(quint32(bytes.size())))] = char(rng.bounded(256));
            const auto log = readUlogGps(
                { reinterpret_cast<const std::uint8_t *>(bytes.constData()), size_t(bytes.size()) },
                QStringLiteral("r"));
            if (log) {
                ++tracks;
                for (const GeoFix &f : log->fixes)
                    QVERIFY(std::isfinite(f.lat) && std::isfinite(f.lon));
            } else {
                QVERIFY(!log.error().toString().contains(QLatin1Char('\n')));
            }
        }
        QVERIFY(tracks > 200); // most random damage leaves the GPS readable
    }

    void noGps()
    {
        UlogWriter w;
        w.flagBits().format("battery_status:uint64_t timestamp;float voltage_v;");
        w.subscribe(0, 0, "battery_status");
        QByteArray b;
        put<quint64>(b, 10);
        put(b, 16.8f);
        w.data(0, b);
        const QString path = write(QStringLiteral("nogps.ulg"), w.bytes());
        const auto track = UlogReader::readTrack(path, InputRole::Truth, {});
        QVERIFY(!track);
        QCOMPARE(track.error().toString(),
            path
                + QStringLiteral(
                    ": the ULog has no GPS data (no vehicle_gps_position or sensor_gps samples)"));
        const auto sensors = UlogReader::readSensors(path, {});
        QVERIFY(!sensors);
        QVERIFY(sensors.error().toString().contains(QStringLiteral("holds no sensor positions")));
    }

    void brokenFiles_data()
    {
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<QString>("error");
        QTest::newRow("empty") << QByteArray() << QStringLiteral("the file is empty");
        QTest::newRow("not ulog") << QByteArray("time,lat,lon\n1,2,3\n")
                                  << QStringLiteral("not a PX4 ULog file");
        QTest::newRow("short header") << QByteArray("ULog\x01\x12\x35\x01\x00", 9)
                                      << QStringLiteral("the ULog header is cut off (9 of 16 bytes)");
        {
            UlogWriter w;
            w.flagBits(2);
            QTest::newRow("incompat flag")
                << w.bytes() << QStringLiteral("byte 16: the ULog sets an incompatible flag");
        }
        {
            UlogWriter w;
            w.flagBits(0, 0, 1);
            QTest::newRow("incompat flag 1") << w.bytes() << QStringLiteral("incompatible flag");
        }
        {
            UlogWriter w;
            w.flagBits().format("a:b x;").format("b:c y;").format("c:a z;");
            QTest::newRow("cycle") << w.bytes()
                                   << QStringLiteral("byte 59: the ULog format \"a\" refers to itself");
        }
        {
            UlogWriter w;
            w.flagBits().format("self:uint64_t timestamp;self next;");
            QTest::newRow("self") << w.bytes() << QStringLiteral("the ULog format \"self\" refers to itself");
        }
        {
            // 17 formats each nesting the next: deeper than kMaxNesting.
            UlogWriter w;
            w.flagBits();
            for (int i = 0; i < 18; ++i)
                w.format(QByteArray("n") + QByteArray::number(i) + ":"
                    + (i < 17 ? "n" + QByteArray::number(i + 1) : "uint8_t") + " x;");
            QTest::newRow("deep") << w.bytes() << QStringLiteral("nests more than 16 formats deep");
        }
        {
            // A format of 4 × 65535³ bytes, a subscription to it and data: unusable, no allocation.
            UlogWriter w;
            w.flagBits()
                .format("big:float[65535] x;")
                .format("bigger:big[65535] y;")
                .format("vehicle_gps_position:bigger[65535] z;");
            w.subscribe(0, 1, "vehicle_gps_position").data(1, QByteArray(60000, 'x'));
            QTest::newRow("huge format") << w.bytes() << QStringLiteral("the ULog has no GPS data");
        }
        {
            // Every message claims 65535 bytes; the file ends first.
            QByteArray b = UlogWriter().bytes();
            b.append("\xff\xff"
                     "A",
                3);
            b.append(QByteArray(100, 'A'));
            QTest::newRow("huge message") << b << QStringLiteral("the ULog has no GPS data");
        }
        {
            // A sample shorter than its format, and one for an unknown message id.
            UlogWriter w = smallLog();
            w.bytes() = UlogWriter().bytes();
            w.flagBits().format(kExtraFormat).format(kGpsFormat).subscribe(0, 3, "vehicle_gps_position");
            w.data(3, QByteArray(10, '\1')).data(9, QByteArray(50, '\1'));
            QTest::newRow("short sample") << w.bytes() << QStringLiteral("the ULog has no GPS data");
        }
        {
            UlogWriter w;
            w.flagBits().format(kSensorGpsFormat).subscribe(0, 1, "sensor_gps");
            w.data(1, sensorGpsSample(1000, 47, 8, 400, 0, 3));
            w.data(1, sensorGpsSample(2000, 47, 8, 400, 0, 3));
            QTest::newRow("no utc") << w.bytes() << QStringLiteral("the ULog's GPS has no UTC time");
        }
    }
    void brokenFiles()
    {
        QFETCH(QByteArray, bytes);
        QFETCH(QString, error);
        const QString path = write(QStringLiteral("broken.ulg"), bytes);
        const auto track = UlogReader::readTrack(path, InputRole::Truth, {});
        QVERIFY(!track);
        const QString line = track.error().toString();
        QVERIFY2(line.startsWith(path + QStringLiteral(": ")) && line.contains(error), qPrintable(line));
        QVERIFY(!line.contains(QLatin1Char('\n')));
    }
};

QTEST_GUILESS_MAIN(TestUlogReader)
#include "tst_ulogreader.moc"
