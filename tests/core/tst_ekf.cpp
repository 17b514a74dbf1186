// The EKF of DESIGN §7 and runSegmentFilter against a textbook Kalman filter written here with dynamic
// Eigen matrices (own F, own Q from the closed forms, full-matrix Joseph update), the CT EKF against a
// textbook EKF with a finite-difference Jacobian, and the covariance staying symmetric positive
// definite over 100,000 random steps.

#include "tracking/camodel.h"
#include "tracking/ctmodel.h"
#include "tracking/cvmodel.h"
#include "tracking/ekf.h"
#include "tracking/segmentfilter.h"
#include "tracking/singermodel.h"

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <QTest>

#include <cmath>
#include <limits>
#include <random>

using namespace skytrace;
using Eigen::MatrixXd;
using Eigen::VectorXd;

Q_DECLARE_METATYPE(skytrace::MotionModel)
Q_DECLARE_METATYPE(skytrace::NoiseConvention)

namespace {

// Textbook (extended) Kalman filter on dynamic matrices. The model is given by its per-axis kinematic
// order (1 = CV, 2 = CA) or by a CT flag; nothing of core/tracking is used.
class TextbookFilter
{
public:
    TextbookFilter(MotionModel model, NoiseConvention convention, const ProcessNoise &q,
        const MeasurementNoise &r, const FilterInit &init)
        : m_model(model)
        , m_convention(convention)
        , m_q(q)
    {
        m_n = model == MotionModel::CV ? 4 : model == MotionModel::CA ? 6 : 5;
        m_R = MatrixXd::Zero(2, 2);
        m_R(0, 0) = r.rx;
        m_R(1, 1) = r.ry;
        m_H = MatrixXd::Zero(2, m_n);
        m_H(0, 0) = m_H(1, 1) = 1;
        m_P0 = MatrixXd::Zero(m_n, m_n);
        m_P0(0, 0) = r.rx;
        m_P0(1, 1) = r.ry;
        m_P0(2, 2) = m_P0(3, 3) = init.sigmaV * init.sigmaV;
        if (model == MotionModel::CA)
            m_P0(4, 4) = m_P0(5, 5) = init.sigmaA * init.sigmaA;
        if (model == MotionModel::CT)
            m_P0(4, 4) = init.sigmaOmega * init.sigmaOmega;
    }

    void init(const Eigen::Vector2d &z)
    {
        m_s = VectorXd::Zero(m_n);
        m_s.head(2) = z;
        m_P = m_P0;
    }

    void predict(double T)
    {
        if (T <= 0)
            return;
        MatrixXd F;
        if (m_model == MotionModel::CT) {
            F = MatrixXd(m_n, m_n);
            for (int j = 0; j < m_n; ++j) {
                const double h = j == 4 ? 1e-6 : 1e-3;
                VectorXd sp = m_s, sm = m_s;
                sp(j) += h;
                sm(j) -= h;
                F.col(j) = (ct(sp, T) - ct(sm, T)) / (2 * h);
            }
            m_s = ct(m_s, T);
        } else {
            F = kinematicF(T);
            m_s = F * m_s;
        }
        m_P = F * m_P * F.transpose() + Q(T);
    }

    // Returns the NIS.
    double update(const Eigen::Vector2d &z)
    {
        const VectorXd nu = z - m_H * m_s;
        const MatrixXd S = m_H * m_P * m_H.transpose() + m_R;
        const MatrixXd K = m_P * m_H.transpose() * S.inverse();
        m_s = m_s + K * nu;
        const MatrixXd A = MatrixXd::Identity(m_n, m_n) - K * m_H;
        m_P = A * m_P * A.transpose() + K * m_R * K.transpose();
        return nu.dot(S.inverse() * nu);
    }

    const VectorXd &state() const { return m_s; }
    const MatrixXd &covariance() const { return m_P; }

private:
    // Per axis: p' = p + vT (+ aT²/2), v' = v (+ aT), a' = a; axes interleaved as [x y vx vy ax ay].
    MatrixXd kinematicF(double T) const
    {
        const int order = m_model == MotionModel::CA ? 3 : 2;
        MatrixXd axis = MatrixXd::Identity(order, order);
        axis(0, 1) = T;
        if (order == 3) {
            axis(0, 2) = T * T / 2;
            axis(1, 2) = T;
        }
        MatrixXd F = MatrixXd::Zero(m_n, m_n);
        for (int i = 0; i < 2; ++i)
            for (int r = 0; r < order; ++r)
                for (int c = 0; c < order; ++c)
                    F(i + 2 * r, i + 2 * c) = axis(r, c);
        return F;
    }

    MatrixXd Q(double T) const
    {
        const bool cont = m_convention == NoiseConvention::Continuous;
        MatrixXd block;
        if (m_model == MotionModel::CA) {
            block = MatrixXd(3, 3);
            if (cont)
                block << std::pow(T, 5) / 20, std::pow(T, 4) / 8, std::pow(T, 3) / 6, std::pow(T, 4) / 8,
                    std::pow(T, 3) / 3, T * T / 2, std::pow(T, 3) / 6, T * T / 2, T;
            else
                block << std::pow(T, 4) / 4, std::pow(T, 3) / 2, T * T / 2, std::pow(T, 3) / 2, T * T, T,
                    T * T / 2, T, 1;
        } else {
            block = MatrixXd(2, 2);
            if (cont)
                block << std::pow(T, 3) / 3, T * T / 2, T * T / 2, T;
            else
                block << std::pow(T, 4) / 4, std::pow(T, 3) / 2, std::pow(T, 3) / 2, T * T;
        }
        MatrixXd Q = MatrixXd::Zero(m_n, m_n);
        const double qi[2] = { m_q.qx, m_q.qy };
        for (int i = 0; i < 2; ++i)
            for (int r = 0; r < block.rows(); ++r)
                for (int c = 0; c < block.cols(); ++c)
                    Q(i + 2 * r, i + 2 * c) = qi[i] * block(r, c);
        if (m_model == MotionModel::CT)
            Q(4, 4) = cont ? m_q.third * T : m_q.third * T * T;
        return Q;
    }

    // Exact coordinated turn in long double, 1 − C written as 2 sin²(ωT/2); the straight line at ω = 0.
    static VectorXd ct(const VectorXd &s, double T)
    {
        using L = long double;
        const L w = s(4), S = std::sin(w * L(T)), C = std::cos(w * L(T)), vx = s(2), vy = s(3);
        const L h = std::sin(w * L(T) / 2);
        const L sinOverW = w == 0 ? L(T) : S / w, oneMinusCosOverW = w == 0 ? L(0) : 2 * h * h / w;
        VectorXd out(5);
        out << double(s(0) + vx * sinOverW - vy * oneMinusCosOverW),
            double(s(1) + vx * oneMinusCosOverW + vy * sinOverW), double(vx * C - vy * S),
            double(vx * S + vy * C), s(4);
        return out;
    }

    MotionModel m_model;
    NoiseConvention m_convention;
    ProcessNoise m_q;
    int m_n = 0;
    MatrixXd m_R, m_H, m_P0, m_P;
    VectorXd m_s;
};

// Common-layout index of component i of the model's own state.
int commonIndex(MotionModel model, int i) { return model == MotionModel::CT && i == 4 ? kOmega : i; }

// A wandering target observed with noise at irregular times, with a few duplicate timestamps.
std::vector<Measurement> randomMeasurements(std::mt19937_64 &rng, int n, double turnRate)
{
    std::uniform_real_distribution<double> dt(0.05, 3.0), u(0, 1);
    std::normal_distribution<double> noise(0, 5), accel(0, 0.5);
    std::vector<Measurement> out;
    double t = 0, x = 100, y = -50, vx = 12, vy = 4;
    for (int k = 0; k < n; ++k) {
        const double T = (k > 0 && u(rng) < 0.05) ? 0.0 : dt(rng);
        if (k > 0)
            t += T;
        const double c = std::cos(turnRate * T), s = std::sin(turnRate * T);
        const double nvx = c * vx - s * vy + accel(rng), nvy = s * vx + c * vy + accel(rng);
        x += 0.5 * (vx + nvx) * T;
        y += 0.5 * (vy + nvy) * T;
        vx = nvx;
        vy = nvy;
        out.push_back({ t, Eigen::Vector2d(x + noise(rng), y + noise(rng)) });
    }
    return out;
}

// One update of Ekf<Model> from a random symmetric positive definite P⁻ against the dense Joseph form
// (I−KH)P⁻(I−KH)ᵀ + KRKᵀ with K = P⁻Hᵀ(HP⁻Hᵀ+R)⁻¹, written here on plain matrices; the largest
// difference relative to the largest entry of the reference.
// apart: P₀ without x–y terms (the per-axis form runs), else a dense P₀ (the coupled form).
template<typename Model>
double denseJosephDifference(std::mt19937_64 &rng, bool apart = false)
{
    using Matrix = typename Model::Matrix;
    using State = typename Model::State;
    constexpr int N = Model::N;
    std::normal_distribution<double> g(0.0, 1.0);
    Matrix A;
    for (int i = 0; i < N; ++i)
        for (int j = 0; j < N; ++j)
            A(i, j) = g(rng) * (i < 2 ? 30.0 : 3.0);
    Matrix P0 = A * A.transpose() + Matrix::Identity();
    if (apart)
        for (int i = 0; i < N; ++i)
            for (int j = 0; j < N; ++j)
                if ((i + j) % 2)
                    P0(i, j) = 0.0;
    State s0;
    for (int i = 0; i < N; ++i)
        s0(i) = g(rng) * 10.0;
    const MeasurementNoise r { 25.0 + 10.0 * std::abs(g(rng)), 9.0 + 10.0 * std::abs(g(rng)) };
    tracking::Ekf<Model> ekf(ProcessNoise {}, NoiseConvention::Continuous, r, FilterInit {});
    ekf.setEstimate(s0, P0);
    if (ekf.axisForm() != (apart && tracking::Ekf<Model>::kHasAxisForm))
        return std::numeric_limits<double>::infinity();
    const Eigen::Vector2d z(g(rng) * 20.0, g(rng) * 20.0);
    ekf.update(ekf.innovation(z));

    Eigen::Matrix<double, 2, N> H = Eigen::Matrix<double, 2, N>::Zero();
    H(0, 0) = H(1, 1) = 1.0;
    Eigen::Matrix2d R = Eigen::Matrix2d::Zero();
    R(0, 0) = r.rx;
    R(1, 1) = r.ry;
    const Eigen::Matrix2d S = H * P0 * H.transpose() + R;
    const Eigen::Matrix<double, N, 2> K = P0 * H.transpose() * S.inverse();
    const Matrix IKH = Matrix::Identity() - K * H;
    const Matrix P = IKH * P0 * IKH.transpose() + K * R * K.transpose();
    const State s = s0 + K * (z - H * s0);
    const double scaleP = P.cwiseAbs().maxCoeff(), scaleS = s.cwiseAbs().maxCoeff();
    return std::max((ekf.covariance() - P).cwiseAbs().maxCoeff() / scaleP,
        (ekf.state() - s).cwiseAbs().maxCoeff() / scaleS);
}

// The per-axis form against the coupled form over `steps` random steps (random T, duplicates, q, r,
// convention; re-initialised now and then): the largest difference of state and covariance relative
// to the largest entry of the coupled one.
template<typename Model>
double axisFormDifference(std::mt19937_64 &rng, int steps)
{
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::normal_distribution<double> g(0.0, 1.0);
    const ProcessNoise q { 0.01 + 5.0 * u(rng), 0.01 + 5.0 * u(rng), 2.0 + 20.0 * u(rng) };
    const MeasurementNoise r { 1.0 + 100.0 * u(rng), 1.0 + 100.0 * u(rng) };
    const NoiseConvention c = u(rng) < 0.5 ? NoiseConvention::Continuous : NoiseConvention::Discrete;
    tracking::Ekf<Model> axis(q, c, r, FilterInit {}), coupled(q, c, r, FilterInit {});
    coupled.allowAxisForm(false);
    Eigen::Vector2d p(0.0, 0.0), v(10.0 * g(rng), 10.0 * g(rng));
    axis.initialize(p);
    coupled.initialize(p);
    if (!axis.axisForm() || coupled.axisForm())
        return std::numeric_limits<double>::infinity();
    double worst = 0.0;
    for (int k = 1; k < steps; ++k) {
        const double T = u(rng) < 0.05 ? 0.0 : 0.2 + 2.0 * u(rng);
        v += Eigen::Vector2d(g(rng), g(rng)) * std::sqrt(T);
        p += T * v;
        const Eigen::Vector2d z = p + Eigen::Vector2d(g(rng), g(rng)) * 8.0;
        axis.predict(T);
        coupled.predict(T);
        const auto ia = axis.innovation(z), ic = coupled.innovation(z);
        // ν = z − p cancels: compared relative to z, as the state is; S and so the NIS follow.
        worst = std::max(
            { worst, (ia.nu - ic.nu).cwiseAbs().maxCoeff() / std::max(1.0, z.cwiseAbs().maxCoeff()),
                (ia.S - ic.S).cwiseAbs().maxCoeff() / ic.S.cwiseAbs().maxCoeff() });
        axis.update(ia);
        coupled.update(ic);
        const double scaleP = coupled.covariance().cwiseAbs().maxCoeff();
        const double scaleS = std::max(1.0, coupled.state().cwiseAbs().maxCoeff());
        worst = std::max({ worst, (axis.covariance() - coupled.covariance()).cwiseAbs().maxCoeff() / scaleP,
            (axis.state() - coupled.state()).cwiseAbs().maxCoeff() / scaleS,
            (axis.transition() - coupled.transition()).cwiseAbs().maxCoeff() });
        if (k % 500 == 0) {
            axis.initialize(z);
            coupled.initialize(z);
        }
    }
    return worst;
}

bool close(double a, double b, double tol) { return std::abs(a - b) <= tol * std::max(1.0, std::abs(b)); }

template<typename Model>
bool covarianceIsSpd(const typename Model::Matrix &P)
{
    if ((P - P.transpose()).cwiseAbs().maxCoeff() != 0.0)
        return false;
    const Eigen::LLT<typename Model::Matrix> llt(P);
    return llt.info() == Eigen::Success && P.allFinite();
}

template<typename Model>
bool stressCovariance(NoiseConvention convention, std::mt19937_64 &rng, QByteArray &why)
{
    std::uniform_real_distribution<double> u(0, 1), longStep(0.01, 5.0);
    std::normal_distribution<double> noise(0, 1);
    const ProcessNoise q { 0.05 + 3 * u(rng), 0.05 + 3 * u(rng), 1e-4 + 0.05 * u(rng) };
    const MeasurementNoise r { 1 + 200 * u(rng), 1 + 200 * u(rng) };
    tracking::Ekf<Model> ekf(q, convention, r, FilterInit {});
    ekf.initialize(Eigen::Vector2d(0, 0));
    double x = 0, y = 0, heading = 0;
    for (int k = 0; k < 100000; ++k) {
        const double pick = u(rng);
        const double T = pick < 0.05 ? 0.0 : pick < 0.1 ? 1e-6 : longStep(rng);
        heading += 0.2 * T * std::sin(1e-3 * k);
        x += 15 * T * std::cos(heading);
        y += 15 * T * std::sin(heading);
        ekf.predict(T);
        if (!covarianceIsSpd<Model>(ekf.covariance())) {
            why = "not SPD after predict at step " + QByteArray::number(k);
            return false;
        }
        const Eigen::Vector2d z(x + std::sqrt(r.rx) * noise(rng), y + std::sqrt(r.ry) * noise(rng));
        ekf.update(ekf.innovation(z));
        if (!covarianceIsSpd<Model>(ekf.covariance())) {
            why = "not SPD after update at step " + QByteArray::number(k);
            return false;
        }
    }
    return true;
}

} // namespace

class TestEkf : public QObject
{
    Q_OBJECT
private slots:
    // Ekf::predict adds CT's Q through its non-zero entries (CtModel::addQ): exactly P + Q(T).
    void ctAddQIsPPlusQ()
    {
        std::mt19937 rng(3);
        std::uniform_real_distribution<double> u(-5.0, 5.0);
        for (NoiseConvention c : { NoiseConvention::Continuous, NoiseConvention::Discrete })
            for (double T : { 0.2, 1.0, 3.7 }) {
                tracking::CtModel::Matrix P;
                for (int i = 0; i < P.size(); ++i)
                    P.data()[i] = u(rng);
                const ProcessNoise q { 0.7, 1.3, 0.02 };
                tracking::CtModel::Matrix added = P;
                tracking::CtModel::addQ(added, T, q, c);
                const tracking::CtModel::Matrix sum = P + tracking::CtModel::Q(T, q, c);
                QVERIFY(added == sum); // every entry, bit for bit
                QVERIFY(added != P);
            }
    }

    void matchesTextbook_data()
    {
        QTest::addColumn<MotionModel>("model");
        QTest::addColumn<NoiseConvention>("convention");
        QTest::addColumn<double>("tolerance");
        // Linear models: the same algorithm up to round-off. CT: the reference uses a finite-difference
        // Jacobian, good to ~1e-8, which then propagates through the recursion.
        QTest::newRow("CV continuous") << MotionModel::CV << NoiseConvention::Continuous << 1e-9;
        QTest::newRow("CV discrete") << MotionModel::CV << NoiseConvention::Discrete << 1e-9;
        QTest::newRow("CA continuous") << MotionModel::CA << NoiseConvention::Continuous << 1e-9;
        QTest::newRow("CA discrete") << MotionModel::CA << NoiseConvention::Discrete << 1e-9;
        QTest::newRow("CT continuous") << MotionModel::CT << NoiseConvention::Continuous << 1e-5;
        QTest::newRow("CT discrete") << MotionModel::CT << NoiseConvention::Discrete << 1e-5;
    }

    // runSegmentFilter over a random sequence with non-uniform T (and some T = 0) against the textbook
    // filter: state, covariance and NIS at every point.
    void matchesTextbook()
    {
        QFETCH(MotionModel, model);
        QFETCH(NoiseConvention, convention);
        QFETCH(double, tolerance);
        std::mt19937_64 rng(20240611);
        const std::vector<Measurement> meas
            = randomMeasurements(rng, 300, model == MotionModel::CT ? 0.15 : 0.0);

        FilterSettings settings;
        settings.model = model;
        settings.noise = convention;
        settings.q = { 0.8, 1.7, 0.004 };
        settings.r = { 30.0, 18.0 };
        settings.init = { 9.0, 2.5, 0.25 };
        QVERIFY(!validate(settings));
        std::vector<FilterPoint> out;
        runSegmentFilter(meas, settings, out, nullptr);
        QCOMPARE(out.size(), meas.size());

        TextbookFilter ref(model, convention, settings.q, settings.r, settings.init);
        const int n = model == MotionModel::CV ? 4 : model == MotionModel::CA ? 6 : 5;
        for (std::size_t k = 0; k < meas.size(); ++k) {
            double nis = std::nan("");
            if (k == 0) {
                ref.init(meas[0].z);
            } else {
                ref.predict(meas[k].t - meas[k - 1].t);
                nis = ref.update(meas[k].z);
            }
            const FilterPoint &p = out[k];
            QVERIFY(!p.gated && !p.reinitialized);
            if (k == 0)
                QVERIFY(std::isnan(p.nis));
            else
                QVERIFY2(close(p.nis, nis, tolerance),
                    qPrintable(QStringLiteral("k=%1 nis %2 vs %3").arg(k).arg(p.nis).arg(nis)));
            for (int i = 0; i < n; ++i) {
                const int ci = commonIndex(model, i);
                QVERIFY2(close(p.state(ci), ref.state()(i), tolerance),
                    qPrintable(QStringLiteral("k=%1 s[%2]: %3 vs %4")
                                   .arg(k)
                                   .arg(i)
                                   .arg(p.state(ci), 0, 'g', 17)
                                   .arg(ref.state()(i), 0, 'g', 17)));
                for (int j = 0; j < n; ++j) {
                    QVERIFY2(
                        close(p.covariance(ci, commonIndex(model, j)), ref.covariance()(i, j), tolerance),
                        qPrintable(QStringLiteral("k=%1 P[%2,%3]").arg(k).arg(i).arg(j)));
                }
            }
            // Components the model does not have are reported as exact zeros.
            for (int c = 0; c < kCommonStateSize; ++c) {
                bool used = false;
                for (int i = 0; i < n; ++i)
                    used = used || commonIndex(model, i) == c;
                if (!used) {
                    QCOMPARE(p.state(c), 0.0);
                    QCOMPARE(p.covariance.row(c).cwiseAbs().maxCoeff(), 0.0);
                }
            }
        }
    }

    // The structured update (Ekf::update) is the dense Joseph form to round-off, for every model.
    void updateMatchesDenseJoseph()
    {
        std::mt19937_64 rng(20261216);
        double worst = 0.0;
        for (int k = 0; k < 200; ++k) {
            worst = std::max(worst, denseJosephDifference<tracking::CvModel>(rng));
            worst = std::max(worst, denseJosephDifference<tracking::CaModel>(rng));
            worst = std::max(worst, denseJosephDifference<tracking::CtModel>(rng));
            worst = std::max(worst, denseJosephDifference<tracking::SingerModel>(rng));
        }
        QVERIFY2(worst < 1e-12, qPrintable(QString::number(worst, 'g', 3)));
    }

    // The per-axis form (CV, CA, Singer with P free of x–y terms) is the same update: against the
    // dense Joseph form from a random decoupled P, and against the coupled form over long runs.
    void axisFormMatchesCoupledForm()
    {
        std::mt19937_64 rng(20261219);
        double dense = 0.0, run = 0.0;
        for (int k = 0; k < 200; ++k) {
            dense = std::max(dense, denseJosephDifference<tracking::CvModel>(rng, true));
            dense = std::max(dense, denseJosephDifference<tracking::CaModel>(rng, true));
            dense = std::max(dense, denseJosephDifference<tracking::SingerModel>(rng, true));
            dense = std::max(dense, denseJosephDifference<tracking::CtModel>(rng, true));
        }
        for (int k = 0; k < 10; ++k) {
            run = std::max(run, axisFormDifference<tracking::CvModel>(rng, 2000));
            run = std::max(run, axisFormDifference<tracking::CaModel>(rng, 2000));
            run = std::max(run, axisFormDifference<tracking::SingerModel>(rng, 2000));
        }
        QVERIFY2(dense < 1e-12, qPrintable(QString::number(dense, 'g', 3)));
        QVERIFY2(run < 1e-12, qPrintable(QString::number(run, 'g', 3)));
        qInfo("per-axis vs dense Joseph %.2g, vs coupled form over 2,000-step runs %.2g", dense, run);

        // CT couples the axes through the turn: it never takes the per-axis form.
        static_assert(!tracking::Ekf<tracking::CtModel>::kHasAxisForm);
        // IMM mixing (an estimate with x–y terms) switches to the coupled form until initialize().
        tracking::Ekf<tracking::CvModel> ekf;
        ekf.initialize(Eigen::Vector2d(1.0, 2.0));
        QVERIFY(ekf.axisForm());
        tracking::CvModel::Matrix P = ekf.covariance();
        P(0, 1) = P(1, 0) = 0.5;
        ekf.setEstimate(ekf.state(), P);
        QVERIFY(!ekf.axisForm());
        P(0, 1) = P(1, 0) = std::numeric_limits<double>::quiet_NaN();
        ekf.setEstimate(ekf.state(), P);
        QVERIFY(!ekf.axisForm());
        ekf.initialize(Eigen::Vector2d(1.0, 2.0));
        QVERIFY(ekf.axisForm());
    }

    // §7: the output at the first point is z₀, with P₀ = diag(r_x, r_y, σ_v², σ_v², …).
    void firstPointIsMeasurement()
    {
        FilterSettings settings;
        settings.model = MotionModel::CA;
        settings.r = { 40.0, 10.0 };
        const Measurement m[] = { { 3.0, Eigen::Vector2d(12.5, -7.25) }, { 4.0, Eigen::Vector2d(13, -6) } };
        std::vector<FilterPoint> out;
        runSegmentFilter(m, settings, out, nullptr);
        QCOMPARE(out.size(), std::size_t(2));
        QCOMPARE(out[0].position(), Eigen::Vector2d(12.5, -7.25));
        CommonCovariance P0 = CommonCovariance::Zero();
        P0.diagonal() << 40, 10, 100, 100, 9, 9, 0;
        QCOMPARE(out[0].covariance, P0);
        QCOMPARE(out[0].velocity(), Eigen::Vector2d::Zero().eval());

        // Empty input gives empty output, a single point just z₀.
        runSegmentFilter({}, settings, out, nullptr);
        QVERIFY(out.empty());
        runSegmentFilter(std::span(m, 1), settings, out, nullptr);
        QCOMPARE(out.size(), std::size_t(1));
        QCOMPARE(out[0].position(), m[0].z);
    }

    // Duplicate time: no prediction, so a second measurement at the same t is a second update of the
    // same prior — equivalent to one update with the two measurements averaged and R halved.
    void duplicateTimeSkipsPredict()
    {
        tracking::Ekf<tracking::CvModel> a(
            ProcessNoise {}, NoiseConvention::Continuous, { 20, 20 }, FilterInit {});
        a.initialize(Eigen::Vector2d(0, 0));
        a.predict(1.0);
        const Eigen::Vector2d z1(10, 3), z2(14, -1);
        a.update(a.innovation(z1));
        a.predict(0.0);
        QCOMPARE(a.transition(), tracking::CvModel::Matrix(tracking::CvModel::Matrix::Identity()));
        a.update(a.innovation(z2));

        tracking::Ekf<tracking::CvModel> b(
            ProcessNoise {}, NoiseConvention::Continuous, { 10, 10 }, FilterInit {});
        b.setEstimate(tracking::CvModel::State::Zero(),
            tracking::CvModel::initialVariances({ 20, 20 }, FilterInit {}).asDiagonal());
        b.predict(1.0);
        b.update(b.innovation(0.5 * (z1 + z2)));
        QVERIFY(a.state().isApprox(b.state(), 1e-12));
        QVERIFY(a.covariance().isApprox(b.covariance(), 1e-12));
    }

    void covarianceStaysPositiveDefinite_data()
    {
        QTest::addColumn<MotionModel>("model");
        QTest::addColumn<NoiseConvention>("convention");
        for (MotionModel m : { MotionModel::CV, MotionModel::CA, MotionModel::CT, MotionModel::Singer }) {
            for (NoiseConvention c : { NoiseConvention::Continuous, NoiseConvention::Discrete })
                QTest::addRow("%s %s", qPrintable(motionModelName(m)), qPrintable(noiseConventionName(c)))
                    << m << c;
        }
    }

    // 100,000 steps with random T (including 0 and 1e-6) and random parameters: P exactly symmetric
    // and Cholesky-factorisable after every predict and every update.
    void covarianceStaysPositiveDefinite()
    {
        QFETCH(MotionModel, model);
        QFETCH(NoiseConvention, convention);
        std::mt19937_64 rng(7 + int(model) * 10 + int(convention));
        QByteArray why;
        bool ok = false;
        switch (model) {
        case MotionModel::CV:
            ok = stressCovariance<tracking::CvModel>(convention, rng, why);
            break;
        case MotionModel::CA:
            ok = stressCovariance<tracking::CaModel>(convention, rng, why);
            break;
        case MotionModel::CT:
            ok = stressCovariance<tracking::CtModel>(convention, rng, why);
            break;
        case MotionModel::Singer: // third = τ here: 1e-4 … 0.05 s, the CV-like extreme of the model
            ok = stressCovariance<tracking::SingerModel>(convention, rng, why);
            break;
        }
        QVERIFY2(ok, why.constData());
    }
};

QTEST_GUILESS_MAIN(TestEkf)
#include "tst_ekf.moc"
