#include "data/alignment.h"

#include <QTest>

using namespace skytrace;

namespace {
TimeNs ms(qint64 v) { return v * kNsPerMs; }
// Truth at 10 Hz from t = 1000 ms: x = t[s] * 10, y = -t[s] (linear, so interpolation is exact).
std::vector<LocalSample> linearTruth()
{
    std::vector<LocalSample> truth;
    for (int i = 0; i <= 20; ++i) {
        const double s = 1.0 + 0.1 * i;
        truth.push_back({ ms(1000 + 100 * i), Eigen::Vector2d(10 * s, -s) });
    }
    // A gap of 0.8 s after 3.0 s: next samples at 3.8, 3.9.
    truth.push_back({ ms(3800), Eigen::Vector2d(38, -3.8) });
    truth.push_back({ ms(3900), Eigen::Vector2d(39, -3.9) });
    return truth;
}
std::vector<LocalSample> estimatesAt(std::initializer_list<qint64> times)
{
    std::vector<LocalSample> e;
    for (qint64 t : times)
        e.push_back({ ms(t), Eigen::Vector2d(0, 0) });
    return e;
}
} // namespace

class TestAlignment : public QObject
{
    Q_OBJECT
private slots:
    void exactMode()
    {
        AlignmentSettings s;
        s.mode = AlignmentMode::Exact;
        // 1200 exact; 1300.4 ms within 0.5 ms -> paired; 1450 no; 500 outside; 4000 outside.
        std::vector<LocalSample> est = estimatesAt({ 500, 1200, 1450, 4000 });
        est.insert(est.begin() + 2, LocalSample { ms(1300) + 400'000, Eigen::Vector2d::Zero() });
        const AlignmentResult r = alignEstimatesToTruth(linearTruth(), est, s);
        QCOMPARE(int(r.pairs.size()), 2);
        QCOMPARE(r.pairs[0].estimateIndex, 1);
        QCOMPARE(r.pairs[0].truth.x(), 12.0);
        QCOMPARE(r.pairs[1].truth.x(), 13.0);
        QCOMPARE(r.unpaired, 3);
        QCOMPARE(r.outsideTruthSpan, 2);
    }

    // Huge settings saturate instead of wrapping: llround(1e300 * 1e9) returned INT64_MIN, so a
    // tolerance of 1e300 s paired nothing and max_gap_s 1e11 dropped every interpolated pair.
    void hugeSettingsSaturate()
    {
        const std::vector<LocalSample> est = estimatesAt({ 1240, 1260, 3400 });
        AlignmentSettings nearest;
        nearest.mode = AlignmentMode::Nearest;
        nearest.toleranceS = 1e300;
        QCOMPARE(int(alignEstimatesToTruth(linearTruth(), est, nearest).pairs.size()), 3);
        AlignmentSettings interpolate;
        interpolate.maxGapS = 1e11;
        QCOMPARE(int(alignEstimatesToTruth(linearTruth(), est, interpolate).pairs.size()), 3);
        // An offset beyond int64 nanoseconds leaves everything unpaired (and outside the truth span).
        for (const double offset : { 9e9, 1e300, -1e300 }) {
            AlignmentSettings shifted;
            shifted.offsetS = offset;
            const AlignmentResult r = alignEstimatesToTruth(linearTruth(), est, shifted);
            QVERIFY(r.pairs.empty());
            QCOMPARE(r.unpaired, 3);
            QCOMPARE(r.outsideTruthSpan, 3);
        }
    }

    void nearestMode()
    {
        AlignmentSettings s;
        s.mode = AlignmentMode::Nearest;
        s.toleranceS = 0.05;
        // 1240 -> 1200 (40 ms); 1260 -> 1300 (40 ms); 1350 is 50 ms from both: within (inclusive), first
        // wins; 1460 is 40 ms from 1500; 1470 -> 30 ms; 1425 -> 25 ms from 1400; 3400 in the gap: 400 ms,
        // unpaired.
        const AlignmentResult r
            = alignEstimatesToTruth(linearTruth(), estimatesAt({ 1240, 1260, 1350, 1425, 3400 }), s);
        QCOMPARE(int(r.pairs.size()), 4);
        QCOMPARE(r.pairs[0].truth.x(), 12.0);
        QCOMPARE(r.pairs[1].truth.x(), 13.0);
        QCOMPARE(r.pairs[2].truth.x(), 13.0); // tie: the earlier sample wins
        QCOMPARE(r.pairs[3].truth.x(), 14.0);
        QCOMPARE(r.unpaired, 1);
        QCOMPARE(r.outsideTruthSpan, 0);
    }

    void interpolateMode()
    {
        AlignmentSettings s; // interpolate, max gap 0.5 s
        const AlignmentResult r
            = alignEstimatesToTruth(linearTruth(), estimatesAt({ 1234, 2999, 3000, 3500, 3850 }), s);
        QCOMPARE(int(r.pairs.size()), 4);
        QVERIFY(qFuzzyCompare(r.pairs[0].truth.x(), 12.34));
        QVERIFY(qFuzzyCompare(r.pairs[0].truth.y(), -1.234));
        QVERIFY(qFuzzyCompare(r.pairs[1].truth.x(), 29.99));
        QCOMPARE(r.pairs[2].truth.x(), 30.0);
        // 3500 falls in the 0.8 s gap (> max_gap 0.5): unpaired.
        QVERIFY(qFuzzyCompare(r.pairs[3].truth.x(), 38.5));
        QCOMPARE(r.unpaired, 1);
    }

    void offsetShiftsEstimates()
    {
        AlignmentSettings s;
        s.mode = AlignmentMode::Exact;
        s.offsetS = 0.25;
        const AlignmentResult r = alignEstimatesToTruth(linearTruth(), estimatesAt({ 1050, 1150 }), s);
        QCOMPARE(int(r.pairs.size()), 2);
        QCOMPARE(r.pairs[0].truth.x(), 13.0);
        QCOMPARE(r.pairs[0].t, ms(1300));
        QCOMPARE(r.pairs[1].truth.x(), 14.0);
    }

    void emptyInputs()
    {
        AlignmentSettings s;
        const AlignmentResult r = alignEstimatesToTruth({}, estimatesAt({ 1, 2 }), s);
        QCOMPARE(r.unpaired, 2);
        QCOMPARE(r.outsideTruthSpan, 2);
        QVERIFY(alignEstimatesToTruth(linearTruth(), {}, s).pairs.empty());
    }

    void modeNames()
    {
        for (auto m : { AlignmentMode::Exact, AlignmentMode::Nearest, AlignmentMode::Interpolate })
            QCOMPARE(parseAlignmentMode(alignmentModeName(m)), m);
        QVERIFY(!parseAlignmentMode(QStringLiteral("closest")));
    }
};

QTEST_GUILESS_MAIN(TestAlignment)
#include "tst_alignment.moc"
