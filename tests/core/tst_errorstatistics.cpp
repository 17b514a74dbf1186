#include "analysis/errorstatistics.h"

#include <QTest>

#include <cmath>
#include <limits>
#include <random>

using namespace skytrace;

class TestErrorStatistics : public QObject
{
    Q_OBJECT
private slots:
    void handComputed()
    {
        // 1..10: mean 5.5, sample var = n(n+1)/12 = 110/12, median 5.5, p90 = 1 + 0.9*9 = 9.1,
        // rmse = sqrt(385/10).
        std::vector<double> v { 7, 3, 10, 1, 9, 2, 8, 4, 6, 5 };
        const ErrorStatistics s = computeErrorStatistics(v);
        QCOMPARE(s.n, 10);
        QCOMPARE(s.min, 1.0);
        QCOMPARE(s.max, 10.0);
        QCOMPARE(s.mean, 5.5);
        QVERIFY(qFuzzyCompare(s.std, std::sqrt(110.0 / 12.0)));
        QCOMPARE(s.median, 5.5);
        QVERIFY(qFuzzyCompare(s.p90, 9.1));
        QVERIFY(qFuzzyCompare(s.rmse, std::sqrt(38.5)));
    }

    void oddCountAndNaN()
    {
        std::vector<double> v { 2, std::numeric_limits<double>::quiet_NaN(), 4, 9 };
        const ErrorStatistics s = computeErrorStatistics(v);
        QCOMPARE(s.n, 3);
        QCOMPARE(s.median, 4.0);
        QVERIFY(qFuzzyCompare(s.std, std::sqrt(13.0))); // mean 5, devs 9+1+16 = 26 / 2
    }

    void singleAndEmpty()
    {
        std::vector<double> one { 3.5 };
        const ErrorStatistics s = computeErrorStatistics(one);
        QCOMPARE(s.n, 1);
        QCOMPARE(s.std, 0.0);
        QCOMPARE(s.p90, 3.5);
        const ErrorStatistics e = computeErrorStatistics({});
        QCOMPARE(e.n, 0);
        QVERIFY(std::isnan(e.mean));
    }

    void largeSampleAgainstNaiveSums()
    {
        std::mt19937_64 rng(7);
        std::exponential_distribution<double> d(0.1);
        std::vector<double> v(5001);
        for (double &x : v)
            x = d(rng);
        long double sum = 0, sq = 0;
        for (double x : v)
            sum += x;
        const long double mean = sum / v.size();
        for (double x : v)
            sq += (x - mean) * (x - mean);
        const ErrorStatistics s = computeErrorStatistics(v);
        QVERIFY(std::abs(s.mean - double(mean)) < 1e-10);
        QVERIFY(std::abs(s.std - std::sqrt(double(sq / (v.size() - 1)))) < 1e-10);
        // Median of an odd count is the middle order statistic; p90 counts: 90 % of values are <= p90.
        std::vector<double> sorted = v;
        std::sort(sorted.begin(), sorted.end());
        QCOMPARE(s.median, sorted[2500]);
        QCOMPARE(s.p90, sorted[4500]);
    }

    void cdfSteps()
    {
        std::vector<double> v { 3, 1, 2, 2 };
        const EmpiricalCdf c = empiricalCdf(v);
        QCOMPARE(c.x, (std::vector<double> { 1, 2, 2, 3 }));
        const std::vector<double> expected { 0.25, 0.5, 0.75, 1.0 };
        for (std::size_t i = 0; i < expected.size(); ++i)
            QCOMPARE(c.f(i), expected[i]);
    }
};

QTEST_GUILESS_MAIN(TestErrorStatistics)
#include "tst_errorstatistics.moc"
