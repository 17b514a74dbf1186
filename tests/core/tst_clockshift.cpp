// Clocks across zones (core/data/clockshift, issue #26): the whole-hour shift that makes two time
// spans overlap, and the zone that gives it, against spans and offsets worked out by hand.

#include "data/clockshift.h"

#include <QDateTime>
#include <QTest>
#include <QTimeZone>

using namespace skytrace;

namespace {

constexpr TimeNs kHour = 3600 * kNsPerSecond;
constexpr TimeNs kMinute = 60 * kNsPerSecond;

TimeNs utc(const char *iso)
{
    const QDateTime t = QDateTime::fromString(QLatin1String(iso), Qt::ISODate);
    if (!t.isValid())
        qFatal("bad time %s", iso);
    return t.toMSecsSinceEpoch() * kNsPerMs;
}

} // namespace

class TestClockShift : public QObject
{
    Q_OBJECT
private slots:
    void wholeHourShift_data()
    {
        QTest::addColumn<qint64>("aFirst");
        QTest::addColumn<qint64>("aLast");
        QTest::addColumn<qint64>("bFirst");
        QTest::addColumn<qint64>("bLast");
        QTest::addColumn<int>("expected"); // 0: none
        const TimeNs t = utc("2025-10-07T19:40:00Z");
        // A 20-minute log read 4 h early (US Eastern local time read as UTC), estimates inside it.
        QTest::newRow("4 h early") << t - 4 * kHour << t - 4 * kHour + 20 * kMinute << t + 2 * kMinute
                                   << t + 18 * kMinute << 4;
        QTest::newRow("4 h late") << t + 4 * kHour << t + 4 * kHour + 20 * kMinute << t + 2 * kMinute
                                  << t + 18 * kMinute << -4;
        QTest::newRow("overlapping already")
            << t << t + 20 * kMinute << t + 19 * kMinute << t + 40 * kMinute << 0;
        // 2 h 40 min apart: no whole-hour shift makes them overlap by more than an instant.
        QTest::newRow("not whole hours") << t << t + 20 * kMinute << t + 150 * kMinute + 10 * kMinute
                                         << t + 150 * kMinute + 30 * kMinute << 0;
        QTest::newRow("beyond 14 h") << t << t + 20 * kMinute << t + 20 * kHour
                                     << t + 20 * kHour + 10 * kMinute << 0;
        QTest::newRow("14 h") << t << t + 20 * kMinute << t + 14 * kHour << t + 14 * kHour + 10 * kMinute
                              << 14;
        // a is 3 h long, b 1 h two hours after it: +3, +4 and +5 h each cover b; the smallest wins.
        QTest::newRow("ties: the smallest shift")
            << t << t + 3 * kHour << t + 5 * kHour << t + 6 * kHour << 3;
        // Half of the shorter span is enough, less is not.
        QTest::newRow("half overlaps")
            << t << t + 20 * kMinute << t + 3 * kHour + 10 * kMinute << t + 3 * kHour + 30 * kMinute << 3;
        QTest::newRow("less than half")
            << t << t + 20 * kMinute << t + 3 * kHour + 11 * kMinute << t + 3 * kHour + 31 * kMinute << 0;
        QTest::newRow("one instant") << t << t << t + 5 * kHour - kNsPerSecond << t + 5 * kHour + kNsPerSecond
                                     << 5;
    }
    void wholeHourShift()
    {
        QFETCH(qint64, aFirst);
        QFETCH(qint64, aLast);
        QFETCH(qint64, bFirst);
        QFETCH(qint64, bLast);
        QFETCH(int, expected);
        const std::optional<int> shift = skytrace::wholeHourShift({ aFirst, aLast }, { bFirst, bLast });
        QCOMPARE(shift.value_or(0), expected);
        // Symmetric: b shifted the other way.
        QCOMPARE(skytrace::wholeHourShift({ bFirst, bLast }, { aFirst, aLast }).value_or(0), -expected);
    }

    void zoneOffsetAt()
    {
        // New York is UTC−4 in summer (EDT) and UTC−5 in winter (EST): the offset follows the date.
        QCOMPARE(skytrace::zoneOffsetAt(QStringLiteral("America/New_York"), utc("2025-10-07T19:42:20Z")),
            -4 * 3600);
        QCOMPARE(skytrace::zoneOffsetAt(QStringLiteral("America/New_York"), utc("2025-01-07T20:42:20Z")),
            -5 * 3600);
        // Around the change (2025-11-02 06:00 UTC = 02:00 EDT → 01:00 EST).
        QCOMPARE(skytrace::zoneOffsetAt(QStringLiteral("America/New_York"), utc("2025-11-02T05:30:00Z")),
            -4 * 3600);
        QCOMPARE(skytrace::zoneOffsetAt(QStringLiteral("America/New_York"), utc("2025-11-02T06:00:00Z")),
            -5 * 3600);
        QCOMPARE(skytrace::zoneOffsetAt(QStringLiteral("UTC"), utc("2025-10-07T19:42:20Z")), 0);
        QCOMPARE(
            skytrace::zoneOffsetAt(QStringLiteral("+05:30"), utc("2025-10-07T19:42:20Z")), 5 * 3600 + 1800);
        QVERIFY(!skytrace::zoneOffsetAt(QStringLiteral("Mars/Olympus_Mons"), 0));
    }

    void zoneForShift_data()
    {
        QTest::addColumn<QString>("zone"); // what the times were read in
        QTest::addColumn<int>("hours");
        QTest::addColumn<QString>("at");
        QTest::addColumn<QString>("preferred");
        QTest::addColumn<QString>("expected");
        // The AERPAW vehicle log read as UTC in October: 4 h early; New York has −4 h then.
        QTest::newRow("October, the testbed's zone") << "UTC" << 4 << "2025-10-07T15:42:20Z"
                                                     << "America/New_York"
                                                     << "America/New_York";
        // In January New York is −5 h: a 4 h shift is not New York's, a 5 h one is.
        QTest::newRow("January, 4 h") << "UTC" << 4 << "2025-01-07T15:42:20Z"
                                      << "America/New_York"
                                      << "-04:00";
        QTest::newRow("January, 5 h") << "UTC" << 5 << "2025-01-07T15:42:20Z"
                                      << "America/New_York"
                                      << "America/New_York";
        QTest::newRow("no preferred zone") << "UTC" << 4 << "2025-10-07T15:42:20Z"
                                           << ""
                                           << "-04:00";
        // UTC times read as New York's: 4 h late; shifting back needs UTC.
        QTest::newRow("back to UTC") << "America/New_York" << -4 << "2025-10-07T23:42:20Z"
                                     << ""
                                     << "UTC";
        QTest::newRow("east of UTC") << "+02:00" << -3 << "2025-10-07T15:42:20Z"
                                     << ""
                                     << "+05:00";
        QTest::newRow("unknown zone") << "Mars/Olympus_Mons" << 4 << "2025-10-07T15:42:20Z"
                                      << ""
                                      << "";
    }
    void zoneForShift()
    {
        QFETCH(QString, zone);
        QFETCH(int, hours);
        QFETCH(QString, at);
        QFETCH(QString, preferred);
        QFETCH(QString, expected);
        QCOMPARE(skytrace::zoneForShift(zone, hours, utc(at.toLatin1().constData()), preferred), expected);
    }
};

QTEST_GUILESS_MAIN(TestClockShift)
#include "tst_clockshift.moc"
