// Consistency summary and divergence verdict of a filter run (issue #10): the criteria against closed
// forms on hand-made runs, a CT run that loses track on glitches against its clean twin, the false-alarm
// rate of a consistent CV filter over 200 Monte Carlo flights, the re-initialisation option, and the
// verdicts as the analysis, the project file and the report carry them.

#include "analysis/analysis.h"
#include "analysis/analysisrun.h"
#include "export/reportjson.h"
#include "project/project.h"
#include "tracking/chisquare.h"
#include "tracking/consistency.h"
#include "tracking/segmentfilter.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <random>

using namespace skytrace;

namespace {

const QString kDemoProject = QStringLiteral(SKYTRACE_SOURCE_DIR "/resources/demo/demo.skytrace.json");

// A constant-turn flight at 1 Hz: speed v, turn rate omega, RF noise sigma per axis; every
// `glitchEvery`-th point (0: none) is replaced by a glitch 80–200 m away (another emitter).
struct TurnFlight
{
    std::vector<Measurement> all, clean;
    std::vector<Eigen::Vector2d> truth;
};
TurnFlight turnFlight(int points, double v, double omega, double sigma, int glitchEvery, unsigned seed)
{
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, sigma);
    std::uniform_real_distribution<double> range(80.0, 200.0), angle(-M_PI, M_PI);
    TurnFlight f;
    const double radius = v / omega;
    for (int k = 0; k < points; ++k) {
        const double t = k;
        const Eigen::Vector2d p(radius * std::sin(omega * t), radius * (1.0 - std::cos(omega * t)));
        f.truth.push_back(p);
        Eigen::Vector2d z = p + Eigen::Vector2d(noise(rng), noise(rng));
        const bool glitch = glitchEvery > 0 && k > 2 && k % glitchEvery == 0;
        if (glitch) {
            const double a = angle(rng);
            z = p + range(rng) * Eigen::Vector2d(std::cos(a), std::sin(a));
        }
        f.all.push_back({ t, z });
        if (!glitch)
            f.clean.push_back({ t, z });
    }
    return f;
}

FilterSettings ctSettings(double sigma)
{
    FilterSettings s;
    s.model = MotionModel::CT;
    s.q = { 0.05, 0.05, 1e-4 };
    s.r = { sigma * sigma, sigma * sigma };
    return s;
}

// A hand-made run: n points at rest with the given NIS values.
std::vector<FilterPoint> runWithNis(const std::vector<double> &nis)
{
    std::vector<FilterPoint> run(nis.size());
    for (std::size_t i = 0; i < nis.size(); ++i)
        run[i].nis = nis[i];
    return run;
}

} // namespace

class TestDivergence : public QObject
{
    Q_OBJECT

private slots:
    void nisWindowBoundIsTheChiSquareQuantile()
    {
        // Ten NIS values of a consistent filter sum to χ²₂₀: the 99.9 % bound of their mean is
        // χ²₂₀(0.999)/10 = 45.3147/10.
        DivergenceCriteria criteria;
        QCOMPARE(criteria.nisWindow, 10);
        const double bound = chiSquareQuantile(20, 0.999) / 10.0;
        QVERIFY(std::abs(bound - 4.53147) < 1e-4);
        std::vector<double> nis(30, 2.0); // mean 2: consistent
        nis[0] = kNaN; // the first point has no NIS
        RunConsistency c = assessConsistency(runWithNis(nis), MotionModel::CV, criteria);
        QVERIFY(!c.diverged());
        QCOMPARE(c.nisCount, 29);
        QCOMPARE(c.nisMean, 2.0);
        QCOMPARE(c.nisOutside95, 0.0); // 2 lies inside [0.0506, 7.378]
        // Raise ten consecutive values so that their mean is just above the bound, then just below.
        for (int i = 11; i <= 20; ++i)
            nis[std::size_t(i)] = bound + 1e-6;
        c = assessConsistency(runWithNis(nis), MotionModel::CV, criteria);
        QVERIFY(c.diverged());
        QCOMPARE(c.reason, DivergenceReason::Nis);
        QCOMPARE(c.firstIndex, 20); // the last point of the first offending window
        QVERIFY(std::abs(c.bound - bound) < 1e-12);
        for (int i = 11; i <= 20; ++i)
            nis[std::size_t(i)] = bound - 1e-6;
        QVERIFY(!assessConsistency(runWithNis(nis), MotionModel::CV, criteria).diverged());
    }

    void shareOutsideTheTwoSidedInterval()
    {
        // [χ²₂(0.025), χ²₂(0.975)] = [−2 ln 0.975, −2 ln 0.025] = [0.0506, 7.3778].
        const std::vector<double> nis { kNaN, 0.01, 0.06, 3.0, 7.3, 7.5, 1.0, 2.0 };
        const RunConsistency c = assessConsistency(runWithNis(nis), MotionModel::CV, {});
        QCOMPARE(c.nisCount, 7);
        QCOMPARE(c.nisOutside95, 2.0 / 7.0); // 0.01 below, 7.5 above
    }

    void physicalBounds()
    {
        std::vector<FilterPoint> run = runWithNis(std::vector<double>(12, 1.0));
        run[5].state(kVx) = 30.0;
        run[5].state(kVy) = 30.0; // 42.4 m/s > 40
        RunConsistency c = assessConsistency(run, MotionModel::CV, {});
        QCOMPARE(c.reason, DivergenceReason::Speed);
        QCOMPARE(c.firstIndex, 5);
        QVERIFY(std::abs(c.value - std::sqrt(1800.0)) < 1e-12);
        QCOMPARE(divergenceReasonKey(c.reason), QStringLiteral("speed"));
        run[5].state(kVy) = 0.0;
        run[3].state(kOmega) = -1.6;
        QVERIFY(!assessConsistency(run, MotionModel::CV, {}).diverged()); // ω is not a CV state
        c = assessConsistency(run, MotionModel::CT, {});
        QCOMPARE(c.reason, DivergenceReason::TurnRate);
        QCOMPARE(c.firstIndex, 3);
        QVERIFY(c.description().contains(QStringLiteral("1.60 rad/s > 1.5 rad/s")));
    }

    void ctOnGlitchesDivergesAndItsCleanRunDoesNot()
    {
        // A 15 m/s, 0.25 rad/s turn at 1 Hz with 7 m RF noise and a glitch every 8th point: the raw
        // run is flagged, the same segment's clean run (glitches removed) is not.
        const TurnFlight f = turnFlight(60, 15.0, 0.25, 7.0, 8, 11);
        const FilterSettings s = ctSettings(7.0);
        std::vector<FilterPoint> out;
        runSegmentFilter(f.all, s, out, nullptr);
        const RunConsistency raw = assessConsistency(out, MotionModel::CT, {});
        QVERIFY2(raw.diverged(), "the raw CT run on glitches must be flagged");
        runSegmentFilter(f.clean, s, out, nullptr);
        const RunConsistency clean = assessConsistency(out, MotionModel::CT, {});
        QVERIFY2(!clean.diverged(), qPrintable(clean.description()));
        QVERIFY(clean.nisMean < 3.0);
    }

    void consistentCvRunsAreRarelyFlagged()
    {
        // 200 Monte Carlo flights of the CV model itself (continuous white-noise acceleration q,
        // measurement noise r, 1 Hz, 60 s) filtered with the true q and r: a consistent filter, so
        // the verdict is a false alarm; at most 5 % may be flagged.
        const double q = 0.5, r = 50.0, T = 1.0;
        std::mt19937 rng(2026);
        std::normal_distribution<double> n01(0.0, 1.0);
        FilterSettings s;
        s.model = MotionModel::CV;
        s.q = { q, q, 0.0 };
        s.r = { r, r };
        int flagged = 0;
        std::vector<FilterPoint> out;
        for (int run = 0; run < 200; ++run) {
            // Initial velocity from the filter's prior N(0, σ_v²) per axis.
            Eigen::Vector4d x(0, 0, s.init.sigmaV * n01(rng), s.init.sigmaV * n01(rng));
            std::vector<Measurement> z;
            for (int k = 0; k < 60; ++k) {
                if (k > 0) {
                    // Exact discretisation: per axis [p, v] += Φ and noise with covariance
                    // q·[[T³/3, T²/2], [T²/2, T]] through its Cholesky factor.
                    for (int axis = 0; axis < 2; ++axis) {
                        const double a = n01(rng), b = n01(rng);
                        const double l11 = std::sqrt(T * T * T / 3), l21 = (T * T / 2) / l11;
                        const double l22 = std::sqrt(T - l21 * l21);
                        x(axis) += x(axis + 2) * T + std::sqrt(q) * l11 * a;
                        x(axis + 2) += std::sqrt(q) * (l21 * a + l22 * b);
                    }
                }
                z.push_back({ k * T,
                    Eigen::Vector2d(x(0) + std::sqrt(r) * n01(rng), x(1) + std::sqrt(r) * n01(rng)) });
            }
            runSegmentFilter(z, s, out, nullptr);
            flagged += assessConsistency(out, MotionModel::CV, {}).diverged() ? 1 : 0;
        }
        qInfo("consistent CV runs flagged: %d of 200", flagged);
        QVERIFY2(flagged <= 10, qPrintable(QString::number(flagged)));
    }

    void theAnalysisCarriesTheVerdicts()
    {
        // On the demo: every filtered segment has a raw and a clean verdict with k in the segment;
        // the raw runs see the glitches, the clean runs must not all be flagged.
        Expected<Project> project = loadProject(kDemoProject);
        QVERIFY(project);
        Expected<AnalysisRun> run = runAnalysis(*project);
        QVERIFY(run);
        const AnalysisResult &r = run->result;
        int filtered = 0;
        int rawDiverged = 0, cleanDiverged = 0;
        for (const SegmentResult &s : r.segments) {
            if (s.model == SegmentModel::Excluded) {
                QVERIFY(!s.consistencyRaw.ran && !s.consistencyClean.ran);
                continue;
            }
            ++filtered;
            QVERIFY(s.consistencyRaw.ran);
            QVERIFY(std::isfinite(s.consistencyRaw.nisMean));
            for (const RunConsistency *c : { &s.consistencyRaw, &s.consistencyClean }) {
                if (!c->diverged())
                    continue;
                QVERIFY(c->firstK >= s.firstPoint + 1 && c->firstK <= s.lastPoint + 1);
                QVERIFY(!c->description().isEmpty());
            }
            rawDiverged += s.consistencyRaw.diverged();
            cleanDiverged += s.consistencyClean.diverged();
        }
        qInfo("demo: %d filtered segments, raw runs flagged %d, clean runs flagged %d", filtered, rawDiverged,
            cleanDiverged);
        QCOMPARE(r.divergedRaw, rawDiverged);
        QCOMPARE(r.divergedClean, cleanDiverged);
        QVERIFY(cleanDiverged < filtered);

        const QJsonObject report = buildReportJson(run->project, *run->experiment, *run->data, r);
        const QJsonArray segments = report.value(QStringLiteral("segments")).toArray();
        for (int i = 0; i < segments.size(); ++i) {
            const QJsonObject o = segments[i].toObject();
            const SegmentResult &s = r.segments[std::size_t(i)];
            if (s.model == SegmentModel::Excluded) {
                QVERIFY(!o.contains(QStringLiteral("consistency")));
                continue;
            }
            const QJsonObject c = o.value(QStringLiteral("consistency")).toObject();
            for (const char *key : { "raw", "clean" }) {
                const QJsonObject run = c.value(QLatin1String(key)).toObject();
                for (const char *field : { "nis_mean", "nis_outside_95", "diverged", "reason", "first_k" })
                    QVERIFY2(run.contains(QLatin1String(field)), field);
            }
            const QJsonObject raw = c.value(QStringLiteral("raw")).toObject();
            QCOMPARE(raw.value(QStringLiteral("diverged")).toBool(), s.consistencyRaw.diverged());
            QCOMPARE(raw.value(QStringLiteral("nis_mean")).toDouble(), s.consistencyRaw.nisMean);
            if (s.consistencyRaw.diverged()) {
                QCOMPARE(raw.value(QStringLiteral("first_k")).toInt(), s.consistencyRaw.firstK);
                QCOMPARE(raw.value(QStringLiteral("reason")).toString(),
                    divergenceReasonKey(s.consistencyRaw.reason));
            } else {
                QVERIFY(raw.value(QStringLiteral("first_k")).isNull());
            }
        }
    }

    void reinitializationRestartsWhereTheRunDiverged()
    {
        // A CT run that reaches an absurd turn rate: with filter.divergence.reinitialize it restarts
        // there and its later errors drop; the verdict keeps the first divergence.
        Expected<Project> project = loadProject(kDemoProject);
        QVERIFY(project);
        // Make every CT segment's q absurdly loose in ω so that the raw runs spin off.
        for (Segment &s : project->segments)
            if (s.model == MotionModel::CT)
                s.q = ProcessNoise { 0.5, 0.5, 5.0 };
        Expected<AnalysisRun> plain = runAnalysis(*project);
        QVERIFY(plain);
        project->filter.divergence.reinitialize = true;
        Expected<AnalysisRun> restarted = runAnalysis(*project);
        QVERIFY(restarted);
        int restarts = 0;
        for (std::size_t i = 0; i < plain->result.segments.size(); ++i) {
            const SegmentResult &a = plain->result.segments[i];
            const SegmentResult &b = restarted->result.segments[i];
            QCOMPARE(b.consistencyRaw.diverged(), a.consistencyRaw.diverged());
            QCOMPARE(b.consistencyRaw.firstK, a.consistencyRaw.firstK);
            restarts += b.consistencyRaw.reinitializations;
            if (!a.consistencyRaw.diverged())
                QCOMPARE(b.statistics(Estimator::EkfRaw).mean,
                    a.statistics(Estimator::EkfRaw).mean); // untouched where nothing diverged
        }
        qInfo("restarts: %d", restarts);
        QVERIFY(restarts > 0);
        // The option is off by default so the paper's numbers stay reproducible.
        QVERIFY(!Project().filter.divergence.reinitialize);
    }

    void projectFileKeys()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("p.skytrace.json"));
        Expected<Project> project = loadProject(kDemoProject);
        QVERIFY(project);
        project->filter.divergence.maxSpeedMps = 25;
        project->filter.divergence.maxTurnRateRadps = 0.8;
        project->filter.divergence.reinitialize = true;
        QVERIFY(saveProject(*project, path));
        Expected<Project> back = loadProject(path);
        QVERIFY2(back, qPrintable(back ? QString() : back.error().toString()));
        QCOMPARE(back->filter.divergence, project->filter.divergence);
        // A bad bound is refused naming its key.
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QJsonObject root = QJsonDocument::fromJson(f.readAll()).object();
        f.close();
        QJsonObject filter = root.value(QStringLiteral("filter")).toObject();
        filter.insert(QStringLiteral("bounds"), QJsonObject { { QStringLiteral("max_speed_mps"), -1 } });
        root.insert(QStringLiteral("filter"), filter);
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(QJsonDocument(root).toJson());
        f.close();
        Expected<Project> bad = loadProject(path);
        QVERIFY(!bad);
        QVERIFY2(bad.error().toString().contains(QStringLiteral("bounds.max_speed_mps")),
            qPrintable(bad.error().toString()));
    }
};

QTEST_GUILESS_MAIN(TestDivergence)
#include "tst_divergence.moc"
