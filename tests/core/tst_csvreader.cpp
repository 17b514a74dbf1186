// CsvReader (the byte tokenizer) and CsvTrackReader (rows → fixes) on small in-memory files.
// Every tokenizer case runs with tiny block sizes too, so that records straddle block ends.

#include "io/csvreader.h"
#include "io/csvtrackreader.h"

#include <QBuffer>
#include <QDateTime>
#include <QTest>

#include <cmath>

using namespace skytrace;

namespace {

// "line:f1|f2\nline:f1|f2" with newlines inside fields written as \n.
QString tokenize(const QByteArray &data, qsizetype blockSize, char *delimiter, QString *error)
{
    QBuffer buffer;
    buffer.setData(data);
    buffer.open(QIODevice::ReadOnly);
    CsvReader csv(&buffer, blockSize);
    if (Status s = csv.start(); !s) {
        *error = s.error().toString();
        return {};
    }
    *delimiter = csv.delimiter();
    QStringList records;
    while (csv.next()) {
        QStringList fields;
        for (int i = 0; i < csv.size(); ++i)
            fields << QString::fromUtf8(csv.field(i).data(), qsizetype(csv.field(i).size()))
                          .replace(QLatin1Char('\n'), QLatin1String("\\n"));
        records << QString::number(csv.line()) + QLatin1Char(':') + fields.join(QLatin1Char('|'));
    }
    if (csv.error())
        *error = QStringLiteral("line %1: %2").arg(csv.error()->line).arg(csv.error()->message);
    return records.join(QLatin1Char('\n'));
}

// Options that let a test file have up to half of its rows bad (more than the default allows).
ReadOptions upToHalfBadRows()
{
    ReadOptions o;
    o.maxBadRowFraction = 0.5;
    return o;
}

Expected<Track> readCsv(const QByteArray &data, ReadReport *report = nullptr, const ReadOptions &options = {},
    InputRole role = InputRole::Truth)
{
    QBuffer buffer;
    buffer.setData(data);
    buffer.open(QIODevice::ReadOnly);
    return CsvTrackReader::readTrack(&buffer, QStringLiteral("mem.csv"), role, options, report);
}

} // namespace

class TestCsvReader : public QObject
{
    Q_OBJECT
private slots:
    void tokenizer_data()
    {
        QTest::addColumn<QByteArray>("data");
        QTest::addColumn<char>("delimiter");
        QTest::addColumn<QString>("expected");
        QTest::newRow("comma") << QByteArray("a,b,c\n1,2,3\n") << ',' << "1:a|b|c\n2:1|2|3";
        QTest::newRow("semicolon") << QByteArray("a;b;c\n1;2;3\n") << ';' << "1:a|b|c\n2:1|2|3";
        QTest::newRow("tab") << QByteArray("a\tb\tc\n1\t2\t3\n") << '\t' << "1:a|b|c\n2:1|2|3";
        QTest::newRow("pipe") << QByteArray("a|b|c\n1|2|3\n") << '|' << "1:a;b;c\n2:1;2;3";
        QTest::newRow("semicolon with decimal commas")
            << QByteArray("t;lat;lon\n0;47,5;-122,6\n1;47,6;-122,7\n") << ';'
            << "1:t|lat|lon\n2:0|47,5|-122,6\n3:1|47,6|-122,7";
        QTest::newRow("quoted delimiter") << QByteArray("name,x\n\"a,b\",1\n") << ',' << "1:name|x\n2:a,b|1";
        QTest::newRow("doubled quote")
            << QByteArray("name,x\n\"say \"\"hi\"\"\",1\n") << ',' << "1:name|x\n2:say \"hi\"|1";
        QTest::newRow("only doubled quotes") << QByteArray("n\n\"\"\"\"\n") << ',' << "1:n\n2:\"";
        QTest::newRow("quoted newline keeps line numbers")
            << QByteArray("n,x\n\"line1\nline2\",1\n3,4\n") << ',' << "1:n|x\n2:line1\\nline2|1\n4:3|4";
        QTest::newRow("quoted CRLF") << QByteArray("n,x\r\n\"a\r\nb\",1\r\n3,4\r\n") << ','
                                     << "1:n|x\n2:a\r\\nb|1\n4:3|4";
        QTest::newRow("empty quoted") << QByteArray("a,b\n\"\",2\n") << ',' << "1:a|b\n2:|2";
        QTest::newRow("BOM") << QByteArray("\xEF\xBB\xBF"
                                           "a,b\n1,2\n")
                             << ',' << "1:a|b\n2:1|2";
        QTest::newRow("CRLF") << QByteArray("a,b\r\n1,2\r\n") << ',' << "1:a|b\n2:1|2";
        QTest::newRow("CR only") << QByteArray("a,b\r1,2\r") << ',' << "1:a|b\n2:1|2";
        QTest::newRow("comments") << QByteArray("# exported 2021, by hand\na,b\n# another; line\n1,2\n")
                                  << ',' << "2:a|b\n4:1|2";
        QTest::newRow("blank lines") << QByteArray("a,b\n\n\r\n1,2\n\n") << ',' << "1:a|b\n4:1|2";
        QTest::newRow("no final newline") << QByteArray("a,b\n1,2") << ',' << "1:a|b\n2:1|2";
        QTest::newRow("empty cells") << QByteArray("a,b,c\n1,,3\n,,\n") << ',' << "1:a|b|c\n2:1||3\n3:||";
        QTest::newRow("trailing delimiter at eof") << QByteArray("a,b\n1,") << ',' << "1:a|b\n2:1|";
        QTest::newRow("ragged kept by tokenizer")
            << QByteArray("a,b,c\n1,2\n1,2,3,4\n") << ',' << "1:a|b|c\n2:1|2\n3:1|2|3|4";
        QTest::newRow("single column") << QByteArray("time\n1\n2\n") << ',' << "1:time\n2:1\n3:2";
        QTest::newRow("DJI-style spaces kept")
            << QByteArray("a, xSpeed(mph)\n1, 2.3\n") << ',' << "1:a| xSpeed(mph)\n2:1| 2.3";
    }

    void tokenizer()
    {
        QFETCH(QByteArray, data);
        QFETCH(char, delimiter);
        QFETCH(QString, expected);
        const bool pipe = delimiter == '|';
        for (qsizetype block : { qsizetype(4), qsizetype(5), qsizetype(13), qsizetype(1) << 20 }) {
            char detected = 0;
            QString error;
            QString got = tokenize(data, block, &detected, &error);
            if (pipe)
                got.replace(QLatin1Char('|'), QLatin1Char(';'));
            QVERIFY2(error.isEmpty(), qPrintable(error));
            QCOMPARE(detected, delimiter);
            QCOMPARE(got, expected);
        }
    }

    void unterminatedQuote()
    {
        char d = 0;
        QString error;
        tokenize(QByteArray("a,b\n1,2\n\"open,3\n4,5\n"), 1 << 20, &d, &error);
        QVERIFY2(error.startsWith(QLatin1String("line 3:")), qPrintable(error));
        QVERIFY(error.contains(QLatin1String("unterminated")));
    }

    void binaryRejected()
    {
        char d = 0;
        QString error;
        tokenize(QByteArray("a,b\n\x01\x02\x00\x03", 9), 1 << 20, &d, &error);
        QVERIFY2(error.contains(QLatin1String("binary")), qPrintable(error));
    }

    void detectDelimiter_data()
    {
        QTest::addColumn<QByteArray>("sample");
        QTest::addColumn<char>("expected");
        QTest::newRow("header decides over decimal commas") << QByteArray("a;b\n1,5;2,5\n") << ';';
        QTest::newRow("comment lines ignored") << QByteArray("# a;b;c;d\nx,y\n1,2\n") << ',';
        QTest::newRow("quoted delimiters ignored") << QByteArray("\"a;b;c\",d,e\n1,2,3\n") << ',';
        QTest::newRow("nothing → comma") << QByteArray("time\n1\n") << ',';
    }

    void detectDelimiter()
    {
        QFETCH(QByteArray, sample);
        QFETCH(char, expected);
        QCOMPARE(CsvReader::detectDelimiter(std::string_view(sample.constData(), size_t(sample.size()))),
            expected);
    }

    // Rows → fixes.

    void eachDelimiterReadsTheSameTrack_data()
    {
        QTest::addColumn<QByteArray>("data");
        QTest::newRow("comma") << QByteArray("time,lat,lon\n0,47.5,-122.5\n1.5,47.6,-122.6\n");
        QTest::newRow("semicolon, decimal comma")
            << QByteArray("time;lat;lon\n0;47,5;-122,5\n1,5;47,6;-122,6\n");
        QTest::newRow("tab") << QByteArray("time\tlat\tlon\n0\t47.5\t-122.5\n1.5\t47.6\t-122.6\n");
        QTest::newRow("pipe") << QByteArray("time|lat|lon\n0|47.5|-122.5\n1.5|47.6|-122.6\n");
        QTest::newRow("quoted cells, CRLF, BOM")
            << QByteArray("\xEF\xBB\xBF\"time\",\"lat\",\"lon\"\r\n\"0\",\"47.5\",\"-122.5\"\r\n"
                          "\"1.5\",\"47.6\",\"-122.6\"\r\n");
        QTest::newRow("comments and spaces")
            << QByteArray("# truth\ntime , lat , lon\n0, 47.5, -122.5\n# pause\n1.5, +47.6, -122.6\n");
    }

    void eachDelimiterReadsTheSameTrack()
    {
        QFETCH(QByteArray, data);
        ReadReport report;
        auto track = readCsv(data, &report);
        QVERIFY2(track, qPrintable(track ? QString() : track.error().toString()));
        QCOMPARE(track->fixes.size(), size_t(2));
        QCOMPARE(track->fixes[0].t, qint64(0));
        QCOMPARE(track->fixes[1].t, qint64(1500000000));
        QCOMPARE(track->fixes[0].lat, 47.5);
        QCOMPARE(track->fixes[1].lon, -122.6);
        QCOMPARE(report.rowsSkipped, 0);
        QCOMPARE(report.timeFormat, QStringLiteral("relative"));
    }

    // A per-point uncertainty must be a length: a negative sigma_m is a row problem, skipped and
    // said with file and line (an infinite one is already a bad number); an empty one is absent
    // (issue #14 item 8).
    void negativeUncertaintyIsARowProblem()
    {
        ReadReport report;
        auto track = readCsv(QByteArray("time,lat,lon,sigma_m\n0,47.5,-122.5,3.5\n1,47.5,-122.5,-3\n"
                                        "2,47.5,-122.5,-0.5\n3,47.5,-122.5,\n4,47.5,-122.5,0\n"),
            &report, upToHalfBadRows());
        QVERIFY2(track, qPrintable(track ? QString() : track.error().toString()));
        QCOMPARE(track->fixes.size(), size_t(3));
        QCOMPARE(track->fixes[0].sigma, 3.5);
        QVERIFY(std::isnan(track->fixes[1].sigma));
        QCOMPARE(track->fixes[2].sigma, 0.0);
        QCOMPARE(report.skippedByReason.value(QStringLiteral("bad uncertainty")), 2);
        QVERIFY2(report.messages.value(0).startsWith(QLatin1String("mem.csv:3: bad uncertainty")),
            qPrintable(report.messages.value(0)));
        QVERIFY(report.messages.value(1).startsWith(QLatin1String("mem.csv:4: bad uncertainty")));
    }

    void nanAndEmptyCells()
    {
        ReadReport report;
        auto track
            = readCsv(QByteArray("time,lat,lon,alt\n0,47.5,-122.5,NaN\n1,47.5,-122.5,\n2,47.5,-122.5,12.5\n"
                                 "3,nan,-122.5,1\n4,,-122.5,1\n"),
                &report, upToHalfBadRows());
        QVERIFY2(track, qPrintable(track ? QString() : track.error().toString()));
        QCOMPARE(track->fixes.size(), size_t(3));
        QVERIFY(std::isnan(track->fixes[0].alt));
        QVERIFY(std::isnan(track->fixes[1].alt));
        QCOMPARE(track->fixes[2].alt, 12.5);
        QCOMPARE(report.rowsSkipped, 2); // a missing lat skips the row
        QCOMPARE(report.skippedByReason.value(QStringLiteral("missing value")), 2);
        QVERIFY(report.messages.value(0).startsWith(QLatin1String("mem.csv:5: missing value")));
        QVERIFY(report.messages.value(1).startsWith(QLatin1String("mem.csv:6: missing value")));
    }

    // A row in a daylight-saving gap of the file's zone is skipped with a message saying so (and
    // the headless run warns about skipped rows); the rows around it keep their exact times.
    void daylightSavingGapRowIsSkipped()
    {
        ReadOptions options;
        options.timezone = QStringLiteral("Europe/Berlin");
        options.maxBadRowFraction = 0.5;
        ReadReport report;
        auto track = readCsv(QByteArray("time,lat,lon\n2024-03-31 01:59:00,47.5,-122.5\n"
                                        "2024-03-31 02:30:00,47.5,-122.5\n2024-03-31 03:01:00,47.5,-122.5\n"),
            &report, options);
        QVERIFY2(track, qPrintable(track ? QString() : track.error().toString()));
        QCOMPARE(track->fixes.size(), size_t(2));
        QCOMPARE(track->fixes[0].t, qint64(1711846740) * kNsPerSecond); // 00:59 UTC
        QCOMPARE(track->fixes[1].t, qint64(1711846860) * kNsPerSecond); // 01:01 UTC
        QCOMPARE(report.skippedByReason.value(QStringLiteral("local time in a daylight-saving gap")), 1);
        QVERIFY2(report.messages.value(0).startsWith(QLatin1String(
                     "mem.csv:3: local time in a daylight-saving gap: time \"2024-03-31 02:30:00\" does not "
                     "exist in Europe/Berlin")),
            qPrintable(report.messages.value(0)));
    }

    // Every row at the same instant left one sample and the run went on: now a file error.
    void allIdenticalTimestampsAreAnError()
    {
        QByteArray csv = "time,lat,lon\n";
        for (int i = 0; i < 50; ++i)
            csv += "2024-05-14T14:00:00Z,35.77," + QByteArray::number(-78.66 + i * 1e-5, 'f', 6) + "\n";
        auto track = readCsv(csv);
        QVERIFY(!track);
        QCOMPARE(track.error().toString(),
            QStringLiteral("mem.csv:2: all 50 rows have the same time; a track needs at least two different "
                           "times (is the time column the right one?)"));
        // Two different times are a (short) track; duplicates among them are dropped as before.
        auto two = readCsv("time,lat,lon\n0,35.77,-78.66\n0,35.77,-78.66\n1,35.77,-78.66\n");
        QVERIFY(two);
        QCOMPARE(two->fixes.size(), size_t(2));
    }

    void raggedRowReportedWithLine()
    {
        QByteArray data("time,lat,lon\n");
        for (int i = 0; i < 40; ++i)
            data += QByteArray::number(i) + ",47.5,-122.5\n";
        data += "\"40\nstill 40\",47.5\n"; // a quoted newline before: the ragged row starts on line 42
        data += "41,47.5,-122.5,9\n"; // line 44: one field too many
        data += "42,47.5,-122.5,\n"; // a trailing empty field is tolerated
        ReadReport report;
        auto track = readCsv(data, &report);
        QVERIFY2(track, qPrintable(track ? QString() : track.error().toString()));
        QCOMPARE(report.skippedByReason.value(QStringLiteral("ragged row")), 2);
        QCOMPARE(
            report.messages.value(0), QStringLiteral("mem.csv:42: ragged row: 2 fields, the header has 3"));
        QCOMPARE(
            report.messages.value(1), QStringLiteral("mem.csv:44: ragged row: 4 fields, the header has 3"));
        QCOMPARE(track->fixes.size(), size_t(41));
        QCOMPARE(track->fixes.back().sourceLine, 45);
    }

    void quotedNewlineKeepsSourceLines()
    {
        auto track = readCsv(QByteArray("time,lat,lon,note\n0,1,2,\"multi\nline\"\n1,1,2,x\n"));
        QVERIFY(track);
        QCOMPARE(track->fixes.size(), size_t(2));
        QCOMPARE(track->fixes[0].sourceLine, 2);
        QCOMPARE(track->fixes[1].sourceLine, 4);
    }

    // hh:mm:ss on a configured date across midnight: the flight 23:59:30 → 00:00:30 is one minute in
    // file order (it was sorted into 00:00:00 … 23:59:59.9, its second half first, and lasted a day),
    // with a note saying where the day changed.
    void timesOfDayAcrossMidnight()
    {
        QByteArray data("time,lat,lon\n");
        for (int i = 0; i <= 600; ++i) {
            const int tenths = (23 * 3600 + 59 * 60 + 30) * 10 + i; // 23:59:30.0 + i/10 s
            const int s = (tenths / 10) % 86400;
            data += QStringLiteral("%1:%2:%3.%4,35.77,%5\n")
                        .arg(s / 3600, 2, 10, QLatin1Char('0'))
                        .arg(s / 60 % 60, 2, 10, QLatin1Char('0'))
                        .arg(s % 60, 2, 10, QLatin1Char('0'))
                        .arg(tenths % 10)
                        .arg(-78.66 + i * 1e-6, 0, 'f', 6)
                        .toUtf8();
        }
        for (const char *format : { "hms", "auto" }) {
            ReadOptions options;
            options.timeFormat = QLatin1String(format);
            options.date = QDate(2024, 5, 14);
            ReadReport report;
            auto track = readCsv(data, &report, options);
            QVERIFY2(track, qPrintable(track ? QString() : track.error().toString()));
            QCOMPARE(track->fixes.size(), size_t(601));
            QVERIFY(!report.wasSorted);
            const qint64 start
                = QDateTime(QDate(2024, 5, 14), QTime(23, 59, 30), Qt::UTC).toMSecsSinceEpoch();
            QCOMPARE(track->fixes.front().t, start * kNsPerMs);
            QCOMPARE(track->fixes.back().t - track->fixes.front().t, 60 * kNsPerSecond);
            for (size_t i = 0; i < track->fixes.size(); ++i)
                QCOMPARE(track->fixes[i].sourceLine, qint64(i) + 2); // file order kept
            QCOMPARE(report.warnings,
                QStringList { QStringLiteral("mem.csv: the times of day pass midnight at line 302; the rows "
                                             "from there are taken as on the next day (2024-05-15)") });
        }
    }

    // One column for two roles read lat and lon from one column: refused with the column and both
    // roles, whether both were given or one was given and the other found by its name.
    void oneColumnForTwoRolesIsRefused_data()
    {
        QTest::addColumn<QString>("columns"); // role=column, …
        QTest::addColumn<QString>("expected");
        QTest::newRow("both given") << "lat=lat,lon=lat"
                                    << "mem.csv:1: column \"lat\" is given for both lat and lon; each role "
                                       "needs a column of its own";
        QTest::newRow("two spellings of one column")
            << "lat=lat,lon=LAT"
            << "mem.csv:1: column \"lat\" is given for both lat and lon; each role needs a column of its own";
        QTest::newRow("given for one, found for the other")
            << "lon=lat"
            << "mem.csv:1: column \"lat\" is given for lon but is the lat column (found by its name); each "
               "role needs a column of its own: map lat too";
        QTest::newRow("time and alt")
            << "alt=time"
            << "mem.csv:1: column \"time\" is given for alt but is the time column "
               "(found by its name); each role needs a column of its own: map time too";
        QTest::newRow("one role twice")
            << "lat=lat,Lat=lon"
            << "mem.csv:1: role lat is given twice (\"Lat\" and \"lat\"); give each "
               "role one column";
    }
    void oneColumnForTwoRolesIsRefused()
    {
        QFETCH(QString, columns);
        QFETCH(QString, expected);
        ReadOptions options;
        for (const QString &pair : columns.split(QLatin1Char(','))) {
            const QStringList kv = pair.split(QLatin1Char('='));
            options.columns.insert(kv.at(0), kv.at(1));
        }
        auto track = readCsv("time,lat,lon,x\n0,35.77,-78.66,1\n1,35.77,-78.66,2\n", nullptr, options);
        QVERIFY(!track);
        QCOMPARE(track.error().toString(), expected);
        // A column for a role and the detected columns for the others is fine.
        ReadOptions fine;
        fine.columns.insert(QStringLiteral("alt"), QStringLiteral("x"));
        QVERIFY(readCsv("time,lat,lon,x\n0,35.77,-78.66,1\n1,35.77,-78.66,2\n", nullptr, fine));
    }

    void largeFileAcrossBlocks()
    {
        // More than one 4 MiB block, with a quoted newline every 1000 rows.
        QByteArray data("time,lat,lon,note\n");
        const int rows = 150000;
        for (int i = 0; i < rows; ++i) {
            data += "2021-09-06T02:47:58." + QByteArray::number(i % 1000).rightJustified(3, '0') + 'Z';
            data += ',' + QByteArray::number(47.0 + i * 1e-6, 'f', 7) + ",-122.5,";
            data += i % 1000 == 0 ? "\"a\nb\"\n" : "some note text padding padding\n";
        }
        ReadReport report;
        auto track = readCsv(data, &report);
        QVERIFY(track);
        QCOMPARE(report.rowsRead, rows);
        // The timestamps repeat every 1000 rows: the first of each is kept.
        QCOMPARE(track->fixes.size(), size_t(1000));
        QCOMPARE(report.duplicatesDropped, rows - 1000);
        QVERIFY(report.wasSorted);
        QCOMPARE(track->fixes[1].sourceLine, 4); // row 0 (line 2) holds a quoted newline
    }
};

QTEST_GUILESS_MAIN(TestCsvReader)
#include "tst_csvreader.moc"
