// Motion models of DESIGN §6 against independent computations: closed-form Q written out element by
// element from the design text, CT Jacobian against central finite differences, CT series branch
// against the exact trigonometric formula in long double, and CT at ω = 0 against CV.

#include "tracking/camodel.h"
#include "tracking/ctmodel.h"
#include "tracking/cvmodel.h"

#include <QTest>

#include <cmath>
#include <random>

using namespace skytrace;
using namespace skytrace::tracking;

Q_DECLARE_METATYPE(skytrace::NoiseConvention)

namespace {

// |a − b| <= tol·max(1, |b|), element-wise; reports the worst element on failure.
template<typename A, typename B>
bool nearlyEqual(const A &a, const B &b, double tol, QByteArray *why = nullptr)
{
    for (int i = 0; i < a.rows(); ++i) {
        for (int j = 0; j < a.cols(); ++j) {
            const double d = std::abs(a(i, j) - b(i, j));
            if (!(d <= tol * std::max(1.0, std::abs(b(i, j))))) {
                if (why)
                    *why = QByteArray("element (") + QByteArray::number(i) + ',' + QByteArray::number(j)
                        + "): " + QByteArray::number(a(i, j), 'g', 17) + " vs "
                        + QByteArray::number(b(i, j), 'g', 17);
                return false;
            }
        }
    }
    return true;
}

#define VERIFY_NEAR(a, b, tol)                                                                               \
    do {                                                                                                     \
        QByteArray why_;                                                                                     \
        QVERIFY2(nearlyEqual((a), (b), (tol), &why_), why_.constData());                                     \
    } while (false)

// The exact CT transition in long double, straight from the formula of §6 (no series, no shared code).
CtModel::State exactCt(const CtModel::State &s, double T)
{
    using L = long double;
    const L w = s(4), S = std::sin(w * L(T)), C = std::cos(w * L(T));
    const L vx = s(2), vy = s(3);
    CtModel::State out;
    out << double(s(0) + vx * S / w - vy * (1 - C) / w), double(s(1) + vx * (1 - C) / w + vy * S / w),
        double(vx * C - vy * S), double(vx * S + vy * C), s(4);
    return out;
}

} // namespace

template<typename Model>
void checkPredictCovariance(std::mt19937_64 &rng)
{
    std::normal_distribution<double> g(0, 1);
    for (int trial = 0; trial < 50; ++trial) {
        typename Model::Matrix L;
        for (int i = 0; i < Model::N; ++i)
            for (int j = 0; j < Model::N; ++j)
                L(i, j) = 3 * g(rng);
        const typename Model::Matrix P0 = L * L.transpose();
        typename Model::State s;
        for (int i = 0; i < Model::N; ++i)
            s(i) = 10 * g(rng);
        if constexpr (Model::N == 5)
            s(4) = 0.2 * g(rng);
        const double T = 0.1 + std::abs(2 * g(rng));
        const typename Model::Matrix F = Model::F(s, T);
        typename Model::Matrix P = P0;
        Model::predictCovariance(P, F, T);
        const typename Model::Matrix dense = F * P0 * F.transpose();
        QVERIFY((P - dense).cwiseAbs().maxCoeff() <= 1e-12 * dense.cwiseAbs().maxCoeff());
    }
}

class TestMotionModels : public QObject
{
    Q_OBJECT
private slots:
    void processNoise_data()
    {
        QTest::addColumn<NoiseConvention>("convention");
        QTest::addColumn<double>("T");
        for (double T : { 0.1, 1.0, 1.7, 4.0 }) {
            QTest::addRow("continuous T=%g", T) << NoiseConvention::Continuous << T;
            QTest::addRow("discrete T=%g", T) << NoiseConvention::Discrete << T;
        }
    }

    // Every element of Q for CV, CA and CT against the closed forms of §6, with distinct q per axis so
    // that a swapped axis or a misplaced block shows.
    void processNoise()
    {
        QFETCH(NoiseConvention, convention);
        QFETCH(double, T);
        const ProcessNoise q { 0.7, 2.3, 0.045 };
        const bool cont = convention == NoiseConvention::Continuous;
        const double T2 = T * T, T3 = T2 * T, T4 = T3 * T, T5 = T4 * T;

        // CV, state [x y vx vy].
        Eigen::Matrix4d cv = Eigen::Matrix4d::Zero();
        const double pp = cont ? T3 / 3 : T4 / 4, pv = cont ? T2 / 2 : T3 / 2, vv = cont ? T : T2;
        cv(0, 0) = q.qx * pp;
        cv(0, 2) = cv(2, 0) = q.qx * pv;
        cv(2, 2) = q.qx * vv;
        cv(1, 1) = q.qy * pp;
        cv(1, 3) = cv(3, 1) = q.qy * pv;
        cv(3, 3) = q.qy * vv;
        VERIFY_NEAR(CvModel::Q(T, q, convention), cv, 1e-15);

        // CT = CV block plus q_ω·T (continuous) or q_ω·T² (discrete) on ω.
        Eigen::Matrix<double, 5, 5> ct = Eigen::Matrix<double, 5, 5>::Zero();
        ct.topLeftCorner<4, 4>() = cv;
        ct(4, 4) = cont ? q.third * T : q.third * T2;
        VERIFY_NEAR(CtModel::Q(T, q, convention), ct, 1e-15);

        // CA, state [x y vx vy ax ay]: per axis i the 3×3 block on (i, i+2, i+4).
        const double cblock[3][3]
            = { { T5 / 20, T4 / 8, T3 / 6 }, { T4 / 8, T3 / 3, T2 / 2 }, { T3 / 6, T2 / 2, T } };
        const double dblock[3][3] = { { T4 / 4, T3 / 2, T2 / 2 }, { T3 / 2, T2, T }, { T2 / 2, T, 1 } };
        Eigen::Matrix<double, 6, 6> ca = Eigen::Matrix<double, 6, 6>::Zero();
        for (int r = 0; r < 3; ++r) {
            for (int c = 0; c < 3; ++c) {
                const double b = cont ? cblock[r][c] : dblock[r][c];
                ca(2 * r, 2 * c) = q.qx * b;
                ca(2 * r + 1, 2 * c + 1) = q.qy * b;
            }
        }
        VERIFY_NEAR(CaModel::Q(T, q, convention), ca, 1e-15);
    }

    void linearTransitions()
    {
        const double T = 1.3;
        CvModel::State cv(10, -4, 3, -2);
        const CvModel::State cvExpected(10 + 3 * T, -4 - 2 * T, 3, -2);
        VERIFY_NEAR(CvModel::f(cv, T), cvExpected, 1e-15);
        VERIFY_NEAR(CvModel::F(cv, T) * cv, cvExpected, 1e-15); // linear: f(s) = F s

        CaModel::State ca;
        ca << 10, -4, 3, -2, 0.5, -1.5;
        CaModel::State caExpected;
        caExpected << 10 + 3 * T + 0.5 * T * T / 2, -4 - 2 * T - 1.5 * T * T / 2, 3 + 0.5 * T, -2 - 1.5 * T,
            0.5, -1.5;
        VERIFY_NEAR(CaModel::f(ca, T), caExpected, 1e-15);
        VERIFY_NEAR(CaModel::F(ca, T) * ca, caExpected, 1e-15);
    }

    void ctJacobian_data()
    {
        QTest::addColumn<double>("omega");
        QTest::addColumn<double>("T");
        QTest::newRow("omega=0") << 0.0 << 1.0;
        QTest::newRow("omega=1e-7") << 1e-7 << 1.0;
        QTest::newRow("omega=-1e-7") << -1e-7 << 2.5;
        QTest::newRow("just below series threshold") << 0.99e-4 << 1.0;
        QTest::newRow("just above series threshold") << 1.01e-4 << 1.0;
        QTest::newRow("omega=0.05") << 0.05 << 1.0;
        QTest::newRow("omega=-0.3") << -0.3 << 0.7;
        QTest::newRow("omega=1.2, long T") << 1.2 << 3.0;
    }

    // ∂f/∂s, including the ∂/∂ω column, against central differences at random positions/velocities.
    void ctJacobian()
    {
        QFETCH(double, omega);
        QFETCH(double, T);
        std::mt19937_64 rng(42);
        std::uniform_real_distribution<double> pos(-500, 500), vel(-20, 20);
        for (int trial = 0; trial < 20; ++trial) {
            CtModel::State s;
            s << pos(rng), pos(rng), vel(rng), vel(rng), omega;
            CtModel::Matrix fd;
            for (int j = 0; j < 5; ++j) {
                // Step sizes balance truncation (h²) against round-off (ε/h) for each component's scale.
                const double h = j == 4 ? 1e-5 : 1e-4 * std::max(1.0, std::abs(s(j)));
                CtModel::State sp = s, sm = s;
                sp(j) += h;
                sm(j) -= h;
                fd.col(j) = (CtModel::f(sp, T) - CtModel::f(sm, T)) / (2 * h);
            }
            VERIFY_NEAR(CtModel::F(s, T), fd, 1e-6);
            CtModel::Matrix jac;
            const CtModel::State viaPropagate = CtModel::propagate(s, T, ProcessNoise {}, jac);
            VERIFY_NEAR(viaPropagate, CtModel::f(s, T), 0.0);
            VERIFY_NEAR(jac, CtModel::F(s, T), 0.0);
        }
    }

    // The series branch must agree with the exact formula where both are valid, and the switch at
    // |ωT| = 1e-4 must not be visible.
    void ctContinuousAcrossThreshold()
    {
        const double T = 1.5;
        const double threshold = CtModel::kSeriesThreshold / T;
        CtModel::State s;
        s << 120.0, -40.0, 14.0, -6.0, 0.0;
        for (double sign : { 1.0, -1.0 }) {
            CtModel::State below = s, above = s;
            below(4) = sign * threshold * (1 - 1e-12);
            above(4) = sign * threshold * (1 + 1e-12);
            const CtModel::State fb = CtModel::f(below, T), fa = CtModel::f(above, T);
            // Δω ≈ 1.3e-16 rad/s moves the state by ~|v|·T·Δω ≈ 3e-15: anything larger is a branch jump.
            VERIFY_NEAR(fb, fa, 1e-13);
            VERIFY_NEAR(fb, exactCt(below, T), 1e-13);
            VERIFY_NEAR(fa, exactCt(above, T), 1e-13);
            VERIFY_NEAR(CtModel::F(below, T), CtModel::F(above, T), 1e-7);
        }
        // And in the middle of the series range against the exact formula in long double.
        CtModel::State small = s;
        small(4) = 3e-5 / T;
        VERIFY_NEAR(CtModel::f(small, T), exactCt(small, T), 1e-13);
    }

    // With ω = 0 the turn degenerates to a straight line: f, F and Q equal CV's on [x y vx vy].
    void ctAtZeroTurnIsCv()
    {
        const ProcessNoise q { 0.4, 0.9, 0.02 };
        for (double T : { 0.0, 0.2, 1.0, 3.3 }) {
            CtModel::State ct;
            ct << -7.0, 33.0, 12.5, -3.25, 0.0;
            const CvModel::State cv = ct.head<4>();
            VERIFY_NEAR(CtModel::f(ct, T).head<4>(), CvModel::f(cv, T), 1e-15);
            QCOMPARE(CtModel::f(ct, T)(4), 0.0);
            const CtModel::Matrix F = CtModel::F(ct, T);
            const Eigen::Matrix4d F4 = F.topLeftCorner<4, 4>();
            VERIFY_NEAR(F4, CvModel::F(cv, T), 1e-15);
            for (NoiseConvention c : { NoiseConvention::Continuous, NoiseConvention::Discrete }) {
                const Eigen::Matrix4d Q4 = CtModel::Q(T, q, c).topLeftCorner<4, 4>();
                VERIFY_NEAR(Q4, CvModel::Q(T, q, c), 1e-15);
            }
        }
    }

    // The structured F P Fᵀ of each model against the dense product with its own F.
    void predictCovarianceIsFPFt()
    {
        std::mt19937_64 rng(3);
        checkPredictCovariance<CvModel>(rng);
        checkPredictCovariance<CaModel>(rng);
        checkPredictCovariance<CtModel>(rng);
    }

    void initialVariances()
    {
        const MeasurementNoise r { 25.0, 36.0 };
        const FilterInit init { 10.0, 3.0, 0.3 };
        VERIFY_NEAR(CvModel::initialVariances(r, init), Eigen::Vector4d(25, 36, 100, 100), 1e-15);
        CaModel::State ca;
        ca << 25, 36, 100, 100, 9, 9;
        VERIFY_NEAR(CaModel::initialVariances(r, init), ca, 1e-15);
        CtModel::State ct;
        ct << 25, 36, 100, 100, 0.09;
        VERIFY_NEAR(CtModel::initialVariances(r, init), ct, 1e-15);
    }
};

QTEST_GUILESS_MAIN(TestMotionModels)
#include "tst_motionmodels.moc"
