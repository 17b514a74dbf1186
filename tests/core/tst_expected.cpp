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
};

QTEST_GUILESS_MAIN(TestExpected)
#include "tst_expected.moc"
