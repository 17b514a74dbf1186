// ArduPilot DataFlash: every GPS fix of a real log (pymavlink's tests/test.BIN, tests/data/dataflash/
// README.md) against an independent decoding of the same bytes (expected_fixes.py → *.fixes.csv)
// and against pymavlink's own dump of it; POS anchored on GPS; GPS time to UTC across leap seconds;
// logs built here byte by byte for what the sample lacks (instances in column I, FMTU/MULT, GWk 0);
// and broken files: cut anywhere, corrupt bytes, an FMT that lies about its length, no GPS, random damage.

#include "io/dataflashparser.h"
#include "io/dataflashreader.h"
#include "io/trackreader.h"

#include "testfiles.h"

#include <QDateTime>
#include <QFile>
#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <cstring>

using namespace skytrace;

namespace {

QString dataFile(const QString &name) { return QStringLiteral(SKYTRACE_TEST_DATA_DIR "/dataflash/") + name; }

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
    double lat = 0, lon = 0, alt = 0;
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
        out.push_back(
            { f[0].toLongLong(), f[1].toDouble(), f[2].toDouble(), f[3].toDouble(), f[4].toLongLong() });
    }
    return out;
}

TimeNs utcNs(const char *iso)
{
    return TimeNs(QDateTime::fromString(QString::fromLatin1(iso), Qt::ISODateWithMs).toMSecsSinceEpoch())
        * kNsPerMs;
}

// A DataFlash log written message by message (ArduPilot's LogStructure.h).
class DataflashWriter
{
public:
    DataflashWriter &fmt(quint8 type, quint8 length, const QByteArray &name, const QByteArray &format,
        const QByteArray &columns)
    {
        QByteArray b("\xa3\x95\x80", 3);
        b.append(char(type));
        b.append(char(length));
        b.append(name.leftJustified(4, '\0', true));
        b.append(format.leftJustified(16, '\0', true));
        b.append(columns.leftJustified(64, '\0', true));
        m_bytes.append(b);
        return *this;
    }
    DataflashWriter &message(quint8 type, const QByteArray &body)
    {
        m_bytes.append("\xa3\x95", 2);
        m_bytes.append(char(type));
        m_bytes.append(body);
        return *this;
    }
    QByteArray &bytes() { return m_bytes; }

private:
    QByteArray m_bytes;
};

template<typename T>
void put(QByteArray &b, T v)
{
    b.append(reinterpret_cast<const char *>(&v), sizeof v);
}

// ArduPilot 4.x's GPS (instance in column I), with Alt as a plain int32 in cm by FMTU/MULT instead of 'e'.
constexpr quint8 kGps = 130, kFmtu = 131, kMult = 132, kParm = 133;
const QByteArray kGpsFormat = "QBBIHBcLLiffffB";
const QByteArray kGpsColumns = "TimeUS,I,Status,GMS,GWk,NSats,HDop,Lat,Lng,Alt,Spd,GCrs,VZ,Yaw,U";
constexpr quint8 kGpsLength = 3 + 8 + 1 + 1 + 4 + 2 + 1 + 2 + 4 + 4 + 4 + 4 * 4 + 1;

QByteArray gpsBody(quint64 timeUs, quint8 instance, quint8 status, quint32 gms, quint16 gwk, qint32 lat,
    qint32 lng, qint32 altCm)
{
    QByteArray b;
    put(b, timeUs);
    put(b, instance);
    put(b, status);
    put(b, gms);
    put(b, gwk);
    put<quint8>(b, 12);
    put<qint16>(b, 77);
    put(b, lat);
    put(b, lng);
    put(b, altCm);
    for (int i = 0; i < 4; ++i)
        put(b, 0.5f);
    put<quint8>(b, 1);
    return b;
}

DataflashWriter modernLog()
{
    DataflashWriter w;
    w.fmt(128, 89, "FMT", "BBnNZ", "Type,Length,Name,Format,Columns");
    w.fmt(kMult, 3 + 8 + 1 + 8, "MULT", "Qbd", "TimeUS,Id,Mult");
    w.fmt(kFmtu, 3 + 8 + 1 + 16 + 16, "FMTU", "QBNN", "TimeUS,FmtType,UnitIds,MultIds");
    w.fmt(kGps, kGpsLength, "GPS", kGpsFormat, kGpsColumns);
    QByteArray mult;
    put<quint64>(mult, 1);
    put<qint8>(mult, 'B');
    put(mult, 1e-2);
    w.message(kMult, mult);
    QByteArray fmtu;
    put<quint64>(fmtu, 2);
    put<quint8>(fmtu, kGps);
    fmtu.append(QByteArray("s#-s-S-DUmnhnh-").leftJustified(16, '\0'));
    fmtu.append(QByteArray("F--C-0BGGB000--").leftJustified(16, '\0'));
    w.message(kFmtu, fmtu);
    return w;
}

// Week 2290 (2023-11-26 … 2023-12-02), 5 Hz, instance 0 without a fix, instance 1 with one.
constexpr quint16 kWeek = 2290;

} // namespace

class TestDataflashReader : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;

    QString write(const QString &name, const QByteArray &bytes)
    {
        return test::writeTestFile(m_dir, name, bytes);
    }

private slots:
    void gpsTimeToUtc_data()
    {
        QTest::addColumn<int>("week");
        QTest::addColumn<qint64>("ms");
        QTest::addColumn<QString>("utc");
        QTest::addColumn<int>("leap");
        // The GPS epoch; the sample's first fix (pymavlink's dump shows the same instant in local time
        // UTC+11 with its older 15 s offset); the 2017 leap second from both sides (GPS 17000 ms of week
        // 1930 is 23:59:60, which UTC milliseconds can only write as the next midnight).
        QTest::newRow("epoch") << 0 << qint64(0) << "1980-01-06T00:00:00.000Z" << 0;
        QTest::newRow("2005") << 1330 << qint64(0) << "2005-07-02T23:59:47.000Z" << 13;
        QTest::newRow("sample") << 1973 << qint64(6448000) << "2017-10-29T01:47:10.000Z" << 18;
        QTest::newRow("before leap") << 1930 << qint64(16000) << "2016-12-31T23:59:59.000Z" << 17;
        QTest::newRow("leap") << 1930 << qint64(18000) << "2017-01-01T00:00:00.000Z" << 18;
        QTest::newRow("after leap") << 1930 << qint64(19500) << "2017-01-01T00:00:01.500Z" << 18;
    }
    void gpsTimeToUtc()
    {
        QFETCH(int, week);
        QFETCH(qint64, ms);
        QFETCH(QString, utc);
        QFETCH(int, leap);
        QCOMPARE(gpsToUtcUs(week, ms) * 1000, utcNs(utc.toLatin1().constData()));
        QCOMPARE(gpsLeapSeconds(qint64(week) * 604800 + ms / 1000), leap);
    }

    void realLogMatchesAnIndependentDecoding()
    {
        const std::vector<ExpectedFix> expected
            = expectedFixes(dataFile(QStringLiteral("pymavlink-test.fixes.csv")));
        QCOMPARE(expected.size(), size_t(5));
        ReadReport report;
        const auto track = DataflashReader::readTrack(
            dataFile(QStringLiteral("pymavlink-test.bin")), InputRole::Truth, {}, &report);
        QVERIFY2(track, qPrintable(track ? QString() : track.error().toString()));
        QCOMPARE(track->fixes.size(), expected.size());
        for (size_t i = 0; i < expected.size(); ++i) {
            const GeoFix &f = track->fixes[i];
            QCOMPARE(f.t, expected[i].utcUs * 1000);
            QVERIFY(std::abs(f.lat - expected[i].lat) < 1e-10 && std::abs(f.lon - expected[i].lon) < 1e-10);
            QVERIFY(std::abs(f.alt - expected[i].alt) < 1e-9);
            QCOMPARE(f.sourceLine, expected[i].byte);
        }
        // pymavlink's dump of the same file (tests/test.BIN.py3.dumped): the first GPS message.
        QVERIFY(std::abs(track->fixes[0].lat - -35.3626277) < 1e-10);
        QVERIFY(std::abs(track->fixes[0].lon - 149.1653034) < 1e-10);
        QVERIFY(std::abs(track->fixes[0].alt - 588.82) < 1e-9);
        QCOMPARE(report.preset, QStringLiteral("dataflash"));
        QCOMPARE(report.timeAnchor, QStringLiteral("GWk/GMS of each fix, GPS−UTC 18 s"));
        // The 64 KiB sample ends inside a message.
        QVERIFY2(
            report.warnings.join(QLatin1Char('\n')).contains(QStringLiteral("the last message is cut off")),
            qPrintable(report.warnings.join(QLatin1Char('\n'))));
    }

    void frontDoor()
    {
        // The registry's row: .bin selects the reader; the format name reads the file whatever its name.
        const QString path = dataFile(QStringLiteral("pymavlink-test.bin"));
        QCOMPARE(*resolveInputFormat(path, QStringLiteral("auto")), QStringLiteral("dataflash"));
        const auto track = readTrack(path, InputRole::Truth);
        QVERIFY2(track, qPrintable(track ? QString() : track.error().toString()));
        QCOMPARE(track->fixes.size(), size_t(5));
        const QString renamed = write(QStringLiteral("00000042.BIN.log"), readAll(path));
        ReadOptions options;
        options.format = QStringLiteral("dataflash");
        QCOMPARE(readTrack(renamed, InputRole::Truth, options)->fixes.size(), size_t(5));
        QVERIFY(!readSensors(path));
    }

    void posAnchoredOnGps()
    {
        ReadReport report;
        DataflashGpsOptions pos;
        pos.message = "POS";
        const auto track
            = DataflashReader::readTrack(dataFile(QStringLiteral("pymavlink-test.bin")), pos, {}, &report);
        QVERIFY2(track, qPrintable(track ? QString() : track.error().toString()));
        // pymavlink's dump lists 23 POS; the first at TimeUS 81796345, −35.3626298 149.1653055 584.38 m.
        // Its UTC: TimeUS + (UTC − TimeUS of the first GPS fix: 2017-10-29T01:47:10Z at 81855471 µs).
        QCOMPARE(track->fixes.size(), size_t(23));
        QCOMPARE(track->fixes[0].t, (qint64(1509241630000000) - 81855471 + 81796345) * 1000);
        QVERIFY(std::abs(track->fixes[0].lat - -35.3626298) < 1e-10);
        QVERIFY(std::abs(track->fixes[0].lon - 149.1653055) < 1e-10);
        QVERIFY(std::abs(track->fixes[0].alt - 584.3800048828125) < 1e-9);
        QVERIFY2(report.timeAnchor.startsWith(QStringLiteral("TimeUS + 1509241548.144529 s")),
            qPrintable(report.timeAnchor));
    }

    void instancesUnitsAndMissingWeek()
    {
        DataflashWriter w = modernLog();
        for (int i = 0; i < 5; ++i) {
            const quint64 t = 10'000'000 + 200'000 * quint64(i);
            const quint32 gms = 345'600'000 + 200 * quint32(i); // Thursday 00:00 GPS
            w.message(kGps, gpsBody(t, 0, 1, gms, kWeek, 0, 0, 0));
            // The first fix of instance 1 has no GPS week yet: its time is TimeUS + the next fix's offset.
            w.message(kGps,
                gpsBody(t + 50, 1, 3 + quint8(i % 4), gms, i == 0 ? 0 : kWeek, -353626277 + i, 1491653034,
                    58882));
        }
        const QString path = write(QStringLiteral("modern.bin"), w.bytes());
        ReadReport report;
        const auto track = DataflashReader::readTrack(path, DataflashGpsOptions {}, {}, &report);
        QVERIFY2(track, qPrintable(track ? QString() : track.error().toString()));
        QCOMPARE(track->fixes.size(), size_t(5));
        // Week 2290 + 345600 s = 2023-11-30T00:00:00 GPS = 23:59:42 UTC the day before.
        QCOMPARE(track->fixes[1].t, utcNs("2023-11-29T23:59:42.200Z"));
        QCOMPARE(track->fixes[0].t, utcNs("2023-11-29T23:59:42.000Z"));
        QCOMPARE(track->fixes[0].lat, -353626277 * 1e-7);
        QCOMPARE(track->fixes[0].alt, 588.82); // int32 × MULT 'B' (1e-2)
        QVERIFY(report.timeAnchor.contains(QStringLiteral("where GWk is 0")));

        DataflashGpsOptions zero;
        zero.instance = 0;
        const auto none = DataflashReader::readTrack(path, zero, {});
        QVERIFY(!none);
        QVERIFY2(
            none.error().toString().startsWith(path
                + QStringLiteral(": the DataFlash log has no 3-D GPS fix with a GPS time in GPS instance 0")),
            qPrintable(none.error().toString()));
    }

    void truncatedAnywhere()
    {
        const QByteArray bytes = readAll(dataFile(QStringLiteral("pymavlink-test.bin")));
        const std::vector<ExpectedFix> expected
            = expectedFixes(dataFile(QStringLiteral("pymavlink-test.fixes.csv")));
        constexpr qint64 kGpsMessage = 46; // the sample's GPS FMT length
        int checked = 0;
        for (qsizetype cut = 1; cut < bytes.size(); cut += 331) {
            const auto log = readDataflashGps(span(bytes, cut), QStringLiteral("cut.bin"));
            size_t inside = 0;
            for (const ExpectedFix &e : expected)
                inside += e.byte + kGpsMessage <= cut;
            if (inside == 0) {
                QVERIFY(!log);
                QVERIFY(log.error().toString().startsWith(QStringLiteral("cut.bin: ")));
                continue;
            }
            QVERIFY2(log, qPrintable(log ? QString() : log.error().toString()));
            QCOMPARE(log->fixes.size(), inside);
            ++checked;
        }
        QVERIFY(checked > 10);
        const qint64 last = expected.back().byte;
        const auto log = readDataflashGps(span(bytes, last + 20), QStringLiteral("cut.bin"));
        QVERIFY(log);
        QVERIFY(log->summary.truncated);
        QCOMPARE(log->fixes.size(), expected.size() - 1);
        QVERIFY(log->summary.warnings.last().startsWith(
            QStringLiteral("byte %1: the last message is cut off (the file ends after 20 of its 46 bytes)")
                .arg(last)));
    }

    void corruptBytesAndLyingFmt()
    {
        DataflashWriter w = modernLog();
        // An FMT whose length does not match its format: refused, its messages are skipped as corrupt.
        w.fmt(kParm, 40, "PARM", "QNf", "TimeUS,Name,Value");
        const qsizetype lie = w.bytes().size() - 89;
        w.message(kGps, gpsBody(1'000'000, 0, 3, 100'000, kWeek, 1, 2, 3));
        QByteArray parm(28, 'P');
        w.message(kParm, parm);
        const qsizetype garbage = w.bytes().size();
        w.bytes().append(QByteArray("\xa3\x95\xff garbage \xa3\xa3\x95", 14));
        w.message(kGps, gpsBody(1'200'000, 0, 3, 100'200, kWeek, 4, 5, 6));
        const QString path = write(QStringLiteral("corrupt.bin"), w.bytes());
        ReadReport report;
        const auto track = DataflashReader::readTrack(path, DataflashGpsOptions {}, {}, &report);
        QVERIFY2(track, qPrintable(track ? QString() : track.error().toString()));
        QCOMPARE(track->fixes.size(), size_t(2));
        QCOMPARE(track->fixes[1].lat, 4e-7);
        const QString warnings = report.warnings.join(QLatin1Char('\n'));
        QVERIFY2(warnings.contains(
                     QStringLiteral("byte %1: the FMT of type %2 (PARM) is refused: it says 40 bytes, its "
                                    "format \"QNf\" makes 31")
                         .arg(lie)
                         .arg(kParm)),
            qPrintable(warnings));
        // The refused PARM message and the garbage after it are one run of 31 + 14 bytes.
        QVERIFY2(
            warnings.contains(QStringLiteral("byte %1: 45 bytes that start no known message were skipped")
                                  .arg(garbage - 31)),
            qPrintable(warnings));

        // Random bytes written over the real log, 300 times: a track or a one-line error, never a crash.
        const QByteArray real = readAll(dataFile(QStringLiteral("pymavlink-test.bin")));
        QRandomGenerator rng(32);
        int tracks = 0;
        for (int round = 0; round < 300; ++round) {
            QByteArray bytes = real;
            const int n = 1 + int(rng.bounded(40));
            for (int i = 0; i < n; ++i)
                bytes[qsizetype(rng.bounded(quint32(bytes.size())))] = char(rng.bounded(256));
            const auto log = readDataflashGps(span(bytes), QStringLiteral("r"));
            if (log) {
                ++tracks;
                for (const GeoFix &f : log->fixes)
                    QVERIFY(std::isfinite(f.lat) && std::isfinite(f.lon));
            } else {
                QVERIFY(!log.error().toString().contains(QLatin1Char('\n')));
            }
        }
        QVERIFY(tracks > 150);
    }

    void noGps()
    {
        DataflashWriter w;
        w.fmt(128, 89, "FMT", "BBnNZ", "Type,Length,Name,Format,Columns");
        w.fmt(kParm, 31, "PARM", "QNf", "TimeUS,Name,Value");
        QByteArray parm;
        put<quint64>(parm, 5);
        parm.append(QByteArray("BATT_MONITOR").leftJustified(16, '\0'));
        put(parm, 4.0f);
        w.message(kParm, parm);
        const QString path = write(QStringLiteral("nogps.bin"), w.bytes());
        const auto track = DataflashReader::readTrack(path, InputRole::Truth, {});
        QVERIFY(!track);
        QCOMPARE(track.error().toString(),
            path + QStringLiteral(": the DataFlash log has no GPS data (no GPS messages)"));
        QVERIFY(!DataflashReader::readSensors(path, {}));
    }

    void brokenFiles_data()
    {
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<QString>("error");
        QTest::newRow("empty") << QByteArray() << QStringLiteral("the file is empty");
        QTest::newRow("text") << QByteArray("time,lat,lon\n1,2,3\n")
                              << QStringLiteral("not an ArduPilot DataFlash log");
        QTest::newRow("ulog") << QByteArray("ULog\x01\x12\x35\x01\0\0\0\0\0\0\0\0", 16)
                              << QStringLiteral("not an ArduPilot DataFlash log");
        QTest::newRow("headers only")
            << QByteArray(3000, '\xa3') << QStringLiteral("not an ArduPilot DataFlash log");
        {
            // Zero-length and header-length formats and a GPS whose Lat is text: nothing to read, no hang.
            DataflashWriter w;
            w.fmt(140, 0, "ZERO", "", "")
                .fmt(141, 3, "HDR", "", "")
                .fmt(kGps, 3 + 8 + 4 + 4, "GPS", "QnI", "TimeUS,Lat,Lng");
            w.message(kGps, QByteArray(16, '\x01'));
            QTest::newRow("odd formats") << w.bytes() << QStringLiteral("no 3-D GPS fix");
        }
        {
            DataflashWriter w = modernLog();
            w.message(kGps, gpsBody(1, 0, 3, 0, 0, 1, 2, 3));
            QTest::newRow("no week") << w.bytes() << QStringLiteral("no 3-D GPS fix with a GPS time");
        }
    }
    void brokenFiles()
    {
        QFETCH(QByteArray, bytes);
        QFETCH(QString, error);
        const QString path = write(QStringLiteral("broken.bin"), bytes);
        const auto track = DataflashReader::readTrack(path, InputRole::Truth, {});
        QVERIFY(!track);
        const QString line = track.error().toString();
        QVERIFY2(line.startsWith(path + QStringLiteral(": ")) && line.contains(error), qPrintable(line));
    }
};

QTEST_GUILESS_MAIN(TestDataflashReader)
#include "tst_dataflashreader.moc"
