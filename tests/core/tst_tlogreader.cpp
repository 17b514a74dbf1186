// MAVLink telemetry logs: every fix of a log made to the spec (tests/data/tlog/make_sample.py: v1 and
// v2 frames, truncated and signed v2 payloads, a wrong CRC, garbage, a cut-off end) against an
// independent decoding of the same bytes (expected_fixes.py → *.fixes.csv); a real v2 record of
// pymavlink's (BATTERY_STATUS, a payload cut after its last non-zero byte) that checks and holds no
// position; the time bases (SYSTEM_TIME, GPS_RAW_INT.time_usec, the record timestamps, none); and
// broken files: cut anywhere, damaged bytes, random damage, unknown incompatibility flags.

#include "io/tlogmessages.h"
#include "io/tlogparser.h"
#include "io/tlogreader.h"
#include "io/trackreader.h"

#include "testfiles.h"

#include <QFile>
#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <cstring>

using namespace skytrace;

namespace {

QString dataFile(const QString &name) { return QStringLiteral(SKYTRACE_TEST_DATA_DIR "/tlog/") + name; }

QByteArray readAll(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        qFatal("cannot read %s", qPrintable(path));
    return f.readAll();
}

std::span<const std::uint8_t> span(const QByteArray &b, qsizetype size = -1)
{
    return { reinterpret_cast<const std::uint8_t *>(b.constData()), size_t(size < 0 ? b.size() : size) };
}

struct ExpectedFix
{
    qint64 utcUs = 0;
    qint64 latE7 = 0, lonE7 = 0, altMm = 0;
    qint64 byte = 0;
};

std::vector<ExpectedFix> expectedFixes(const QString &csv)
{
    std::vector<ExpectedFix> out;
    for (const QByteArray &line : readAll(csv).split('\n')) {
        if (line.isEmpty() || line.startsWith('#') || line.startsWith("utc_us"))
            continue;
        const QList<QByteArray> f = line.split(',');
        if (f.size() != 5)
            qFatal("bad expected line");
        out.push_back({ f[0].toLongLong(), f[1].toLongLong(), f[2].toLongLong(), f[3].toLongLong(),
            f[4].toLongLong() });
    }
    return out;
}

template<typename T>
void put(QByteArray &b, T v)
{
    b.append(reinterpret_cast<const char *>(&v), sizeof v);
}

std::uint16_t x25(const QByteArray &bytes, std::uint16_t crc = 0xffff)
{
    for (const char c : bytes) {
        std::uint8_t t = std::uint8_t(std::uint8_t(c) ^ (crc & 0xff));
        t = std::uint8_t(t ^ (t << 4));
        crc = std::uint16_t((crc >> 8) ^ (t << 8) ^ (t << 3) ^ (t >> 4));
    }
    return crc;
}

// A telemetry log written record by record (the MAVLink serialisation spec).
class TlogWriter
{
public:
    TlogWriter &frame(std::uint32_t id, QByteArray payload, quint64 stampUs, int version = 1,
        bool isSigned = false, quint8 system = 1, quint8 incompat = 0)
    {
        const MavlinkMessageInfo *info = mavlinkMessageInfo(id);
        QByteArray head;
        if (version == 1) {
            head = QByteArray("\xfe", 1);
            head.append(char(payload.size()));
            head.append(char(m_seq++));
            head.append(char(system));
            head.append(char(1));
            head.append(char(id));
        } else {
            while (payload.size() > 1 && payload.endsWith('\0'))
                payload.chop(1);
            head = QByteArray("\xfd", 1);
            head.append(char(payload.size()));
            head.append(char(incompat | (isSigned ? 1 : 0)));
            head.append(char(0));
            head.append(char(m_seq++));
            head.append(char(system));
            head.append(char(1));
            head.append(char(id & 0xff));
            head.append(char((id >> 8) & 0xff));
            head.append(char(id >> 16));
        }
        QByteArray crcInput = head.mid(1) + payload;
        crcInput.append(char(info ? info->crcExtra : 0));
        for (int i = 7; i >= 0; --i)
            m_bytes.append(char(stampUs >> (8 * i)));
        m_bytes.append(head);
        m_bytes.append(payload);
        put(m_bytes, x25(crcInput));
        if (isSigned)
            m_bytes.append(QByteArray(13, '\x5a'));
        return *this;
    }
    QByteArray &bytes() { return m_bytes; }

private:
    QByteArray m_bytes;
    quint8 m_seq = 0;
};

QByteArray systemTime(quint64 unixUs, quint32 bootMs)
{
    QByteArray p;
    put(p, unixUs);
    put(p, bootMs);
    return p;
}

QByteArray globalPosition(quint32 bootMs, qint32 lat, qint32 lon, qint32 altMm)
{
    QByteArray p;
    put(p, bootMs);
    put(p, lat);
    put(p, lon);
    put(p, altMm);
    put<qint32>(p, altMm - 400'000);
    for (int i = 0; i < 4; ++i)
        put<qint16>(p, 0);
    return p;
}

QByteArray gpsRaw(quint64 timeUs, quint8 fixType, qint32 lat, qint32 lon, qint32 altMm)
{
    QByteArray p;
    put(p, timeUs);
    put(p, lat);
    put(p, lon);
    put(p, altMm);
    for (int i = 0; i < 4; ++i)
        put<quint16>(p, 100);
    put(p, fixType);
    put<quint8>(p, 12);
    return p;
}

constexpr quint64 kUtc0 = 1'714'816'800'000'000; // 2024-05-04T10:00:00Z

// Three seconds of a vehicle: SYSTEM_TIME, then GLOBAL_POSITION_INT and GPS_RAW_INT at 1 Hz.
TlogWriter smallLog(int version = 1, bool withSystemTime = true, bool gpsUnix = true)
{
    TlogWriter w;
    if (withSystemTime)
        w.frame(2, systemTime(kUtc0 - 500'000, 9'500), kUtc0 - 400'000, version);
    for (int i = 0; i < 3; ++i) {
        const quint64 utc = kUtc0 + quint64(i) * 1'000'000;
        w.frame(33,
            globalPosition(10'000 + 1000 * quint32(i), 475000000 + 1000 * i, -1225000000 - 1000 * i, 10000),
            utc + 20'000, version);
        w.frame(24,
            gpsRaw(gpsUnix ? utc : 10'000'000 + quint64(i) * 1'000'000, 3, 475000000 + 1000 * i,
                -1225000000 - 1000 * i, 10500),
            utc + 30'000, version);
    }
    return w;
}

} // namespace

class TestTlogReader : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;

    QString write(const QString &name, const QByteArray &bytes)
    {
        return test::writeTestFile(m_dir, name, bytes);
    }

    static void compareWithExpected(const QString &message, const QString &csv)
    {
        const std::vector<ExpectedFix> expected = expectedFixes(dataFile(csv));
        TlogGpsOptions options;
        options.message = message.toLatin1();
        ReadReport report;
        const auto track
            = TlogReader::readTrack(dataFile(QStringLiteral("synthetic-flight.tlog")), options, {}, &report);
        QVERIFY2(track, qPrintable(track ? QString() : track.error().toString()));
        QCOMPARE(track->fixes.size(), expected.size());
        for (size_t i = 0; i < expected.size(); ++i) {
            const GeoFix &f = track->fixes[i];
            QCOMPARE(f.t, expected[i].utcUs * 1000);
            QCOMPARE(std::llround(f.lat * 1e7), expected[i].latE7);
            QCOMPARE(std::llround(f.lon * 1e7), expected[i].lonE7);
            QCOMPARE(std::llround(f.alt * 1e3), expected[i].altMm);
            QCOMPARE(f.sourceLine, expected[i].byte);
        }
        QCOMPARE(report.preset, QStringLiteral("tlog"));
        const QString warnings = report.warnings.join(QLatin1Char('\n'));
        QVERIFY2(warnings.contains(QStringLiteral("1 records with a wrong CRC were skipped")),
            qPrintable(warnings));
        QVERIFY2(warnings.contains(QStringLiteral("17 bytes in 1 places")), qPrintable(warnings));
        QVERIFY2(warnings.contains(QStringLiteral("the last record is cut off")), qPrintable(warnings));
    }

private slots:
    void crcExtraOfCommonMessages()
    {
        // CRC_EXTRA values MAVLink's generated headers list for these messages.
        QCOMPARE(mavlinkMessageInfo(0)->crcExtra, std::uint8_t(50)); // HEARTBEAT
        QCOMPARE(mavlinkMessageInfo(2)->crcExtra, std::uint8_t(137)); // SYSTEM_TIME
        QCOMPARE(mavlinkMessageInfo(24)->crcExtra, std::uint8_t(24)); // GPS_RAW_INT
        QCOMPARE(mavlinkMessageInfo(24)->baseLength, std::uint8_t(30));
        QCOMPARE(mavlinkMessageInfo(24)->length, std::uint8_t(52));
        QCOMPARE(mavlinkMessageInfo(33)->crcExtra, std::uint8_t(104)); // GLOBAL_POSITION_INT
        QCOMPARE(mavlinkMessageInfo(147)->crcExtra, std::uint8_t(154)); // BATTERY_STATUS
        QVERIFY(!mavlinkMessageInfo(0xabcde));
    }

    void globalPositionMatchesAnIndependentDecoding()
    {
        compareWithExpected(QString(), QStringLiteral("synthetic-flight.global_position_int.fixes.csv"));
    }
    void gpsRawMatchesAnIndependentDecoding()
    {
        compareWithExpected(
            QStringLiteral("GPS_RAW_INT"), QStringLiteral("synthetic-flight.gps_raw_int.fixes.csv"));
    }

    void sampleSummary()
    {
        const QByteArray bytes = readAll(dataFile(QStringLiteral("synthetic-flight.tlog")));
        const auto log = readTlogGps(span(bytes), QStringLiteral("s.tlog"));
        QVERIFY(log);
        QCOMPARE(log->message, QByteArray("GLOBAL_POSITION_INT"));
        QCOMPARE(log->system, 1);
        QCOMPARE(log->summary.v1, qint64(3 + 3 * 120));
        QCOMPARE(log->summary.signedFrames, qint64(35)); // every fifth v2 position but the damaged one
        QCOMPARE(log->summary.unknown, qint64(1));
        QCOMPARE(log->summary.badCrc, qint64(1));
        // The vehicle's SYSTEM_TIME anchors boot time, not the ground station's (system 255).
        QVERIFY2(log->timeBase.contains(QStringLiteral("SYSTEM_TIME at byte 53")), qPrintable(log->timeBase));
    }

    void realV2RecordWithoutPosition()
    {
        // pymavlink's BATTERY_STATUS record: v2, its 54-byte payload sent as 36; the CRC checks.
        const QString path = dataFile(QStringLiteral("pymavlink-battery-status.tlog"));
        const QByteArray bytes = readAll(path);
        int length = 0, sent = 0;
        const auto summary = TlogParser::parse(
            span(bytes), path, [](std::uint32_t) { return true; },
            [&](const TlogMessage &m) {
                QCOMPARE(m.id, std::uint32_t(147));
                QCOMPARE(m.recordUs, std::uint64_t(47'333'000));
                length = m.length;
                sent = m.sentLength;
            });
        QVERIFY2(summary, qPrintable(summary ? QString() : summary.error().toString()));
        QCOMPARE(summary->checked, qint64(1));
        QCOMPARE(summary->v2, qint64(1));
        // The file ends with 14 bytes that start no record.
        QCOMPARE(summary->warnings,
            QStringList {
                QStringLiteral("14 bytes in 1 places that start no MAVLink record were skipped (the first "
                               "at byte 56)") });
        QCOMPARE(sent, 36);
        QCOMPARE(length, 54);
        // No position message: one line naming the file.
        const auto track = readTrack(path, InputRole::Truth);
        QVERIFY(!track);
        const QString message = track.error().toString();
        QVERIFY2(message.contains(path) && message.contains(QStringLiteral("has no position"))
                && !message.contains(QLatin1Char('\n')),
            qPrintable(message));
    }

    void timeBases()
    {
        // SYSTEM_TIME: boot time + (time_unix_usec − time_boot_ms); GPS_RAW_INT's own Unix time_usec.
        ReadReport report;
        auto track = TlogReader::readTrack(
            write(QStringLiteral("a.tlog"), smallLog().bytes()), InputRole::Truth, {}, &report);
        QVERIFY(track);
        QCOMPARE(track->fixes[0].t, TimeNs(kUtc0) * 1000);
        QVERIFY2(report.timeAnchor.contains(QStringLiteral("SYSTEM_TIME at byte 0")),
            qPrintable(report.timeAnchor));
        TlogGpsOptions raw;
        raw.message = "GPS_RAW_INT";
        track = TlogReader::readTrack(write(QStringLiteral("b.tlog"), smallLog().bytes()), raw, {}, &report);
        QVERIFY(track);
        QCOMPARE(track->fixes[1].t, TimeNs(kUtc0 + 1'000'000) * 1000);
        QVERIFY2(
            report.timeAnchor.contains(QStringLiteral("GPS_RAW_INT.time_usec (a Unix time) for 3 fixes")),
            qPrintable(report.timeAnchor));
        // GPS_RAW_INT on boot time, with SYSTEM_TIME: anchored like GLOBAL_POSITION_INT.
        track = TlogReader::readTrack(
            write(QStringLiteral("c.tlog"), smallLog(2, true, false).bytes()), raw, {}, &report);
        QVERIFY(track);
        QCOMPARE(track->fixes[0].t, TimeNs(kUtc0) * 1000);
        // Without SYSTEM_TIME: the record timestamps.
        track = TlogReader::readTrack(
            write(QStringLiteral("d.tlog"), smallLog(2, false).bytes()), InputRole::Truth, {}, &report);
        QVERIFY(track);
        QCOMPARE(track->fixes[0].t, TimeNs(kUtc0 + 20'000) * 1000);
        QVERIFY2(report.timeAnchor.contains(QStringLiteral("the record timestamps")),
            qPrintable(report.timeAnchor));
        // No Unix time anywhere: an error naming the file and the byte.
        TlogWriter w;
        w.frame(33, globalPosition(1000, 475000000, 85000000, 1000), 5'000'000);
        const QString path = write(QStringLiteral("e.tlog"), w.bytes());
        track = TlogReader::readTrack(path, InputRole::Truth, {}, &report);
        QVERIFY(!track);
        QVERIFY2(track.error().toString().contains(QStringLiteral("no absolute time")),
            qPrintable(track.error().toString()));
    }

    void frontDoor()
    {
        const QString path = write(QStringLiteral("flight.tlog"), smallLog(2).bytes());
        QCOMPARE(*resolveInputFormat(path, QStringLiteral("auto")), QStringLiteral("tlog"));
        QCOMPARE(readTrack(path, InputRole::Truth)->fixes.size(), size_t(3));
        const QString renamed = write(QStringLiteral("flight.raw"), smallLog(2).bytes());
        ReadOptions options;
        options.format = QStringLiteral("tlog");
        QCOMPARE(readTrack(renamed, InputRole::Truth, options)->fixes.size(), size_t(3));
        const auto sensors = readSensors(path);
        QVERIFY(!sensors);
        QVERIFY(sensors.error().toString().contains(QStringLiteral("holds no sensor positions")));
    }

    void signedAndUnknownFlags()
    {
        TlogWriter w;
        w.frame(2, systemTime(kUtc0, 1000), kUtc0, 2, true);
        w.frame(33, globalPosition(1000, 475000000, 85000000, 1000), kUtc0, 2, true);
        // An unknown incompatibility flag: the frame must be dropped (skipped as corrupt bytes).
        w.frame(33, globalPosition(2000, 475000100, 85000000, 1000), kUtc0 + 1'000'000, 2, false, 1, 0x02);
        w.frame(33, globalPosition(3000, 475000200, 85000000, 1000), kUtc0 + 2'000'000, 2, true);
        const auto log = readTlogGps(span(w.bytes()), QStringLiteral("s.tlog"));
        QVERIFY(log);
        QCOMPARE(log->fixes.size(), size_t(2));
        QCOMPARE(log->fixes[1].t, TimeNs(kUtc0 + 2'000'000) * 1000);
        QCOMPARE(log->summary.signedFrames, qint64(3));
        QCOMPARE(log->summary.corruptRuns, qint64(1));
    }

    void noFixAndChosenSystem()
    {
        TlogWriter w;
        w.frame(24, gpsRaw(kUtc0, 1, 0, 0, 0), kUtc0);
        w.frame(24, gpsRaw(kUtc0 + 1'000'000, 2, 475000000, 85000000, 0), kUtc0);
        w.frame(24, gpsRaw(kUtc0 + 2'000'000, 3, 475000000, 85000000, 0), kUtc0, 1, false, 2);
        auto log = readTlogGps(span(w.bytes()), QStringLiteral("n.tlog"));
        QVERIFY(log);
        QCOMPARE(log->message, QByteArray("GPS_RAW_INT"));
        QCOMPARE(log->system, 2);
        QCOMPARE(log->fixes.size(), size_t(1));
        TlogGpsOptions one;
        one.system = 1;
        log = readTlogGps(span(w.bytes()), QStringLiteral("n.tlog"), one);
        QVERIFY(!log);
        QVERIFY2(log.error().toString().contains(QStringLiteral("fix_type < 3 throughout")),
            qPrintable(log.error().toString()));
        TlogGpsOptions bad;
        bad.message = "ATTITUDE";
        QVERIFY(!readTlogGps(span(w.bytes()), QStringLiteral("n.tlog"), bad));
    }

    void notATelemetryLog()
    {
        QVERIFY(!readTlogGps(span(QByteArray("hello, world\n")), QStringLiteral("x.tlog")));
        const QString path = write(QStringLiteral("text.tlog"), QByteArray("not a log at all"));
        const auto track = readTrack(path, InputRole::Truth);
        QVERIFY(!track);
        QVERIFY(track.error().toString().contains(QStringLiteral("not a MAVLink telemetry log")));
        QVERIFY(!readTrack(write(QStringLiteral("empty.tlog"), QByteArray()), InputRole::Truth));
    }

    void cutAnywhere()
    {
        // Every cut of the small log and many of the sample: fixes before the cut, never more.
        for (const int version : { 1, 2 }) {
            const QByteArray bytes = smallLog(version).bytes();
            for (qsizetype cut = 1; cut < bytes.size(); ++cut) {
                const auto log = readTlogGps(span(bytes, cut), QStringLiteral("cut.tlog"));
                if (!log)
                    QVERIFY(!log.error().toString().contains(QLatin1Char('\n')));
                else
                    QVERIFY(log->fixes.size() <= 3);
            }
        }
        const QByteArray sample = readAll(dataFile(QStringLiteral("synthetic-flight.tlog")));
        const auto whole = readTlogGps(span(sample), QStringLiteral("s.tlog"));
        QVERIFY(whole);
        for (qsizetype cut = 300; cut < sample.size(); cut += 397) {
            const auto log = readTlogGps(span(sample, cut), QStringLiteral("s.tlog"));
            QVERIFY2(log, qPrintable(QString::number(cut) + (log ? QString() : log.error().toString())));
            for (const GeoFix &f : log->fixes)
                QVERIFY(f.sourceLine < cut);
            // The fixes before the cut are the whole file's.
            for (size_t i = 0; i < log->fixes.size(); ++i)
                QCOMPARE(log->fixes[i].t, whole->fixes[i].t);
        }
    }

    void damagedBytes()
    {
        // A damaged payload byte, length byte or magic: that record alone is lost.
        const QByteArray good = smallLog(2).bytes();
        const qsizetype second = good.indexOf(QByteArray("\xfd", 1), 30) - 8; // a GLOBAL_POSITION_INT record
        for (const int at : { 8, 9, 12, 15, 20, 30 }) {
            QByteArray bytes = good;
            bytes[second + at] = char(bytes[second + at] ^ 0x5a);
            const auto log = readTlogGps(span(bytes), QStringLiteral("d.tlog"));
            QVERIFY2(log, qPrintable(log ? QString() : log.error().toString()));
            QCOMPARE(log->fixes.size(), size_t(2));
            QCOMPARE(log->fixes[0].t, TimeNs(kUtc0 + 1'000'000) * 1000);
            QVERIFY(!log->summary.warnings.isEmpty());
        }
        // Many wrong CRCs: one warning with the count.
        TlogWriter w = smallLog(1);
        QByteArray bytes = w.bytes();
        for (qsizetype i = bytes.indexOf('\xfe') + 10; i < bytes.size(); i += 40)
            bytes[i] = char(bytes[i] ^ 1);
        const auto log = readTlogGps(span(bytes), QStringLiteral("d.tlog"));
        if (log)
            QVERIFY(log->summary.warnings.size() <= 3);
    }

    void randomDamage()
    {
        QRandomGenerator rng(32);
        const QByteArray sample = readAll(dataFile(QStringLiteral("synthetic-flight.tlog")));
        for (int round = 0; round < 200; ++round) {
            QByteArray bytes = sample;
            for (int k = 0; k < 1 + round % 20; ++k)
                bytes[rng.bounded(int(bytes.size()))] = char(rng.bounded(256));
            const auto log = readTlogGps(span(bytes), QStringLiteral("r.tlog"));
            if (!log) {
                QVERIFY(!log.error().toString().contains(QLatin1Char('\n')));
                continue;
            }
            for (const GeoFix &f : log->fixes)
                QVERIFY(std::isfinite(f.lat) && f.sourceLine >= 0 && f.sourceLine < bytes.size());
            for (const QString &w : log->summary.warnings)
                QVERIFY(!w.contains(QLatin1Char('\n')));
            QVERIFY(log->summary.warnings.size() <= 3);
        }
        // Hostile: all 0xFE or 0xFD, all zero.
        for (const char c : { '\xfe', '\xfd', '\0' })
            QVERIFY(!readTlogGps(span(QByteArray(100'000, c)), QStringLiteral("h.tlog")));
    }
};

QTEST_GUILESS_MAIN(TestTlogReader)
#include "tst_tlogreader.moc"
