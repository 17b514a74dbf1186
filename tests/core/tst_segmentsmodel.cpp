// Tests of SegmentsModel: the model contract (QAbstractItemModelTester over resets and in-place
// updates), the columns derived from a result, edits through setData() with and without a handler,
// and the rejection of invalid input.

#include "tablemodels/segmentsmodel.h"

#include <QAbstractItemModelTester>
#include <QtTest>

using namespace skytrace;

namespace {

Segment makeSegment(const QString &name, double start, double end, SegmentModel model)
{
    Segment s;
    s.name = name;
    s.startS = start;
    s.endS = end;
    s.model = model;
    return s;
}

std::vector<Segment> threeSegments()
{
    return { makeSegment(QStringLiteral("take-off"), 0, 9.999, SegmentModel::Excluded),
        makeSegment(QStringLiteral("S1"), 10, 19.999, MotionModel::CT),
        makeSegment(QStringLiteral("S2"), 20, 30, MotionModel::CV) };
}

// A result with 31 points at t = 0..30 s, matching the segments above.
std::shared_ptr<AnalysisResult> resultFor(const std::vector<Segment> &segments)
{
    auto result = std::make_shared<AnalysisResult>();
    for (int i = 0; i <= 30; ++i) {
        PointResult p;
        p.k = i + 1;
        p.tS = i;
        result->points.push_back(p);
    }
    for (const Segment &seg : segments) {
        SegmentResult sr;
        sr.segment = seg;
        sr.model = seg.model;
        sr.firstPoint = int(seg.startS);
        sr.lastPoint = int(seg.endS);
        sr.n = sr.lastPoint - sr.firstPoint + 1;
        sr.q = { 0.25, 0.5, 0.01 };
        sr.r = { 40, 50 };
        sr.qFromData = sr.rFromData = true;
        result->segments.push_back(sr);
    }
    return result;
}

} // namespace

class TestSegmentsModel : public QObject
{
    Q_OBJECT

private slots:
    void passesModelTesterThroughChanges()
    {
        SegmentsModel model;
        QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
        auto segments = threeSegments();
        model.setAnalysis(segments, resultFor(segments));
        QCOMPARE(model.rowCount(), 3);
        QCOMPARE(model.columnCount(), int(SegmentsModel::ColumnCount));
        segments.pop_back();
        model.setAnalysis(segments, resultFor(segments)); // fewer rows: reset
        QCOMPARE(model.rowCount(), 2);
        model.setAnalysis(segments, nullptr); // same rows: in place, derived columns empty
        QCOMPARE(model.data(model.index(1, SegmentsModel::NColumn)).toString(), QString());
        model.setAnalysis({}, nullptr);
        QCOMPARE(model.rowCount(), 0);
    }

    void derivedColumnsComeFromTheResult()
    {
        SegmentsModel model;
        const auto segments = threeSegments();
        model.setAnalysis(segments, resultFor(segments));
        // S1 covers t = 10..19 → points 10..19 → k 11..20, n = 10.
        QCOMPARE(model.data(model.index(1, SegmentsModel::KRangeColumn)).toString(), QStringLiteral("11–20"));
        QCOMPARE(model.data(model.index(1, SegmentsModel::NColumn)).toInt(), 10);
        QCOMPARE(model.data(model.index(1, SegmentsModel::ModelColumn)).toString(), QStringLiteral("CT"));
        // CT shows q_ω; the values are the defaults used, marked as such.
        QCOMPARE(model.data(model.index(1, SegmentsModel::QColumn)).toString(),
            QStringLiteral("0.25, 0.5, 0.01 (data)"));
        QCOMPARE(model.data(model.index(2, SegmentsModel::QColumn)).toString(),
            QStringLiteral("0.25, 0.5 (data)"));
        QCOMPARE(
            model.data(model.index(2, SegmentsModel::RColumn)).toString(), QStringLiteral("40, 50 (data)"));
        // Editing shows the configured value: none.
        QCOMPARE(model.data(model.index(2, SegmentsModel::QColumn), Qt::EditRole).toString(), QString());
        // A stale result (segment times differ) leaves the derived columns empty rather than wrong.
        auto moved = segments;
        moved[2].startS = 21;
        model.setAnalysis(moved, resultFor(segments));
        QCOMPARE(model.data(model.index(2, SegmentsModel::NColumn)).toString(), QString());
    }

    void editsGoThroughTheHandler()
    {
        SegmentsModel model;
        const auto segments = threeSegments();
        model.setAnalysis(segments, resultFor(segments));
        int calls = 0;
        int receivedRow = -1;
        Segment received;
        model.setEditHandler([&](int row, const Segment &seg) {
            ++calls;
            receivedRow = row;
            received = seg;
            return true;
        });
        QVERIFY(model.setData(model.index(2, SegmentsModel::ModelColumn), QStringLiteral("ca")));
        QCOMPARE(calls, 1);
        QCOMPARE(receivedRow, 2);
        QCOMPARE(received.model, MotionModel::CA);
        QVERIFY(model.setData(model.index(2, SegmentsModel::QColumn), QStringLiteral("1.5; 2")));
        QVERIFY(received.q.has_value());
        QCOMPARE(received.q->qx, 1.5);
        QCOMPARE(received.q->qy, 2.0);
        QVERIFY(model.setData(model.index(2, SegmentsModel::RColumn), QStringLiteral("30 35")));
        QCOMPARE(received.r->rx, 30.0);
        QCOMPARE(received.r->ry, 35.0);
        // The model's own copy is untouched: the handler's owner updates it.
        QCOMPARE(model.segments()[2].model, MotionModel::CV);
    }

    void editsWithoutHandlerChangeTheCopy()
    {
        SegmentsModel model;
        model.setAnalysis(threeSegments(), nullptr);
        QSignalSpy changed(&model, &QAbstractItemModel::dataChanged);
        QVERIFY(model.setData(model.index(1, SegmentsModel::NameColumn), QStringLiteral("turn")));
        QCOMPARE(model.segments()[1].name, QStringLiteral("turn"));
        QCOMPARE(changed.size(), 1);
        QVERIFY(model.setData(model.index(1, SegmentsModel::EndColumn), 15.0));
        QCOMPARE(model.segments()[1].endS, 15.0);
    }

    void invalidEditsAreRejected_data()
    {
        QTest::addColumn<int>("column");
        QTest::addColumn<QVariant>("value");
        QTest::newRow("empty name") << int(SegmentsModel::NameColumn) << QVariant(QStringLiteral("  "));
        QTest::newRow("start after end") << int(SegmentsModel::StartColumn) << QVariant(25.0);
        QTest::newRow("end before start") << int(SegmentsModel::EndColumn) << QVariant(5.0);
        QTest::newRow("start not a number")
            << int(SegmentsModel::StartColumn) << QVariant(QStringLiteral("abc"));
        QTest::newRow("unknown model") << int(SegmentsModel::ModelColumn) << QVariant(QStringLiteral("IMM"));
        QTest::newRow("one q value") << int(SegmentsModel::QColumn) << QVariant(QStringLiteral("1"));
        QTest::newRow("negative q") << int(SegmentsModel::QColumn) << QVariant(QStringLiteral("1, -2"));
        QTest::newRow("three r values") << int(SegmentsModel::RColumn) << QVariant(QStringLiteral("1 2 3"));
        QTest::newRow("k not editable")
            << int(SegmentsModel::KRangeColumn) << QVariant(QStringLiteral("1–3"));
        QTest::newRow("n not editable") << int(SegmentsModel::NColumn) << QVariant(4);
    }

    void invalidEditsAreRejected()
    {
        QFETCH(int, column);
        QFETCH(QVariant, value);
        SegmentsModel model;
        const auto segments = threeSegments();
        model.setAnalysis(segments, nullptr);
        bool called = false;
        model.setEditHandler([&](int, const Segment &) { return called = true; });
        QVERIFY(!model.setData(model.index(1, column), value));
        QVERIFY(!called);
        QVERIFY(model.segments()[1] == segments[1]);
    }

    void emptyNoiseTextMeansDefault()
    {
        SegmentsModel model;
        auto segments = threeSegments();
        segments[2].q = ProcessNoise { 1, 2, 0.1 };
        model.setAnalysis(segments, nullptr);
        QVERIFY(model.setData(model.index(2, SegmentsModel::QColumn), QString()));
        QVERIFY(!model.segments()[2].q.has_value());
    }
};

QTEST_GUILESS_MAIN(TestSegmentsModel)
#include "tst_segmentsmodel.moc"
