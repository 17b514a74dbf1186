// Issue #27, geometry-aware screening: each estimate's σ predicted from the sensor geometry
// (PredictedSigma: √trace of the horizontal TDoA CRLB at the estimate's own position) and the
// cleaning rule cleaning.max_predicted_sigma_m. Checked: the prediction against an independent closed
// form (four sensors on a square, the emitter above the centre), its altitude choices, the project
// keys (ranges, written only when set, "needs sensor positions"), the rule off changing nothing, and
// on an elongated layout (a 60 × 400 m strip beside a flight of a few km, where the simulator's
// solutions sometimes land kilometres away) every solution more than 1 km off removed by the rule and
// at most 2 % of the others.

#include "analysis/analysis.h"
#include "analysis/experiment.h"
#include "export/reportjson.h"
#include "geo/localframe.h"
#include "rf/tdoamodel.h"
#include "sim/rfdetectionsimulator.h"
#include "sim/truthrfsimulation.h"

#include <QJsonObject>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace skytrace;

namespace {

constexpr double kOriginLat = 35.77;
constexpr double kOriginLon = -78.657;
constexpr double kGround = 100.0; // m
constexpr double kSensorAlt = kGround + 2.0;
constexpr double kFlightAlt = kGround + 40.0;

const LocalFrame &frame()
{
    static const auto f = LocalFrame::create(FrameSpec {}, kOriginLat, kOriginLon);
    return *f;
}

// Four sensors on the corners of a 60 m (east) × 400 m (north) rectangle centred on the origin.
std::vector<Sensor> stripSensors()
{
    const double corners[4][2] = { { -30, -200 }, { 30, -200 }, { 30, 200 }, { -30, 200 } };
    std::vector<Sensor> sensors;
    for (int i = 0; i < 4; ++i) {
        const GeoPoint p = frame().toGeo(corners[i][0], corners[i][1]);
        sensors.push_back({ QStringLiteral("RF%1").arg(i + 1), p.lat, p.lon, kSensorAlt });
    }
    return sensors;
}

// A flight beside the strip at 12 m/s: a loop of two long legs parallel to it and two short ones
// (local x east, y north, m), as a function of time.
struct Flight
{
    std::vector<Eigen::Vector2d> corners;
    double speed = 12.0;
    double duration() const
    {
        double length = 0.0;
        for (std::size_t i = 0; i + 1 < corners.size(); ++i)
            length += (corners[i + 1] - corners[i]).norm();
        return length / speed;
    }
    Eigen::Vector2d at(double t) const
    {
        double along = t * speed;
        for (std::size_t i = 0; i + 1 < corners.size(); ++i) {
            const double leg = (corners[i + 1] - corners[i]).norm();
            if (along <= leg)
                return corners[i] + (corners[i + 1] - corners[i]) * (along / leg);
            along -= leg;
        }
        return corners.back();
    }
};

// Three laps of a 240 × 400 m loop 60–300 m east of the strip: about 3.8 km in 5.3 minutes, broadside
// to the strip on its long legs and off its ends on the short ones.
Flight besideTheStrip()
{
    Flight flight;
    for (int lap = 0; lap < 3; ++lap)
        for (const Eigen::Vector2d &c : { Eigen::Vector2d(60, -200), Eigen::Vector2d(60, 200),
                 Eigen::Vector2d(300, 200), Eigen::Vector2d(300, -200) })
            flight.corners.push_back(c);
    flight.corners.push_back(flight.corners.front());
    return flight;
}

constexpr TimeNs kStart = 1'715'695'205'000'000'000LL;

struct Simulated
{
    Experiment experiment;
    PreparedData data;
    std::vector<sim::SimulatedEstimate> estimates;
};

// The RF network of the simulator (sim::simulateRfDetections with skytrace-sim's options: 15 ns,
// 10 % glitches, 12 % multipath, 1 Hz) around the flight, every solution kept: unlike
// simulateRfForTruth, no σ cap at the receiver, so the far branch of the hyperbolae reaches the
// analysis, as from a receiver that does not screen its solutions.
Simulated simulate(quint64 seed, const Project &project)
{
    Simulated s;
    s.experiment.sensors = stripSensors();
    const GeoPoint centre = sim::centreOf(s.experiment.sensors);
    const auto simFrame = LocalFrame::create(FrameSpec {}, centre.lat, centre.lon);
    std::vector<Eigen::Vector3d> sensors;
    for (const Sensor &sensor : s.experiment.sensors) {
        const Eigen::Vector2d xy = simFrame->toLocal(sensor.lat, sensor.lon);
        sensors.push_back({ xy.x(), xy.y(), sensor.alt });
    }
    const auto model = rf::TdoaModel::create(sensors, 0);
    const Flight flight = besideTheStrip();

    s.experiment.truth.sourcePath = QStringLiteral("truth.csv");
    for (double t = 0.0; t <= flight.duration(); t += 0.1) {
        const Eigen::Vector2d p = flight.at(t);
        const GeoPoint g = simFrame->toGeo(p.x(), p.y());
        s.experiment.truth.fixes.push_back(
            { kStart + TimeNs(std::llround(t * 1e9)), g.lat, g.lon, kFlightAlt });
    }
    sim::EmitterPath path;
    path.durationS = flight.duration();
    path.startTime = kStart;
    path.positionAt = [&](double t) -> std::optional<Eigen::Vector3d> {
        const Eigen::Vector2d p = flight.at(t);
        return Eigen::Vector3d(p.x(), p.y(), kFlightAlt);
    };
    Random root(seed);
    sim::RfStreams streams { root.split(4), root.split(5), root.split(6), root.split(7), root.split(8),
        root.split(9) };
    sim::SimulationResult result;
    sim::simulateRfDetections(path, *simFrame, *model, sim::TruthRfSettings {}.rfOptions(), streams, result);
    s.estimates = result.estimates;
    s.experiment.estimates.sourcePath = QStringLiteral("rf.csv");
    for (const sim::SimulatedEstimate &e : result.estimates)
        s.experiment.estimates.fixes.push_back(e.fix);
    auto data = prepareData(s.experiment, project);
    if (!data)
        qFatal("prepareData failed: %s", qPrintable(data.error().toString()));
    s.data = std::move(data).value();
    return s;
}

// A hand-made PreparedData: sensors on a square of side `side` at altitude `sensorAlt`, a truth of
// two samples at `truthAlt` (t = 0 and 10 s).
PreparedData squareData(double side, double sensorAlt, double truthAlt)
{
    PreparedData d;
    const double h = side / 2;
    d.sensorsLocal = { { -h, -h }, { h, -h }, { h, h }, { -h, h } };
    d.sensorsAlt.assign(4, sensorAlt);
    d.sensorNames = { QStringLiteral("A"), QStringLiteral("B"), QStringLiteral("C"), QStringLiteral("D") };
    d.truthT = { 0.0, 10.0 };
    d.truthX = { 0.0, 0.0 };
    d.truthY = { 0.0, 0.0 };
    d.truthAlt = { truthAlt, truthAlt };
    d.truthTimes = { 0, 10'000'000'000LL };
    return d;
}

// Independent closed form at the centre of the square, the emitter `height` above the sensors'
// plane: the TDoA information is the TOA information Σ u uᵀ minus the emission time's share
// (Σu)(Σu)ᵀ/N; by symmetry Σu has no horizontal part and Σ u_h u_hᵀ = 2 cos²θ I, θ the elevation
// seen from a sensor, so σ = cσ_t / cos θ.
double squareCentreSigma(double side, double height, double timingSigmaNs)
{
    const double horizontal = side / std::sqrt(2.0);
    const double cosTheta = horizontal / std::hypot(horizontal, height);
    return timingSigmaNs * 1e-9 * rf::kSpeedOfLight / cosTheta;
}

} // namespace

class TestGeometryScreening : public QObject
{
    Q_OBJECT

private slots:
    void predictedSigmaMatchesTheClosedFormOnASquare()
    {
        // The emitter at the truth's altitude (50 m above the sensors), 15 ns: σ = cσ / cos θ.
        const PreparedData d = squareData(300.0, 100.0, 150.0);
        const PredictedSigma predicted(d, 15.0);
        QVERIFY(predicted.available());
        const double expected = squareCentreSigma(300.0, 50.0, 15.0);
        QVERIFY2(std::abs(predicted.at({ 0.0, 0.0 }, 5.0) - expected) < 1e-9 * expected,
            qPrintable(QStringLiteral("%1 vs %2").arg(predicted.at({ 0, 0 }, 5.0)).arg(expected)));
        // Linear in the timing σ, and larger away from the centre.
        const PredictedSigma doubled(d, 30.0);
        QVERIFY(std::abs(doubled.at({ 0, 0 }, 5.0) - 2 * expected) < 1e-9 * expected);
        QVERIFY(predicted.at({ 2000.0, 0.0 }, 5.0) > 10 * expected);

        // Without a truth altitude: the sensors' mean altitude + the nominal height.
        const PreparedData noAlt = squareData(300.0, 100.0, std::nan(""));
        const PredictedSigma nominal(noAlt, 15.0);
        QCOMPARE(nominal.altitudeAt(5.0), 100.0 + PredictedSigma::kNominalHeightM);
        const double expectedNominal = squareCentreSigma(300.0, PredictedSigma::kNominalHeightM, 15.0);
        QVERIFY(std::abs(nominal.at({ 0, 0 }, 5.0) - expectedNominal) < 1e-9 * expectedNominal);

        // Sensors without an altitude stand on 2 m masts on the ground (the first truth altitude).
        PreparedData noSensorAlt = squareData(300.0, std::nan(""), 150.0);
        const PredictedSigma masts(noSensorAlt, 15.0);
        QCOMPARE(masts.sensors()[0].z(), 150.0 + PredictedSigma::kMastM);

        // The truth altitude between samples is interpolated.
        PreparedData climbing = squareData(300.0, 100.0, 150.0);
        climbing.truthAlt = { 120.0, 160.0 };
        QCOMPARE(PredictedSigma(climbing, 15.0).altitudeAt(2.5), 130.0);

        // Fewer than 3 sensors: no prediction.
        PreparedData two = squareData(300.0, 100.0, 150.0);
        two.sensorsLocal.resize(2);
        QVERIFY(!PredictedSigma(two, 15.0).available());
        QVERIFY(std::isnan(PredictedSigma(two, 15.0).at({ 0, 0 }, 5.0)));
    }

    void projectKeysAreOptionalAndRangeChecked()
    {
        const QString path = QStringLiteral("/tmp/geometry.skytrace.json");
        const QByteArray base
            = R"({"skytrace": 1, "truth": {"path": "t.csv"}, "cleaning": {"max_error_m": 60)";
        auto plain = parseProject(base + "}}", path);
        QVERIFY(plain);
        QVERIFY(!plain->maxPredictedSigmaM && !plain->timingSigmaNs);
        QCOMPARE(plain->timingSigmaNsOrDefault(), 15.0);
        const QByteArray written = serializeProject(*plain, path);
        QVERIFY(!written.contains("max_predicted_sigma_m") && !written.contains("timing_sigma_ns"));

        auto set = parseProject(base + R"(, "max_predicted_sigma_m": 80, "timing_sigma_ns": 20}})", path);
        QVERIFY2(set, qPrintable(set ? QString() : set.error().toString()));
        QCOMPARE(*set->maxPredictedSigmaM, 80.0);
        QCOMPARE(*set->timingSigmaNs, 20.0);
        auto again = parseProject(serializeProject(*set, path), path);
        QVERIFY(again);
        QCOMPARE(*again->maxPredictedSigmaM, 80.0);
        QCOMPARE(*again->timingSigmaNs, 20.0);

        for (const QByteArray &bad :
            { QByteArray(R"(, "max_predicted_sigma_m": 0)"), QByteArray(R"(, "max_predicted_sigma_m": -5)"),
                QByteArray(R"(, "max_predicted_sigma_m": 2e7)"),
                QByteArray(R"(, "max_predicted_sigma_m": "x")"), QByteArray(R"(, "timing_sigma_ns": 0)"),
                QByteArray(R"(, "timing_sigma_ns": 5000)") }) {
            auto refused = parseProject(base + bad + "}}", path);
            QVERIFY2(!refused, bad.constData());
            const QString key = bad.contains("timing") ? QStringLiteral("cleaning.timing_sigma_ns")
                                                       : QStringLiteral("cleaning.max_predicted_sigma_m");
            QVERIFY2(refused.error().message.contains(key), qPrintable(refused.error().message));
        }
    }

    void theRuleNeedsSensorPositions()
    {
        Project project;
        project.maxPredictedSigmaM = 100.0;
        Simulated s = simulate(1, Project {});
        s.experiment.sensors.clear();
        auto refused = prepareData(s.experiment, project);
        QVERIFY(!refused);
        QVERIFY2(refused.error().message.contains(QStringLiteral("cleaning.max_predicted_sigma_m"))
                && refused.error().message.contains(QStringLiteral("needs sensor positions")),
            qPrintable(refused.error().message));
        // The timing key alone runs nothing and needs nothing.
        project.maxPredictedSigmaM.reset();
        project.timingSigmaNs = 20.0;
        QVERIFY(prepareData(s.experiment, project));
    }

    void ruleOffChangesNothing()
    {
        const Simulated s = simulate(3, Project {});
        const Project off;
        Project timingOnly;
        timingOnly.timingSigmaNs = 25.0;
        Project wide; // on, with a limit no estimate reaches
        wide.maxPredictedSigmaM = 1e7;
        const AnalysisResult a = analyze(s.data, off);
        const AnalysisResult b = analyze(s.data, timingOnly);
        const AnalysisResult c = analyze(s.data, wide);
        QCOMPARE(a.points.size(), b.points.size());
        QCOMPARE(a.points.size(), c.points.size());
        for (std::size_t i = 0; i < a.points.size(); ++i) {
            QCOMPARE(a.points[i].clean, b.points[i].clean);
            QCOMPARE(a.points[i].clean, c.points[i].clean);
            QVERIFY(std::isnan(a.points[i].predictedSigmaM) && std::isnan(b.points[i].predictedSigmaM));
            QVERIFY(!a.points[i].overPredictedSigma && !b.points[i].overPredictedSigma);
            QVERIFY(std::isfinite(c.points[i].predictedSigmaM));
        }
        QCOMPARE(a.cleanedAway, c.cleanedAway);
        QCOMPARE(a.cleanedByGeometry, 0);
        QCOMPARE(c.cleanedByGeometry, 0);
        QCOMPARE(a.rfClean.n, c.rfClean.n);
        QCOMPARE(a.rfClean.mean, c.rfClean.mean);

        // The report names the rule only when it is on (the timing key alone: only that key).
        const QJsonObject reportOff = buildReportJson(off, s.experiment, s.data, a, {});
        QVERIFY(!reportOff.value(QStringLiteral("counts"))
                     .toObject()
                     .contains(QStringLiteral("cleaned_by_geometry")));
        QCOMPARE(reportOff.value(QStringLiteral("cleaning")).toObject().size(), 1);
        const QJsonObject reportTiming = buildReportJson(timingOnly, s.experiment, s.data, b, {});
        QVERIFY(!reportTiming.value(QStringLiteral("counts"))
                     .toObject()
                     .contains(QStringLiteral("cleaned_by_geometry")));
        QCOMPARE(reportTiming.value(QStringLiteral("cleaning"))
                     .toObject()
                     .value(QStringLiteral("timing_sigma_ns"))
                     .toDouble(),
            25.0);
        const QJsonObject reportOn = buildReportJson(wide, s.experiment, s.data, c, {});
        QCOMPARE(reportOn.value(QStringLiteral("counts"))
                     .toObject()
                     .value(QStringLiteral("cleaned_by_geometry"))
                     .toInt(-1),
            0);
        QCOMPARE(reportOn.value(QStringLiteral("cleaning"))
                     .toObject()
                     .value(QStringLiteral("max_predicted_sigma_m"))
                     .toDouble(),
            1e7);
    }

    void elongatedLayoutFarSolutionsAreRemoved()
    {
        Project project;
        project.maxPredictedSigmaM = kLimitM;
        int far = 0, farRemoved = 0, others = 0, othersRemoved = 0, seeds = 0, cleanedByGeometry = 0;
        std::vector<double> sigmasOthers, sigmasFar;
        double farError[2] = { std::numeric_limits<double>::infinity(), 0.0 };
        for (quint64 seed = 1; seed <= 400 && far < 100; ++seed, ++seeds) {
            const Simulated s = simulate(seed, project);
            const AnalysisResult r = analyze(s.data, project);
            cleanedByGeometry += r.cleanedByGeometry;
            for (const PointResult &p : r.points) {
                QVERIFY(!std::isnan(p.predictedSigmaM)); // computed for every point with the rule on
                if (p.overPredictedSigma)
                    QVERIFY(!p.clean);
                if (p.rfError > 1000.0) {
                    ++far;
                    farRemoved += p.overPredictedSigma ? 1 : 0;
                    sigmasFar.push_back(p.predictedSigmaM);
                    farError[0] = std::min(farError[0], p.rfError);
                    farError[1] = std::max(farError[1], p.rfError);
                } else {
                    ++others;
                    othersRemoved += p.overPredictedSigma ? 1 : 0;
                    sigmasOthers.push_back(p.predictedSigmaM);
                }
            }
        }
        std::sort(sigmasOthers.begin(), sigmasOthers.end());
        std::sort(sigmasFar.begin(), sigmasFar.end());
        const auto q = [](const std::vector<double> &v, double f) {
            return v.empty() ? std::nan("") : v[std::size_t(f * double(v.size() - 1))];
        };
        const double share = double(othersRemoved) / double(others);
        qInfo("%d seeds: %d solutions > 1 km off (%.1f to %.1f km), %d removed; %d others, %d removed "
              "(%.2f %%); predicted sigma of the others: median %.1f m, p99 %.1f m, max %.1f m; of the far "
              "ones: min %.1f m, median %.1f m",
            seeds, far, farError[0] / 1000, farError[1] / 1000, farRemoved, others, othersRemoved,
            100.0 * share, q(sigmasOthers, 0.5), q(sigmasOthers, 0.99), q(sigmasOthers, 1.0),
            q(sigmasFar, 0.0), q(sigmasFar, 0.5));
        QVERIFY2(far >= 100, qPrintable(QString::number(far)));
        QCOMPARE(farRemoved, far);
        QVERIFY2(share <= 0.02, qPrintable(QString::number(share)));
        QCOMPARE(cleanedByGeometry, farRemoved + othersRemoved);
    }

private:
    // The limit: 1 km, the σ above which the simulator's own receiver model discards a solution
    // (sim::kMaxEstimateSigmaM, "the far branch of the hyperbolae"), here applied by the analysis.
    static constexpr double kLimitM = sim::kMaxEstimateSigmaM;
};

QTEST_GUILESS_MAIN(TestGeometryScreening)
#include "tst_geometryscreening.moc"
