// The IMM over {CV, CA, CT} (DESIGN §7 "imm") on a simulated flight: straight, a constant turn, straight
// again. The CT mode must dominate on the turn, and the combined track must beat the worst single model
// run over the same unsegmented flight.

#include "tracking/immfilter.h"
#include "tracking/segmentfilter.h"

#include <QTest>

#include <cmath>
#include <random>

using namespace skytrace;

namespace {

struct Flight
{
    std::vector<Measurement> meas;
    std::vector<Eigen::Vector2d> truth;
    std::vector<bool> turning;
};

// 60 s straight at 15 m/s, 40 s turning at 0.2 rad/s (3 m/s² centripetal), 60 s straight; ~1 Hz with
// jitter, σ = 5 m measurement noise, small velocity jitter. Positions integrated exactly per step.
Flight simulate(std::mt19937_64 &rng)
{
    std::normal_distribution<double> g(0, 1);
    std::uniform_real_distribution<double> dt(0.8, 1.2);
    Flight f;
    double t = 0, x = 0, y = 0, speed = 15, heading = 0.3;
    while (t < 160) {
        const bool turn = t >= 60 && t < 100;
        f.truth.emplace_back(x, y);
        f.turning.push_back(turn);
        f.meas.push_back({ t, Eigen::Vector2d(x + 5 * g(rng), y + 5 * g(rng)) });
        const double T = dt(rng), w = turn ? 0.2 : 0.0;
        if (w != 0) {
            x += speed / w * (std::sin(heading + w * T) - std::sin(heading));
            y -= speed / w * (std::cos(heading + w * T) - std::cos(heading));
        } else {
            x += speed * T * std::cos(heading);
            y += speed * T * std::sin(heading);
        }
        heading += w * T;
        speed += 0.05 * g(rng);
        t += T;
    }
    return f;
}

template<typename P>
double rmse(const std::vector<P> &est, const Flight &f)
{
    double sse = 0;
    for (std::size_t k = 0; k < est.size(); ++k)
        sse += (est[k].position() - f.truth[k]).squaredNorm();
    return std::sqrt(sse / double(est.size()));
}

} // namespace

class TestImm : public QObject
{
    Q_OBJECT
private slots:
    void turnIsRecognisedAndCombinedBeatsWorst()
    {
        ImmSettings settings;
        settings.r = { 25, 25 };
        settings.q = { ProcessNoise { 0.1, 0.1, 0.0 }, ProcessNoise { 0.1, 0.1, 0.0 },
            ProcessNoise { 0.1, 0.1, 1e-3 } };
        QVERIFY(!validate(settings));
        std::mt19937_64 rng(2718);
        double sumCt = 0, sumCtStraight = 0;
        int turnPoints = 0, ctLargest = 0, straightPoints = 0;
        double immSse = 0, worstSse = 0;
        std::array<double, kImmModes> singleSse {};
        std::vector<ImmPoint> imm;
        std::vector<FilterPoint> single;
        const int flights = 20;
        for (int run = 0; run < flights; ++run) {
            const Flight f = simulate(rng);
            runImm(f.meas, settings, imm);
            QCOMPARE(imm.size(), f.meas.size());
            QVERIFY(imm[0].position().isApprox(f.meas[0].z, 1e-14)); // mixture of three copies of z₀
            for (std::size_t k = 0; k < imm.size(); ++k) {
                const auto &mu = imm[k].modeProbability;
                QVERIFY(std::abs(mu[0] + mu[1] + mu[2] - 1) < 1e-12);
                // Skip the first 8 points of each stretch: the modes need a few measurements to tell.
                const bool settledTurn = f.turning[k] && k >= 8 && f.turning[k - 8];
                const bool settledStraight = !f.turning[k] && k >= 8 && !f.turning[k - 8];
                if (settledTurn) {
                    ++turnPoints;
                    sumCt += mu[2];
                    ctLargest += mu[2] > mu[0] && mu[2] > mu[1];
                } else if (settledStraight) {
                    ++straightPoints;
                    sumCtStraight += mu[2];
                }
            }
            const double immRmse = rmse(imm, f);
            immSse += immRmse * immRmse;
            double worst = 0;
            for (MotionModel m : { MotionModel::CV, MotionModel::CA, MotionModel::CT }) {
                FilterSettings s;
                s.model = m;
                s.noise = settings.noise;
                s.q = settings.q[int(m)];
                s.r = settings.r;
                runSegmentFilter(f.meas, s, single, nullptr);
                const double e = rmse(single, f);
                singleSse[int(m)] += e * e;
                worst = std::max(worst, e);
            }
            worstSse += worst * worst;
        }
        const double meanCt = sumCt / turnPoints;
        qInfo("IMM: mean P(CT) on the turn %.3f (largest at %d of %d points), on straight legs %.3f", meanCt,
            ctLargest, turnPoints, sumCtStraight / straightPoints);
        qInfo("RMSE over %d flights: IMM %.2f m; CV %.2f, CA %.2f, CT %.2f m; worst single per flight %.2f m",
            flights, std::sqrt(immSse / flights), std::sqrt(singleSse[0] / flights),
            std::sqrt(singleSse[1] / flights), std::sqrt(singleSse[2] / flights),
            std::sqrt(worstSse / flights));
        QVERIFY(meanCt > 0.6);
        QVERIFY(ctLargest >= 0.8 * turnPoints);
        QVERIFY(immSse < worstSse);
    }

    void validation()
    {
        ImmSettings s;
        QVERIFY(!validate(s));
        s.q[int(MotionModel::CT)].qOmega = 0;
        QCOMPARE(validate(s).value_or(QString()),
            QStringLiteral("imm (CT): q.omega must be a positive finite number, got 0"));
        s = ImmSettings {};
        s.pStay = 1.0;
        QCOMPARE(validate(s).value_or(QString()),
            QStringLiteral("imm: p_stay must lie strictly between 0 and 1, got 1"));
        s = ImmSettings {};
        s.init.sigmaA = -1;
        QCOMPARE(validate(s).value_or(QString()),
            QStringLiteral("imm (CA): init.sigma_a must be a positive finite number, got -1"));
    }

    void emptyInput()
    {
        std::vector<ImmPoint> out(3);
        runImm({}, ImmSettings {}, out);
        QVERIFY(out.empty());
    }
};

QTEST_GUILESS_MAIN(TestImm)
#include "tst_imm.moc"
