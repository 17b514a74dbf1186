// χ² functions against closed forms and table values, and filter consistency (DESIGN §7): Monte Carlo
// NEES of every model under both noise conventions, on targets simulated with exactly the filter's
// assumptions, must lie inside the two-sided 95 % bounds of the averaged χ².
//
// Initialisation: the filter starts from s₀ = [z₀, 0, …], P₀ = diag(R, σ_v², …). That prior is exact
// when the simulated initial state is drawn from it: velocity ~ N(0, σ_v²), acceleration ~ N(0, σ_a²),
// ω ~ N(0, σ_ω²), and z₀ = p₀ + v₀ with v₀ ~ N(0, R) (then p₀ − z₀ ~ N(0, R)). So no steps are
// skipped for the linear models: NEES is χ²_n at every k, including k = 0. For CT the EKF's
// linearisation is only an approximation while the velocity is unknown (the ∂/∂ω column of F is
// proportional to the velocity estimate), so the first kCtWarmUp steps are not tested for CT, and the
// turn rate is drawn with σ_ω = 0.05 rad/s, q_ω = 1e-4 (filter set to match). At the default
// σ_ω = 0.3 rad/s the CT EKF is measurably overconfident — average NEES ≈ 3n around k = 4 and still
// ≈ 1.2–1.5 n at k = 20–40 in this simulation — which is the EKF's linearisation error on a strongly
// nonlinear problem, not a coding error (the same code is consistent once σ_ω·T is small).

#include "tracking/chisquare.h"
#include "tracking/consistency.h"
#include "tracking/segmentfilter.h"

#include <Eigen/Dense>
#include <QTest>

#include <cmath>
#include <random>

using namespace skytrace;
using Eigen::MatrixXd;
using Eigen::VectorXd;

Q_DECLARE_METATYPE(skytrace::MotionModel)
Q_DECLARE_METATYPE(skytrace::NoiseConvention)

namespace {

constexpr int kCtWarmUp = 5;

// Truth simulator on the model's own state, written independently of core/tracking.
class Simulator
{
public:
    Simulator(MotionModel model, NoiseConvention convention, const ProcessNoise &q)
        : m_model(model)
        , m_convention(convention)
        , m_q(q)
    { }

    int dim() const { return m_model == MotionModel::CV ? 4 : m_model == MotionModel::CA ? 6 : 5; }

    VectorXd step(const VectorXd &s, double T, std::mt19937_64 &rng) const
    {
        VectorXd next(dim());
        if (m_model == MotionModel::CT) {
            const double w = s(4), S = std::sin(w * T), C = std::cos(w * T);
            next << s(0) + (s(2) * S - s(3) * (1 - C)) / w, s(1) + (s(2) * (1 - C) + s(3) * S) / w,
                s(2) * C - s(3) * S, s(2) * S + s(3) * C, w;
        } else {
            next = s;
            next.head(2) += T * s.segment(2, 2);
            if (m_model == MotionModel::CA) {
                next.head(2) += 0.5 * T * T * s.segment(4, 2);
                next.segment(2, 2) += T * s.segment(4, 2);
            }
        }
        // Process noise drawn from Q(T) itself (through its eigen-decomposition: the discrete Q is
        // only positive semi-definite).
        const Eigen::SelfAdjointEigenSolver<MatrixXd> eig(Q(T));
        std::normal_distribution<double> g(0, 1);
        VectorXd w(dim());
        for (int i = 0; i < dim(); ++i)
            w(i) = std::sqrt(std::max(0.0, eig.eigenvalues()(i))) * g(rng);
        return next + eig.eigenvectors() * w;
    }

private:
    MatrixXd Q(double T) const
    {
        const bool cont = m_convention == NoiseConvention::Continuous;
        const int order = m_model == MotionModel::CA ? 3 : 2;
        MatrixXd block(order, order);
        if (order == 2 && cont)
            block << T * T * T / 3, T * T / 2, T * T / 2, T;
        else if (order == 2)
            block << T * T * T * T / 4, T * T * T / 2, T * T * T / 2, T * T;
        else if (cont)
            block << std::pow(T, 5) / 20, std::pow(T, 4) / 8, std::pow(T, 3) / 6, std::pow(T, 4) / 8,
                std::pow(T, 3) / 3, T * T / 2, std::pow(T, 3) / 6, T * T / 2, T;
        else
            block << std::pow(T, 4) / 4, std::pow(T, 3) / 2, T * T / 2, std::pow(T, 3) / 2, T * T, T,
                T * T / 2, T, 1;
        MatrixXd Q = MatrixXd::Zero(dim(), dim());
        const double qi[2] = { m_q.qx, m_q.qy };
        for (int i = 0; i < 2; ++i)
            for (int r = 0; r < order; ++r)
                for (int c = 0; c < order; ++c)
                    Q(i + 2 * r, i + 2 * c) = qi[i] * block(r, c);
        if (m_model == MotionModel::CT)
            Q(4, 4) = cont ? m_q.third * T : m_q.third * T * T;
        return Q;
    }

    MotionModel m_model;
    NoiseConvention m_convention;
    ProcessNoise m_q;
};

CommonState toCommon(MotionModel model, const VectorXd &s)
{
    CommonState c = CommonState::Zero();
    for (int i = 0; i < s.size(); ++i)
        c(model == MotionModel::CT && i == 4 ? kOmega : i) = s(i);
    return c;
}

// P(n, x) for integer n: 1 − e^{−x} Σ_{k<n} x^k/k! (the Poisson tail), summed in log space.
double integerLowerGamma(int n, double x)
{
    double sum = 0;
    for (int k = 0; k < n; ++k)
        sum += std::exp(-x + k * std::log(x) - std::lgamma(k + 1.0));
    return 1 - sum;
}

} // namespace

class TestConsistency : public QObject
{
    Q_OBJECT
private slots:
    void incompleteGamma()
    {
        for (double x : { 1e-3, 0.1, 0.5, 1.0, 2.0, 5.0, 10.0, 30.0 }) {
            QVERIFY(std::abs(regularizedLowerGamma(1.0, x) - (1 - std::exp(-x))) < 1e-14);
            QVERIFY(std::abs(regularizedLowerGamma(0.5, x) - std::erf(std::sqrt(x))) < 1e-13);
        }
        for (int n : { 2, 7, 50, 200 }) {
            for (double f : { 0.7, 0.95, 1.0, 1.05, 1.4 }) {
                const double x = f * n;
                QVERIFY2(std::abs(regularizedLowerGamma(n, x) - integerLowerGamma(n, x)) < 1e-11,
                    qPrintable(QStringLiteral("n=%1 x=%2").arg(n).arg(x)));
            }
        }
        QVERIFY(std::isnan(regularizedLowerGamma(0, 1)));
        QVERIFY(std::isnan(regularizedLowerGamma(1, -1)));
        QCOMPARE(chiSquareCdf(3, 0), 0.0);
    }

    void quantile_data()
    {
        QTest::addColumn<int>("dof");
        QTest::addColumn<double>("p");
        QTest::addColumn<double>("expected");
        QTest::addColumn<double>("tolerance");
        // Table values (Abramowitz & Stegun 26.8, NIST e-Handbook 1.3.6.7.4).
        QTest::newRow("chi2_2(0.99)") << 2 << 0.99 << 9.2103 << 1e-4;
        QTest::newRow("chi2_4(0.95)") << 4 << 0.95 << 9.4877 << 1e-4;
        QTest::newRow("chi2_1(0.95)") << 1 << 0.95 << 3.8415 << 1e-4;
        QTest::newRow("chi2_10(0.05)") << 10 << 0.05 << 3.9403 << 1e-4;
        QTest::newRow("chi2_3(0.5)") << 3 << 0.5 << 2.3660 << 1e-4;
        QTest::newRow("chi2_100(0.025)") << 100 << 0.025 << 74.222 << 1e-3;
        QTest::newRow("chi2_100(0.975)") << 100 << 0.975 << 129.561 << 1e-3;
        // 400 dof: Wilson–Hilferty, n(1 − 2/(9n) ± z√(2/(9n)))³, good to a few hundredths here.
        auto wh = [](int n, double z) {
            return n * std::pow(1 - 2.0 / (9 * n) + z * std::sqrt(2.0 / (9 * n)), 3);
        };
        QTest::newRow("chi2_400(0.025)") << 400 << 0.025 << wh(400, -1.959964) << 0.05;
        QTest::newRow("chi2_400(0.975)") << 400 << 0.975 << wh(400, 1.959964) << 0.05;
        QTest::newRow("chi2_2(0)") << 2 << 0.0 << 0.0 << 0.0;
    }

    void quantile()
    {
        QFETCH(int, dof);
        QFETCH(double, p);
        QFETCH(double, expected);
        QFETCH(double, tolerance);
        const double x = chiSquareQuantile(dof, p);
        QVERIFY2(std::abs(x - expected) <= tolerance, qPrintable(QString::number(x, 'g', 10)));
        if (p > 0)
            QVERIFY(std::abs(chiSquareCdf(dof, x) - p) < 1e-12); // the inverse really inverts
    }

    void quantileRejectsBadInput()
    {
        QVERIFY(std::isnan(chiSquareQuantile(0, 0.5)));
        QVERIFY(std::isnan(chiSquareQuantile(2, 1.0)));
        QVERIFY(std::isnan(chiSquareQuantile(2, -0.1)));
        QVERIFY(std::isnan(chiSquareQuantile(2, std::nan(""))));
        const ChiSquareInterval i = averageChiSquareInterval(2, 50);
        QVERIFY(std::abs(i.lower - 74.222 / 50) < 1e-4 && std::abs(i.upper - 129.561 / 50) < 1e-4);
    }

    void neesOfKnownError()
    {
        FilterPoint p;
        p.state.head<2>() = Eigen::Vector2d(10, 20);
        p.covariance.topLeftCorner<2, 2>() << 4, 0, 0, 9;
        QVERIFY(std::abs(positionNees(Eigen::Vector2d(12, 17), p) - (4.0 / 4 + 9.0 / 9)) < 1e-14);
        p.state(kVx) = 1;
        p.covariance(kVx, kVx) = p.covariance(kVy, kVy) = 0.25;
        CommonState truth = CommonState::Zero();
        truth << 12, 17, 0, 0.5, 99, 99, 99; // a and ω are ignored for CV
        QVERIFY(std::abs(stateNees(truth, p, MotionModel::CV) - (1 + 1 + 4 + 1)) < 1e-13);
        QVERIFY(std::isnan(stateNees(truth, p, MotionModel::CA))); // zero variance of a: not PD
        QCOMPARE(stateDimension(MotionModel::CA), 6);
    }

    void monteCarloNees_data()
    {
        QTest::addColumn<MotionModel>("model");
        QTest::addColumn<NoiseConvention>("convention");
        for (MotionModel m : { MotionModel::CV, MotionModel::CA, MotionModel::CT }) {
            for (NoiseConvention c : { NoiseConvention::Continuous, NoiseConvention::Discrete })
                QTest::addRow("%s %s", qPrintable(motionModelName(m)), qPrintable(noiseConventionName(c)))
                    << m << c;
        }
    }

    // 200 runs of 40 steps with T ~ U[0.5, 1.5]. At each step the run-average of the full-state NEES
    // (and of the 2-dof position NEES) is compared with [χ²_{nN}(0.025), χ²_{nN}(0.975)]/N. Each step
    // is a 95 % test, so about 2 of 40 steps fall outside by chance, and more than 6 (15 %) with less
    // than 1 % probability (binomial): at least 85 % must be inside, and the mean over all tested steps
    // must be within 10 % of n.
    void monteCarloNees()
    {
        QFETCH(MotionModel, model);
        QFETCH(NoiseConvention, convention);
        const int runs = 200, steps = 40;
        const int firstTested = model == MotionModel::CT ? kCtWarmUp : 0;
        FilterSettings settings;
        settings.model = model;
        settings.noise = convention;
        settings.q
            = model == MotionModel::CA ? ProcessNoise { 0.05, 0.1, 0.0 } : ProcessNoise { 0.5, 0.8, 1e-3 };
        settings.r = { 25, 16 };
        if (model == MotionModel::CT) {
            // See the file comment: the EKF is only consistent where its linearisation holds.
            settings.init.sigmaOmega = 0.05;
            settings.q.third = 1e-4;
        }
        QVERIFY(!validate(settings));
        const Simulator sim(model, convention, settings.q);
        const int n = sim.dim();

        std::mt19937_64 rng(1000 + 10 * int(model) + int(convention));
        std::normal_distribution<double> g(0, 1);
        std::uniform_real_distribution<double> dt(0.5, 1.5);
        std::vector<double> sumNees(steps, 0.0), sumPosNees(steps, 0.0);
        std::vector<Measurement> meas(steps);
        std::vector<VectorXd> truth(steps);
        std::vector<FilterPoint> out;
        for (int run = 0; run < runs; ++run) {
            VectorXd s = VectorXd::Zero(n);
            s(0) = 1000 * g(rng);
            s(1) = 1000 * g(rng);
            s(2) = settings.init.sigmaV * g(rng);
            s(3) = settings.init.sigmaV * g(rng);
            if (model == MotionModel::CA) {
                s(4) = settings.init.sigmaA * g(rng);
                s(5) = settings.init.sigmaA * g(rng);
            }
            if (model == MotionModel::CT)
                s(4) = settings.init.sigmaOmega * g(rng);
            double t = 0;
            for (int k = 0; k < steps; ++k) {
                if (k > 0) {
                    const double T = dt(rng);
                    t += T;
                    s = sim.step(s, T, rng);
                }
                truth[k] = s;
                meas[k] = { t,
                    s.head(2)
                        + Eigen::Vector2d(
                            std::sqrt(settings.r.rx) * g(rng), std::sqrt(settings.r.ry) * g(rng)) };
            }
            runSegmentFilter(meas, settings, out, nullptr);
            for (int k = 0; k < steps; ++k) {
                sumNees[k] += stateNees(toCommon(model, truth[k]), out[k], model);
                sumPosNees[k] += positionNees(truth[k].head(2), out[k]);
            }
        }

        const ChiSquareInterval full = averageChiSquareInterval(n, runs),
                                pos = averageChiSquareInterval(2, runs);
        int inside = 0, posInside = 0;
        double mean = 0, posMean = 0;
        for (int k = firstTested; k < steps; ++k) {
            const double a = sumNees[k] / runs, b = sumPosNees[k] / runs;
            inside += a >= full.lower && a <= full.upper;
            posInside += b >= pos.lower && b <= pos.upper;
            mean += a;
            posMean += b;
        }
        const int tested = steps - firstTested;
        mean /= tested;
        posMean /= tested;
        qInfo("%s %s: NEES(n=%d) mean %.3f, %d/%d steps in [%.3f, %.3f]; position NEES mean %.3f, %d/%d in "
              "[%.3f, %.3f]",
            qPrintable(motionModelName(model)), qPrintable(noiseConventionName(convention)), n, mean, inside,
            tested, full.lower, full.upper, posMean, posInside, tested, pos.lower, pos.upper);
        QVERIFY(inside >= 0.85 * tested);
        QVERIFY(posInside >= 0.85 * tested);
        QVERIFY(std::abs(mean - n) < 0.1 * n);
        QVERIFY(std::abs(posMean - 2) < 0.2);
    }
};

QTEST_GUILESS_MAIN(TestConsistency)
#include "tst_consistency.moc"
