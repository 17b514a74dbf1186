#include "util/expected.h"

#include <QTest>

using namespace skytrace;

class TestExpected : public QObject
{
    Q_OBJECT
private slots:
    void valueAndError()
    {
        Expected<int> ok(3);
        QVERIFY(ok.hasValue());
        QCOMPARE(ok.value(), 3);
        Expected<int> bad(makeError(QStringLiteral("no usable row"), QStringLiteral("gps.csv"), 12));
        QVERIFY(!bad);
        QCOMPARE(bad.error().toString(), QStringLiteral("gps.csv:12: no usable row"));
        QCOMPARE(makeError(QStringLiteral("x"), QStringLiteral("f")).toString(), QStringLiteral("f: x"));
        QCOMPARE(makeError(QStringLiteral("x")).toString(), QStringLiteral("x"));
    }

    // The stderr contract: whatever a file or a project value holds, toString() is one line of at
    // most kMaxMessageChars characters.
    void toStringIsOneBoundedLine_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("message");
        QTest::addColumn<QString>("expected"); // empty: only the bounds are checked
        QTest::newRow("newline in a cell") << "gps.csv"
                                           << "bad time: time \"12:00\n13:00\" does not parse"
                                           << "gps.csv:7: bad time: time \"12:00\\n13:00\" does not parse";
        QTest::newRow("cr, tab, escape, nul")
            << "a.csv" << QStringLiteral("x\r\t\x1b[2J") + QChar(0) + QLatin1String("y")
            << "a.csv:7: x\\r\\t\\x1b[2J\\x00y";
        QTest::newRow("line separator, DEL, C1")
            << "a.csv" << QStringLiteral("a") + QChar(0x2028) + QChar(0x7f) + QChar(0x85) + QLatin1String("b")
            << "a.csv:7: a\\u2028\\x7f\\x85b";
        QTest::newRow("newline and NUL in the path")
            << QStringLiteral("/tmp/a\nb") + QChar(0) + QLatin1String(".csv") << "file not found"
            << "/tmp/a\\nb\\x00.csv:7: file not found";
        QTest::newRow("umlauts and emoji stay")
            << QStringLiteral("ü.csv") << QStringLiteral("Zeit \"ä\" 🛩 ok")
            << QStringLiteral("ü.csv:7: Zeit \"ä\" 🛩 ok");
        QTest::newRow("1 MB message") << "a.csv" << QString(1 << 20, QLatin1Char('m')) << QString();
        QTest::newRow("1 MB of newlines") << "a.csv" << QString(1 << 20, QLatin1Char('\n')) << QString();
        QTest::newRow("long path") << QStringLiteral("/d/%1/flight.csv").arg(QString(5000, QLatin1Char('x')))
                                   << "file not found" << QString();
        QTest::newRow("emoji at the cut")
            << "a.csv" << QString(200, QLatin1Char('m')) + QString::fromUcs4(U"\U0001F6E9").repeated(200)
            << QString();
    }
    void toStringIsOneBoundedLine()
    {
        QFETCH(QString, file);
        QFETCH(QString, message);
        QFETCH(QString, expected);
        const QString line = makeError(message, file, 7).toString();
        if (!expected.isEmpty())
            QCOMPARE(line, expected);
        QVERIFY2(line.size() <= kMaxMessageChars, qPrintable(QString::number(line.size())));
        for (const QChar c : line)
            QVERIFY2(c.unicode() >= 0x20 && c.unicode() != 0x7f && c.unicode() != 0x2028,
                qPrintable(line.left(80)));
        QVERIFY(line.isValidUtf16()); // never a split surrogate pair
        if (file.endsWith(QLatin1String("flight.csv")))
            QVERIFY2(line.contains(QLatin1String("flight.csv:7: file not found")), qPrintable(line));
        if (message.size() > kMaxMessageChars)
            QVERIFY(line.endsWith(QChar(0x2026)));
    }

    void excerpts()
    {
        QCOMPARE(excerpt(QStringLiteral("  short  ")), QStringLiteral("short"));
        QCOMPARE(excerpt(QString(100, QLatin1Char('a'))), QString(39, QLatin1Char('a')) + QChar(0x2026));
        QCOMPARE(excerptList({ QStringLiteral("time"), QStringLiteral("lon") }), QStringLiteral("time, lon"));
        QStringList many;
        for (int i = 0; i < 1000000; ++i)
            many << QStringLiteral("c%1").arg(i);
        const QString list = excerptList(many);
        QVERIFY2(list.size() <= 160 + 30, qPrintable(list));
        QVERIFY(list.startsWith(QLatin1String("c0, c1, c2")));
        QVERIFY(list.endsWith(QLatin1String("more)")));
    }
};

QTEST_GUILESS_MAIN(TestExpected)
#include "tst_expected.moc"
