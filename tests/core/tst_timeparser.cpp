// TimeParser: every format against hand-computed nanosecond values (days counted from
// 1970-01-01 by hand: 2021-01-01 = day 18628, 2021-09-06 = day 18876).

#include "data/timeparser.h"

#include <QTest>

#include <limits>
#include <string>

using namespace skytrace;

Q_DECLARE_METATYPE(skytrace::TimeFormat)

namespace {

// 2021-09-06T02:47:58Z = 18876 * 86400 + 2*3600 + 47*60 + 58
constexpr qint64 kFlightS = 1630896478;

TimeParser makeParser(TimeFormat format, const QString &zone = QStringLiteral("UTC"), QDate date = {})
{
    TimeParser::Settings s;
    s.format = format;
    s.timezone = zone;
    s.date = date;
    auto p = TimeParser::create(s);
    if (!p)
        qFatal("cannot create parser: %s", qPrintable(p.error().toString()));
    return std::move(p).value();
}

} // namespace

class TestTimeParser : public QObject
{
    Q_OBJECT
private slots:
    void daysFromCivil()
    {
        QCOMPARE(TimeParser::daysFromCivil(1970, 1, 1), 0);
        QCOMPARE(TimeParser::daysFromCivil(2021, 1, 1), 18628);
        QCOMPARE(TimeParser::daysFromCivil(2021, 9, 6), 18876);
        QCOMPARE(TimeParser::daysFromCivil(1969, 12, 31), -1);
        // Against Qt's independent Julian day arithmetic over a wide range.
        for (QDate d(1900, 1, 1); d < QDate(2101, 1, 1); d = d.addDays(37))
            QCOMPARE(TimeParser::daysFromCivil(d.year(), unsigned(d.month()), unsigned(d.day())),
                d.toJulianDay() - 2440588);
    }

    void parse_data()
    {
        QTest::addColumn<TimeFormat>("format");
        QTest::addColumn<QString>("zone");
        QTest::addColumn<QDate>("date");
        QTest::addColumn<QString>("text");
        QTest::addColumn<qint64>("expected");
        const QString utc = QStringLiteral("UTC");
        const qint64 s = kFlightS * kNsPerSecond;
        QTest::newRow("iso Z ms") << TimeFormat::Iso << utc << QDate() << "2021-09-06T02:47:58.123Z"
                                  << qint64(1630896478123000000);
        QTest::newRow("iso epoch") << TimeFormat::Iso << utc << QDate() << "1970-01-01T00:00:00Z"
                                   << qint64(0);
        QTest::newRow("iso leap day") << TimeFormat::Iso << utc << QDate() << "2000-02-29T12:00:00Z"
                                      << qint64(951825600) * kNsPerSecond;
        QTest::newRow("iso +02:00") << TimeFormat::Iso << utc << QDate() << "2021-09-06T04:47:58.123+02:00"
                                    << s + 123000000;
        QTest::newRow("iso -0500") << TimeFormat::Iso << utc << QDate() << "2021-09-05T21:47:58.123-0500"
                                   << s + 123000000;
        QTest::newRow("iso -04:30 day wrap")
            << TimeFormat::Iso << utc << QDate() << "2021-09-05T22:17:58-04:30" << s;
        QTest::newRow("iso +05") << TimeFormat::Iso << utc << QDate() << "2021-09-06T07:47:58+05" << s;
        QTest::newRow("iso no zone = configured")
            << TimeFormat::Iso << QStringLiteral("+01:00") << QDate() << "2021-09-06T03:47:58" << s;
        QTest::newRow("iso zone beats configured")
            << TimeFormat::Iso << QStringLiteral("+01:00") << QDate() << "2021-09-06T02:47:58Z" << s;
        QTest::newRow("iso date only")
            << TimeFormat::Iso << utc << QDate() << "2021-09-06" << qint64(18876) * 86400 * kNsPerSecond;
        const char *fractions[]
            = { "1", "12", "123", "1234", "12345", "123456", "1234567", "12345678", "123456789" };
        const qint64 nanos[] = { 100000000, 120000000, 123000000, 123400000, 123450000, 123456000, 123456700,
            123456780, 123456789 };
        for (int i = 0; i < 9; ++i)
            QTest::addRow("fraction %d digits", i + 1)
                << TimeFormat::Iso << utc << QDate()
                << QStringLiteral("2021-09-06T02:47:58.%1Z").arg(QLatin1String(fractions[i])) << s + nanos[i];
        QTest::newRow("fraction 12 digits truncated")
            << TimeFormat::Iso << utc << QDate() << "2021-09-06T02:47:58.123456789999Z" << s + 123456789;
        QTest::newRow("datetime") << TimeFormat::DateTime << utc << QDate() << "2021-09-06 02:47:58.5"
                                  << s + 500000000;
        QTest::newRow("datetime Berlin summer") << TimeFormat::DateTime << QStringLiteral("Europe/Berlin")
                                                << QDate() << "2021-09-06 04:47:58" << s;
        QTest::newRow("datetime Berlin winter")
            << TimeFormat::DateTime << QStringLiteral("Europe/Berlin") << QDate() << "2021-01-15 13:00:00"
            << qint64(1610712000) * kNsPerSecond;
        QTest::newRow("datetime fixed +05:30")
            << TimeFormat::DateTime << QStringLiteral("+05:30") << QDate() << "2021-09-06 08:17:58" << s;
        QTest::newRow("datetime UTC-5")
            << TimeFormat::DateTime << QStringLiteral("UTC-5") << QDate() << "2021-09-05 21:47:58" << s;
        QTest::newRow("epoch s") << TimeFormat::EpochSeconds << utc << QDate() << "1630896478.123"
                                 << s + 123000000;
        QTest::newRow("epoch s 9 digits")
            << TimeFormat::EpochSeconds << utc << QDate() << "1630896478.123456789" << s + 123456789;
        QTest::newRow("epoch ms") << TimeFormat::EpochMillis << utc << QDate() << "1630896478123"
                                  << s + 123000000;
        QTest::newRow("epoch ms fraction")
            << TimeFormat::EpochMillis << utc << QDate() << "1630896478123.5" << s + 123500000;
        QTest::newRow("hms on date") << TimeFormat::Hms << utc << QDate(2021, 9, 6) << "02:47:58.123"
                                     << s + 123000000;
        QTest::newRow("hms on date Berlin")
            << TimeFormat::Hms << QStringLiteral("Europe/Berlin") << QDate(2021, 9, 6) << "04:47:58" << s;
        QTest::newRow("hms single-digit hour")
            << TimeFormat::Hms << utc << QDate(2021, 9, 6) << "2:47:58" << s;
        QTest::newRow("relative") << TimeFormat::Relative << utc << QDate() << "12.5" << qint64(12500000000);
        QTest::newRow("relative negative")
            << TimeFormat::Relative << utc << QDate() << "-0.25" << qint64(-250000000);
        QTest::newRow("relative on date") << TimeFormat::Relative << utc << QDate(2021, 9, 6) << "10078"
                                          << s; // 2*3600 + 47*60 + 58 s after 00:00
    }

    void parse()
    {
        QFETCH(TimeFormat, format);
        QFETCH(QString, zone);
        QFETCH(QDate, date);
        QFETCH(QString, text);
        QFETCH(qint64, expected);
        const TimeParser parser = makeParser(format, zone, date);
        const std::string bytes = text.toStdString();
        TimeNs t = 0;
        QVERIFY2(parser.parse(bytes, t), qPrintable(text));
        QCOMPARE(t, expected);
    }

    void garbage_data()
    {
        QTest::addColumn<TimeFormat>("format");
        QTest::addColumn<QString>("text");
        QTest::newRow("empty") << TimeFormat::Iso << "";
        QTest::newRow("word") << TimeFormat::Iso << "abc";
        QTest::newRow("month 13") << TimeFormat::Iso << "2021-13-01T00:00:00Z";
        QTest::newRow("feb 29 2021") << TimeFormat::Iso << "2021-02-29T00:00:00Z";
        QTest::newRow("hour 24") << TimeFormat::Iso << "2021-09-06T24:00:00Z";
        QTest::newRow("empty fraction") << TimeFormat::Iso << "2021-09-06T02:47:58.Z";
        QTest::newRow("bad zone") << TimeFormat::Iso << "2021-09-06T02:47:58+2";
        QTest::newRow("bad separator") << TimeFormat::Iso << "2021-09-06X02:47:58";
        QTest::newRow("trailing junk") << TimeFormat::Iso << "2021-09-06T02:47:58Zjunk";
        QTest::newRow("epoch word") << TimeFormat::EpochSeconds << "12a";
        QTest::newRow("epoch dot only") << TimeFormat::EpochSeconds << ".";
        QTest::newRow("epoch overflow") << TimeFormat::EpochSeconds << "99999999999999999999";
        QTest::newRow("hms minutes 60") << TimeFormat::Hms << "12:60:00";
        QTest::newRow("hms iso") << TimeFormat::Hms << "2021-09-06T02:47:58Z";
        QTest::newRow("relative iso") << TimeFormat::Relative << "2021-09-06";
    }

    void garbage()
    {
        QFETCH(TimeFormat, format);
        QFETCH(QString, text);
        const TimeParser parser = makeParser(format, QStringLiteral("UTC"), QDate(2021, 9, 6));
        TimeNs t = 0;
        QVERIFY(!parser.parse(text.toStdString(), t));
    }

    // Beyond 1677–2262 int64 nanoseconds overflow (undefined behaviour); the parser saturates so the
    // value lands outside the accepted window instead of wrapping to a plausible time.
    void outOfRange_data()
    {
        QTest::addColumn<TimeFormat>("format");
        QTest::addColumn<QDate>("date");
        QTest::addColumn<QString>("text");
        QTest::addColumn<qint64>("saturated"); // 0: in int64 but outside 1900–2099
        const qint64 max = std::numeric_limits<qint64>::max();
        const qint64 min = std::numeric_limits<qint64>::min();
        QTest::newRow("iso year 1000") << TimeFormat::Iso << QDate() << "1000-01-01T00:00:00Z" << min;
        QTest::newRow("iso year 1400 (wraps to 1985)")
            << TimeFormat::Iso << QDate() << "1400-06-01T00:00:00Z" << min;
        QTest::newRow("iso year 2600 (wraps to 2015)")
            << TimeFormat::Iso << QDate() << "2600-01-01T00:00:00Z" << max;
        QTest::newRow("iso year 9999") << TimeFormat::Iso << QDate() << "9999-12-31T23:59:59.999Z" << max;
        QTest::newRow("datetime year 2600 +14:00")
            << TimeFormat::DateTime << QDate() << "2600-01-01 00:00:00+14:00" << max;
        QTest::newRow("iso year 1899") << TimeFormat::Iso << QDate() << "1899-12-31T23:59:59Z" << qint64(0);
        QTest::newRow("iso year 2100") << TimeFormat::Iso << QDate() << "2100-01-01T00:00:00Z" << qint64(0);
        QTest::newRow("relative 9e9 s on a date")
            << TimeFormat::Relative << QDate(2021, 9, 6) << "9000000000" << max;
        QTest::newRow("relative -9.2e9 s on a date")
            << TimeFormat::Relative << QDate(2021, 9, 6) << "-9200000000" << qint64(0);
        QTest::newRow("hms on year 9000") << TimeFormat::Hms << QDate(9000, 1, 1) << "12:00:00" << max;
    }
    void outOfRange()
    {
        QFETCH(TimeFormat, format);
        QFETCH(QDate, date);
        QFETCH(QString, text);
        QFETCH(qint64, saturated);
        const TimeParser parser = makeParser(format, QStringLiteral("UTC"), date);
        TimeNs t = 0;
        QVERIFY(parser.parse(text.toStdString(), t));
        QVERIFY2(!isTimeInRange(t), qPrintable(QString::number(t)));
        if (saturated != 0)
            QCOMPARE(t, saturated);
    }

    void windowEdgesAreInRange()
    {
        const TimeParser parser = makeParser(TimeFormat::Iso);
        TimeNs first = 0, last = 0;
        QVERIFY(parser.parse("1900-01-01T00:00:00Z", first));
        QVERIFY(parser.parse("2099-12-31T23:59:59.999999999Z", last));
        QCOMPARE(first, kEarliestTimeNs);
        QCOMPARE(last, kLatestTimeNs - 1);
        QVERIFY(isTimeInRange(first) && isTimeInRange(last));
        // The widest difference inside the window and the largest offset still fit in int64.
        QVERIFY(double(kLatestTimeNs) - double(kEarliestTimeNs) + kMaxOffsetSeconds * 1e9 < 9.2e18);
    }

    void secondsToNsSaturates()
    {
        QCOMPARE(secondsToNs(1.5), qint64(1500000000));
        QCOMPARE(secondsToNs(-0.25), qint64(-250000000));
        QCOMPARE(secondsToNs(1e300), std::numeric_limits<qint64>::max());
        QCOMPARE(secondsToNs(1e11), std::numeric_limits<qint64>::max());
        QCOMPARE(secondsToNs(-1e300), std::numeric_limits<qint64>::min());
        QCOMPARE(secondsToNs(std::numeric_limits<double>::quiet_NaN()), qint64(0));
        QCOMPARE(secondsBetween(0, 1500000000), 1.5);
        const qint64 max = std::numeric_limits<qint64>::max();
        QCOMPARE(secondsBetween(-max, max), 2.0 * double(max) * 1e-9);
        QCOMPARE(saturatingAdd(max, 1), max);
        QCOMPARE(saturatingAdd(-max, -2), std::numeric_limits<qint64>::min());
    }

    void noFloatDriftAt1e9Seconds()
    {
        const TimeParser s = makeParser(TimeFormat::EpochSeconds);
        const TimeParser iso = makeParser(TimeFormat::Iso);
        for (int ms = 0; ms < 1000; ++ms) {
            const QString frac = QStringLiteral("%1").arg(ms, 3, 10, QLatin1Char('0'));
            const qint64 expected = kFlightS * kNsPerSecond + qint64(ms) * kNsPerMs;
            TimeNs a = 0, b = 0;
            QVERIFY(s.parse((QString::number(kFlightS) + QLatin1Char('.') + frac).toStdString(), a));
            QVERIFY(iso.parse(
                (QStringLiteral("2021-09-06T02:47:58.") + frac + QLatin1Char('Z')).toStdString(), b));
            QCOMPARE(a, expected);
            QCOMPARE(b, expected);
        }
    }

    void detect_data()
    {
        QTest::addColumn<QString>("samples"); // separated by |
        QTest::addColumn<int>("expected"); // -1 = none
        QTest::newRow("iso") << "2021-09-06T02:47:58Z|2021-09-06T02:47:59Z" << int(TimeFormat::Iso);
        QTest::newRow("datetime") << "2021-09-06 02:47:58|2021-09-06 02:47:59" << int(TimeFormat::DateTime);
        QTest::newRow("epoch s") << "1630896478.1|1630896478.2" << int(TimeFormat::EpochSeconds);
        QTest::newRow("epoch ms") << "1630896478100|1630896478200" << int(TimeFormat::EpochMillis);
        QTest::newRow("relative") << "0|0.1|0.2" << int(TimeFormat::Relative);
        QTest::newRow("hms") << "02:47:58.1|02:47:58.2" << int(TimeFormat::Hms);
        QTest::newRow("one bad of three")
            << "x|2021-09-06T02:47:58Z|2021-09-06T02:47:59Z" << int(TimeFormat::Iso);
        QTest::newRow("garbage") << "abc|def" << -1;
        QTest::newRow("empty") << "" << -1;
    }

    void detect()
    {
        QFETCH(QString, samples);
        QFETCH(int, expected);
        std::vector<std::string> bytes;
        for (const QString &s : samples.split(QLatin1Char('|'), Qt::SkipEmptyParts))
            bytes.push_back(s.toStdString());
        const std::vector<std::string_view> views(bytes.begin(), bytes.end());
        const auto format = TimeParser::detectFormat(views);
        QCOMPARE(format ? int(*format) : -1, expected);
    }

    void createErrors()
    {
        TimeParser::Settings s;
        s.timezone = QStringLiteral("Mars/Olympus_Mons");
        QVERIFY(!TimeParser::create(s));
        s.timezone = QStringLiteral("UTC");
        s.format = TimeFormat::Hms; // no date
        QVERIFY(!TimeParser::create(s));
        QCOMPARE(
            TimeParser::formatFromName(QStringLiteral("epoch_ms")), std::optional(TimeFormat::EpochMillis));
        QVERIFY(!TimeParser::formatFromName(QStringLiteral("julian")));
    }

    // A local time that the clocks skip (a daylight-saving gap) is refused, never shifted: before,
    // 02:30 in Europe/Berlin on 2024-03-31 came out as 02:30 UTC (+0, an hour off) and 02:30 in
    // America/New_York on 2024-03-10 five hours off. The minutes around the gap stay exact.
    void daylightSavingGap_data()
    {
        QTest::addColumn<QString>("zone");
        QTest::addColumn<TimeFormat>("format");
        QTest::addColumn<QDate>("date");
        QTest::addColumn<QString>("text");
        QTest::addColumn<bool>("inGap");
        QTest::addColumn<qint64>("utcSeconds"); // when not in the gap
        const QString berlin = QStringLiteral("Europe/Berlin");
        const QString newYork = QStringLiteral("America/New_York");
        const QString lordHowe = QStringLiteral("Australia/Lord_Howe");
        const qint64 b0 = 1711846800; // 2024-03-31T01:00:00Z, 02:00 CET = 03:00 CEST
        QTest::newRow("Berlin 01:59:59")
            << berlin << TimeFormat::Iso << QDate() << "2024-03-31T01:59:59" << false << b0 - 1;
        QTest::newRow("Berlin 02:00")
            << berlin << TimeFormat::Iso << QDate() << "2024-03-31T02:00:00" << true << qint64(0);
        QTest::newRow("Berlin 02:30")
            << berlin << TimeFormat::DateTime << QDate() << "2024-03-31 02:30:00.5" << true << qint64(0);
        QTest::newRow("Berlin 02:59:59")
            << berlin << TimeFormat::Iso << QDate() << "2024-03-31T02:59:59" << true << qint64(0);
        QTest::newRow("Berlin 03:00")
            << berlin << TimeFormat::Iso << QDate() << "2024-03-31T03:00:00" << false << b0;
        QTest::newRow("Berlin hms 02:15")
            << berlin << TimeFormat::Hms << QDate(2024, 3, 31) << "02:15:00" << true << qint64(0);
        QTest::newRow("Berlin 02:30 with its own offset")
            << berlin << TimeFormat::Iso << QDate() << "2024-03-31T02:30:00+01:00" << false << b0 + 1800;
        QTest::newRow("New York 02:30")
            << newYork << TimeFormat::Iso << QDate() << "2024-03-10T02:30:00" << true << qint64(0);
        QTest::newRow("New York 03:00")
            << newYork << TimeFormat::Iso << QDate() << "2024-03-10T03:00:00" << false << qint64(1710054000);
        // Lord Howe moves its clocks by 30 minutes, 02:00 → 02:30 (UTC+10:30 → +11).
        QTest::newRow("Lord Howe 02:15")
            << lordHowe << TimeFormat::Iso << QDate() << "2024-10-06T02:15:00" << true << qint64(0);
        QTest::newRow("Lord Howe 02:45")
            << lordHowe << TimeFormat::Iso << QDate() << "2024-10-06T02:45:00" << false << qint64(1728143100);
        QTest::newRow("fixed offset has no gap") << QStringLiteral("+01:00") << TimeFormat::Iso << QDate()
                                                 << "2024-03-31T02:30:00" << false << b0 + 1800;
    }

    void daylightSavingGap()
    {
        QFETCH(QString, zone);
        QFETCH(TimeFormat, format);
        QFETCH(QDate, date);
        QFETCH(QString, text);
        QFETCH(bool, inGap);
        QFETCH(qint64, utcSeconds);
        TimeParser::Settings s;
        s.format = format;
        s.timezone = zone;
        s.date = date;
        auto p = TimeParser::create(s);
        QVERIFY2(p, qPrintable(p ? QString() : p.error().toString()));
        const std::string value = text.toStdString();
        TimeNs t = 0;
        for (int pass = 0; pass < 2; ++pass) { // the second from the offset cache
            QCOMPARE(p->parse(value, t), !inGap);
            QCOMPARE(p->isInDstGap(value), inGap);
            if (!inGap)
                QCOMPARE(t / kNsPerSecond, utcSeconds);
        }
    }

    void resolveAuto()
    {
        TimeParser::Settings s;
        auto p = TimeParser::create(s);
        QVERIFY(p);
        const std::vector<std::string_view> samples = { "1630896478123", "1630896478223" };
        QVERIFY(p->resolve(samples));
        QCOMPARE(p->format(), TimeFormat::EpochMillis);
        TimeNs t = 0;
        QVERIFY(p->parse("1630896478123", t));
        QCOMPARE(t, qint64(1630896478123000000));
        auto q = TimeParser::create(s);
        const std::vector<std::string_view> hms = { "02:47:58" };
        QVERIFY(!q->resolve(hms)); // times of day need a date
    }

    // hh:mm:ss on a configured date, read in file order: a flight 23:59:30 → 00:00:30 was 0 … 86,399.5 s
    // with its second half first (sorted); the times after midnight are on the next day.
    void timesOfDayRollOverMidnight_data()
    {
        QTest::addColumn<QString>("zone");
        QTest::addColumn<QString>("timeList"); // in file order, separated by blanks
        QTest::addColumn<QList<qint64>>("seconds"); // expected, from 2024-05-14T00:00:00 local
        QTest::addColumn<QList<int>>("days"); // sequenceDay() after each
        const QString utc = QStringLiteral("UTC");
        QTest::newRow("a minute across midnight")
            << utc << QStringLiteral("23:59:30 23:59:59.5 00:00:00 00:00:30")
            << QList<qint64> { 86370, 86399, 86400, 86430 } << QList<int> { 0, 0, 1, 1 };
        QTest::newRow("out of order within a day: no rollover")
            << utc << QStringLiteral("10:00:05 10:00:00 22:00:00") << QList<qint64> { 36005, 36000, 79200 }
            << QList<int> { 0, 0, 0 };
        // A row out of order across midnight goes back to its day; the day never goes below the date.
        QTest::newRow("a row late across midnight")
            << utc << QStringLiteral("23:59:58 00:00:01 23:59:59 00:00:02")
            << QList<qint64> { 86398, 86401, 86399, 86402 } << QList<int> { 0, 1, 0, 1 };
        QTest::newRow("starting after midnight, a time before it stays on the date")
            << utc << QStringLiteral("00:00:10 23:59:50") << QList<qint64> { 10, 86390 }
            << QList<int> { 0, 0 };
        // Rows at most 12 h apart tell a long log from rows out of order.
        QTest::newRow("two midnights")
            << utc << QStringLiteral("23:00:00 06:00:00 17:00:00 23:30:00 00:30:00")
            << QList<qint64> { 82800, 86400 + 21600, 86400 + 61200, 86400 + 84600, 2 * 86400 + 1800 }
            << QList<int> { 0, 1, 1, 1, 2 };
        // A zone: the next day's offset is the next day's (Berlin's clocks went forward on 2024-03-31
        // at 02:00; the date here is the day before).
        QTest::newRow("Berlin across midnight into the change")
            << QStringLiteral("Europe/Berlin") << QStringLiteral("23:59:00 03:00:00")
            << QList<qint64> { 86340 - 3600, 86400 + 3 * 3600 - 7200 } << QList<int> { 0, 1 };
    }

    void timesOfDayRollOverMidnight()
    {
        QFETCH(QString, zone);
        QFETCH(QString, timeList);
        QFETCH(QList<qint64>, seconds);
        QFETCH(QList<int>, days);
        const QStringList times = timeList.split(QLatin1Char(' '));
        QCOMPARE(times.size(), seconds.size());
        const bool berlin = zone != QLatin1String("UTC");
        const QDate date = berlin ? QDate(2024, 3, 30) : QDate(2024, 5, 14);
        TimeParser p = makeParser(TimeFormat::Hms, zone, date);
        const qint64 midnight = date.startOfDay(Qt::UTC).toSecsSinceEpoch();
        for (qsizetype i = 0; i < times.size(); ++i) {
            const std::string text = times[i].toStdString();
            TimeNs t = 0;
            QVERIFY2(p.parseInSequence(text, t), qPrintable(times[i]));
            QCOMPARE(p.sequenceDay(), days[i]);
            // Whole seconds, but for the one half second.
            QCOMPARE(t / kNsPerSecond, midnight + seconds[i]);
        }
        // parse() itself keeps to the date: it has no sequence.
        TimeNs t = 0;
        QVERIFY(p.parse(times.last().toStdString(), t));
        TimeNs first = 0;
        QVERIFY(makeParser(TimeFormat::Hms, zone, date).parseInSequence(times.last().toStdString(), first));
        QCOMPARE(t, first);
    }

    // Values that carry their date are not touched by the sequence.
    void sequenceKeepsDatedValues()
    {
        TimeParser p = makeParser(TimeFormat::Iso);
        TimeNs a = 0, b = 0;
        QVERIFY(p.parseInSequence("2021-09-06T23:59:59Z", a));
        QVERIFY(p.parseInSequence("2021-09-06T00:00:01Z", b));
        QCOMPARE(p.sequenceDay(), 0);
        QCOMPARE(a - b, (86400 - 2) * kNsPerSecond);
    }
};

QTEST_GUILESS_MAIN(TestTimeParser)
#include "tst_timeparser.moc"
