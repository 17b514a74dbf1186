// The nested IMM over {CV, CA, CT} (DESIGN §7 "imm") on a simulated flight: straight, a constant turn,
// straight again. The CT mode must dominate on the turn, and the combined track must beat the worst single
// model run over the same unsegmented flight.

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

// CV → CT → CA legs and back (30 s straight, 30 s turning at ±0.2 rad/s, 10 s accelerating at
// ±1.5 m/s², …) sampled at 1 Hz with σ = 5 m, the RF system's rate and a clean RF error. Positions
// integrated in 100 sub-steps per sample.
struct Leg
{
    int mode;
    double duration, omega, accel;
};

struct LegFlight
{
    std::vector<Measurement> meas;
    std::vector<int> mode; // int(MotionModel) of the leg each measurement lies in
};

enum class TurnRates
{
    Fixed, // ±0.2 rad/s, as the measurements of docs/imm.md before the fixed-rate turn modes
    Random, // |ω| ~ U(0.1, 0.4) rad/s, either direction, per turn leg
};

LegFlight simulateLegs(std::mt19937_64 &rng, TurnRates rates)
{
    std::normal_distribution<double> g(0, 1);
    std::uniform_real_distribution<double> u(0.1, 0.4);
    std::bernoulli_distribution coin(0.5);
    Leg legs[] = { { 0, 30, 0, 0 }, { 2, 30, 0.2, 0 }, { 1, 10, 0, 1.5 }, { 0, 30, 0, 0 }, { 2, 30, -0.2, 0 },
        { 1, 10, 0, -1.5 }, { 0, 20, 0, 0 } };
    if (rates == TurnRates::Random)
        for (Leg &leg : legs)
            if (leg.mode == 2)
                leg.omega = (coin(rng) ? 1.0 : -1.0) * u(rng);
    LegFlight f;
    double t = 0, x = 0, y = 0, v = 8, heading = 0.3;
    for (const Leg &leg : legs) {
        for (int k = 0; k < int(leg.duration); ++k) {
            f.meas.push_back({ t, Eigen::Vector2d(x + 5 * g(rng), y + 5 * g(rng)) });
            f.mode.push_back(leg.mode);
            for (int s = 0; s < 100; ++s) {
                const double T = 0.01;
                x += v * T * std::cos(heading);
                y += v * T * std::sin(heading);
                heading += leg.omega * T;
                v += leg.accel * T;
            }
            t += 1.0;
        }
    }
    return f;
}

struct Switching
{
    double meanDelay = 0; // s from a switch until the new mode's probability first exceeds 0.8
    double delayInto[kMotionModelCount] {};
    double meanTrue[kMotionModelCount] {}; // mean probability of the true mode, per true mode
};

// A switch the IMM never recognises counts as the whole leg.
Switching measureSwitching(const ImmSettings &settings, int flights, TurnRates rates = TurnRates::Random)
{
    std::mt19937_64 rng(4242);
    Switching out;
    int switches = 0, into[kMotionModelCount] {}, points[kMotionModelCount] {};
    std::vector<ImmPoint> imm;
    for (int run = 0; run < flights; ++run) {
        const LegFlight f = simulateLegs(rng, rates);
        runImm(f.meas, settings, imm);
        for (std::size_t k = 1; k < f.meas.size(); ++k) {
            const int m = f.mode[k];
            out.meanTrue[m] += imm[k].modeProbability[m];
            ++points[m];
            if (f.mode[k - 1] == m)
                continue;
            std::size_t j = k;
            while (j + 1 < f.meas.size() && f.mode[j + 1] == m && imm[j].modeProbability[m] <= 0.8)
                ++j;
            const double delay = f.meas[j].t - f.meas[k].t + (imm[j].modeProbability[m] > 0.8 ? 0.0 : 1.0);
            out.meanDelay += delay;
            out.delayInto[m] += delay;
            ++switches;
            ++into[m];
        }
    }
    out.meanDelay /= switches;
    for (int m = 0; m < kMotionModelCount; ++m) {
        out.delayInto[m] /= into[m];
        out.meanTrue[m] /= points[m];
    }
    return out;
}

} // namespace

class TestImm : public QObject
{
    Q_OBJECT
private slots:
    // The gated, R-adaptive IMM of the online strategy (issue #27): on the turn flight with a glitch
    // 150–400 m away at every 10th point and R starting 4× too large, it refuses at least 90 % of the
    // glitches and at most 5 % of the rest, and its error on the good points is within 40 % of the
    // ungated IMM's given the true R and no glitches; the output at k does not depend on later points
    // (causal).
    void gatedAdaptiveImmRefusesGlitchesAndIsCausal()
    {
        std::mt19937_64 rng(2027);
        const Flight f = simulate(rng);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        std::vector<Measurement> glitchy = f.meas;
        std::vector<bool> glitch(glitchy.size(), false);
        for (std::size_t k = 5; k < glitchy.size(); k += 10) {
            const double a = 2 * M_PI * u(rng), d = 150 + 250 * u(rng);
            glitchy[k].z = f.truth[k] + d * Eigen::Vector2d(std::cos(a), std::sin(a));
            glitch[k] = true;
        }
        ImmSettings plain;
        plain.r = { 25.0, 25.0 };
        std::vector<ImmPoint> reference, out;
        runImm(f.meas, plain, reference);
        ImmSettings online = plain;
        online.r = { 100.0, 100.0 };
        online.gating.enabled = true;
        online.gating.probability = 0.999;
        online.adaptiveR.enabled = true;
        online.adaptiveR.window = 60;
        runImm(glitchy, online, out);
        int glitches = 0, refusedGlitches = 0, good = 0, refusedGood = 0;
        double sseOnline = 0, sseReference = 0;
        for (std::size_t k = 0; k < out.size(); ++k) {
            if (glitch[k]) {
                ++glitches;
                refusedGlitches += out[k].gated;
                continue;
            }
            ++good;
            refusedGood += out[k].gated;
            sseOnline += (out[k].position() - f.truth[k]).squaredNorm();
            sseReference += (reference[k].position() - f.truth[k]).squaredNorm();
        }
        const double rmseOnline = std::sqrt(sseOnline / good), rmseReference = std::sqrt(sseReference / good);
        qInfo(
            "gated adaptive IMM: %d of %d glitches refused, %d of %d good points; RMSE %.2f m against %.2f m "
            "(ungated, true R, no glitches)",
            refusedGlitches, glitches, refusedGood, good, rmseOnline, rmseReference);
        QVERIFY(refusedGlitches >= 0.9 * glitches);
        QVERIFY(refusedGood <= 0.05 * good);
        QVERIFY(rmseOnline <= 1.4 * rmseReference);
        // Causal: change every point from 100 on; the outputs before it stay bit for bit.
        std::vector<Measurement> changed = glitchy;
        for (std::size_t k = 100; k < changed.size(); ++k)
            changed[k].z += Eigen::Vector2d(500.0, -300.0);
        std::vector<ImmPoint> other;
        runImm(changed, online, other);
        for (std::size_t k = 0; k < 100; ++k)
            QCOMPARE(other[k].position(), out[k].position());
    }

    void turnIsRecognisedAndCombinedBeatsWorst()
    {
        ImmSettings settings;
        settings.modeSet = ImmModeSet::Nested;
        settings.pStay = 0.95;
        settings.r = { 25, 25 };
        settings.q = { ProcessNoise { 0.1, 0.1, 0.0 }, ProcessNoise { 0.1, 0.1, 0.0 },
            ProcessNoise { 0.1, 0.1, 1e-3 } };
        QVERIFY(!validate(settings));
        std::mt19937_64 rng(2718);
        double sumCt = 0, sumCtStraight = 0;
        int turnPoints = 0, ctLargest = 0, straightPoints = 0;
        double immSse = 0, worstSse = 0;
        std::array<double, kMotionModelCount> singleSse {};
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

    // Switching on CV → CT → CA legs with the turn rates drawn from 0.1–0.4 rad/s in either direction
    // (equal to no mode's ω₀). The default FixedTurns IMM (CV, CT at ±0.3 rad/s, CA; docs/imm.md)
    // against the nested {CV, CA, CT} with its tuned q and with the earlier uniform q = 0.5: the issue
    // (#27) asks for P(true mode) > 0.8 within 5 s of a switch on average for CV and CT legs. The
    // nested IMM is also measured on the earlier flights with ±0.2 rad/s turns (docs/imm.md's 7.9 s).
    // The bounds are the measured values with a margin, so that a regression fails.
    void switching()
    {
        ImmSettings fixedTurns;
        fixedTurns.r = { 25, 25 };
        ImmSettings nested = fixedTurns;
        nested.modeSet = ImmModeSet::Nested;
        nested.q = defaultImmProcessNoise(ImmModeSet::Nested);
        nested.pStay = 0.95;
        ImmSettings uniform = nested;
        uniform.q = { ProcessNoise { 0.5, 0.5, 0.0 }, ProcessNoise { 0.5, 0.5, 0.0 },
            ProcessNoise { 0.5, 0.5, 0.001 } };
        const Switching a = measureSwitching(fixedTurns, 50), b = measureSwitching(nested, 50),
                        c = measureSwitching(uniform, 50), d = measureSwitching(nested, 50, TurnRates::Fixed);
        for (const auto &[name, s] : { std::pair { "FixedTurns (default)", a }, std::pair { "nested", b },
                 std::pair { "nested, uniform q 0.5", c }, std::pair { "nested, turns at ±0.2 rad/s", d } })
            qInfo("%s: mean delay to P(true) > 0.8: %.2f s (into CV %.1f, CA %.1f, CT %.1f); mean "
                  "P(true) CV %.2f, CA %.2f, CT %.2f",
                name, s.meanDelay, s.delayInto[0], s.delayInto[1], s.delayInto[2], s.meanTrue[0],
                s.meanTrue[1], s.meanTrue[2]);
        QVERIFY(a.delayInto[int(MotionModel::CV)] <= 5.0);
        QVERIFY(a.delayInto[int(MotionModel::CT)] <= 5.0);
        QVERIFY(a.delayInto[int(MotionModel::CA)] < 6.0);
        QVERIFY(a.meanDelay < b.meanDelay - 1.0);
        QVERIFY(a.meanTrue[0] > 0.8);
        QVERIFY(a.meanTrue[2] > 0.5);
        QVERIFY(a.meanTrue[1] > b.meanTrue[1]);
        // The nested IMM as before (docs/imm.md): 7.9 s on the ±0.2 rad/s flights.
        QVERIFY(d.meanDelay < c.meanDelay - 1.0);
        QVERIFY(d.meanDelay < 9.0);
    }

    // The grid of docs/imm.md over the FixedTurns mode set (slow; runs only with SKYTRACE_IMM_GRID=1):
    // one line per point, "grid" then ω₀ list, q_CV, q_turn, q_CA, p_stay, delays CV/CT/CA, mean.
    void grid()
    {
        if (qEnvironmentVariableIntValue("SKYTRACE_IMM_GRID") == 0)
            QSKIP("set SKYTRACE_IMM_GRID=1 to run the grid of docs/imm.md");
        const std::vector<std::vector<double>> rates { { 0.2 }, { 0.25 }, { 0.3 }, { 0.35 }, { 0.15, 0.3 } };
        for (const auto &w : rates)
            for (double qCv : { 0.001, 0.01 })
                for (double qTurn : { 0.001, 0.01, 0.1 })
                    for (double qCa : { 10.0, 30.0, 100.0 })
                        for (double pStay : { 0.95, 0.98, 0.99 }) {
                            ImmSettings s;
                            s.r = { 25, 25 };
                            s.turnRates = w;
                            s.q[int(MotionModel::CV)] = { qCv, qCv, 0 };
                            s.q[int(MotionModel::CT)] = { qTurn, qTurn, 1e-3 };
                            s.q[int(MotionModel::CA)] = { qCa, qCa, 0 };
                            s.pStay = pStay;
                            const Switching a = measureSwitching(s, 50);
                            QString ws;
                            for (double x : w)
                                ws += QString::number(x) + QLatin1Char('/');
                            qInfo("grid %s %g %g %g %g  %.2f %.2f %.2f  %.2f  P %.2f %.2f %.2f",
                                qPrintable(ws), qCv, qTurn, qCa, pStay, a.delayInto[0], a.delayInto[2],
                                a.delayInto[1], a.meanDelay, a.meanTrue[0], a.meanTrue[2], a.meanTrue[1]);
                        }
    }

    void validation()
    {
        ImmSettings s;
        QVERIFY(!validate(s));
        s.q[int(MotionModel::CT)].third = 0;
        QCOMPARE(validate(s).value_or(QString()),
            QStringLiteral("imm (CT): q.omega must be a positive finite number, got 0"));
        s = ImmSettings {};
        s.pStay = 1.0;
        QCOMPARE(validate(s).value_or(QString()),
            QStringLiteral("imm: p_stay must lie strictly between 0 and 1, got 1"));
        s = ImmSettings {};
        s.turnRates.clear();
        QCOMPARE(validate(s).value_or(QString()),
            QStringLiteral("imm: turn_rates must have 1 to 3 values, got 0"));
        s.turnRates = { 0.3, -0.1 };
        QCOMPARE(validate(s).value_or(QString()),
            QStringLiteral("imm: turn_rates must be positive finite numbers (rad/s), got -0.1"));
        s = ImmSettings {};
        s.caMode = false;
        QCOMPARE(validate(s).value_or(QString()),
            QStringLiteral("imm: without CA a speed change needs speed_changes"));
        s.speedChanges = { 1.0 };
        QVERIFY(!validate(s));
        s = ImmSettings {};
        s.init.sigmaA = -1;
        QCOMPARE(validate(s).value_or(QString()),
            QStringLiteral("imm (CA): init.sigma_a must be a positive finite number, got -1"));
    }

    // FixedTurns with every kind of mode (three turn rates, speed changes, CA): the probabilities of the
    // fixed-rate modes are reported as CT and CA and sum to 1 with CV's; a duplicate time (T = 0, no
    // switching) and a turn at exactly a mode's rate keep everything finite, and that turn is CT.
    void fixedTurnsReportsPerModel()
    {
        ImmSettings s;
        s.r = { 25, 25 };
        s.turnRates = { 0.1, 0.2, 0.3 };
        s.speedChanges = { 0.5, 1.0 };
        QVERIFY(!validate(s));
        std::vector<Measurement> m;
        double x = 0, y = 0, heading = 0, v = 10;
        for (int k = 0; k < 80; ++k) {
            m.push_back({ double(k), Eigen::Vector2d(x, y) });
            if (k == 40)
                m.push_back({ double(k), Eigen::Vector2d(x + 1, y - 1) }); // duplicate time
            const double w = k >= 20 ? 0.2 : 0.0;
            for (int i = 0; i < 100; ++i) {
                x += v * 0.01 * std::cos(heading);
                y += v * 0.01 * std::sin(heading);
                heading += w * 0.01;
            }
        }
        std::vector<ImmPoint> out;
        runImm(m, s, out);
        QCOMPARE(out.size(), m.size());
        for (const ImmPoint &p : out) {
            QVERIFY(p.state.allFinite() && p.covariance.allFinite());
            const auto &mu = p.modeProbability;
            QVERIFY(std::abs(mu[0] + mu[1] + mu[2] - 1) < 1e-12);
            QCOMPARE(mu[int(MotionModel::Singer)], 0.0);
        }
        QVERIFY(out.back().modeProbability[int(MotionModel::CT)] > 0.9);
        QVERIFY(std::abs(out.back().state(kOmega) - 0.2) < 0.02);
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
