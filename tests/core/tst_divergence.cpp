// The verdicts on a filter run (issue #27, consistency.h): outliers, inconsistent and lost track
// against closed forms on hand-made runs; their false-alarm rates over 200 Monte Carlo flights per
// case at 20–600 s (matched filter, with and without 10 % glitches); a CV filter with a thousandth of
// the needed q on a turn and a CT run whose ω runs away, found with the first k within 5 points of
// the departure; the re-initialisation option; and the verdicts as the analysis, the project file
// and the report carry them.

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

// A flight at 1 Hz with its measurements and truth.
struct Flight
{
    std::vector<Measurement> z;
    std::vector<Eigen::Vector2d> truth;
    std::vector<bool> glitch;
};

// Replaces measurement k by a glitch 80–400 m away (another emitter) with probability `rate`.
void addGlitches(Flight &f, double rate, std::mt19937 &rng)
{
    std::uniform_real_distribution<double> u(0.0, 1.0);
    f.glitch.assign(f.z.size(), false);
    for (std::size_t k = 1; k < f.z.size(); ++k)
        if (u(rng) < rate) {
            const double a = 2 * M_PI * u(rng), d = 80.0 + 320.0 * u(rng);
            f.z[k].z = f.truth[k] + d * Eigen::Vector2d(std::cos(a), std::sin(a));
            f.glitch[k] = true;
        }
}

// The CV model itself: continuous white-noise acceleration q, measurement noise r, the initial
// velocity from the filter's prior N(0, sigmaV²) per axis; exact discretisation.
Flight cvFlight(int points, double q, double r, double sigmaV, std::mt19937 &rng)
{
    std::normal_distribution<double> n01(0.0, 1.0);
    const double T = 1.0;
    const double l11 = std::sqrt(T * T * T / 3), l21 = (T * T / 2) / l11, l22 = std::sqrt(T - l21 * l21);
    Eigen::Vector4d x(0, 0, sigmaV * n01(rng), sigmaV * n01(rng));
    Flight f;
    for (int k = 0; k < points; ++k) {
        if (k > 0)
            for (int axis = 0; axis < 2; ++axis) {
                const double a = n01(rng), b = n01(rng);
                x(axis) += x(axis + 2) * T + std::sqrt(q) * l11 * a;
                x(axis + 2) += std::sqrt(q) * (l21 * a + l22 * b);
            }
        f.truth.emplace_back(x(0), x(1));
        f.z.push_back({ k * T, f.truth.back() + std::sqrt(r) * Eigen::Vector2d(n01(rng), n01(rng)) });
    }
    f.glitch.assign(f.z.size(), false);
    return f;
}

// Straight at v for `straight` seconds, then a turn at omega (rad/s); RF noise sigma per axis.
Flight turnFlight(int points, int straight, double v, double omega, double sigma, std::mt19937 &rng)
{
    std::normal_distribution<double> n01(0.0, 1.0);
    Flight f;
    Eigen::Vector2d p(0, 0);
    double heading = 0;
    for (int k = 0; k < points; ++k) {
        if (k > 0) {
            if (k <= straight) {
                p += v * Eigen::Vector2d(std::cos(heading), std::sin(heading));
            } else {
                p += v / omega
                    * Eigen::Vector2d(std::sin(heading + omega) - std::sin(heading),
                        std::cos(heading) - std::cos(heading + omega));
                heading += omega;
            }
        }
        f.truth.push_back(p);
        f.z.push_back({ double(k), p + sigma * Eigen::Vector2d(n01(rng), n01(rng)) });
    }
    f.glitch.assign(f.z.size(), false);
    return f;
}

// The verdicts on a run of `settings` over the flight, with its outlier screen.
RunConsistency judge(const Flight &f, const FilterSettings &settings, std::vector<FilterPoint> &run,
    const DivergenceCriteria &criteria = {})
{
    std::vector<FilterPoint> screen;
    runSegmentFilter(f.z, settings, run, nullptr);
    runSegmentFilter(f.z, outlierScreenSettings(settings, criteria), screen, nullptr);
    return assessConsistency(run, screen, settings.model, criteria);
}

// The departure, by the truth: the first of 5 points in a row whose position NEES exceeds χ²₂(0.999).
int departure(const std::vector<FilterPoint> &run, const Flight &f)
{
    const double bound = chiSquareQuantile(2, 0.999);
    int inRow = 0;
    for (std::size_t k = 0; k < run.size(); ++k) {
        inRow = positionNees(f.truth[k], run[k]) > bound ? inRow + 1 : 0;
        if (inRow == 5)
            return int(k) - 4;
    }
    return -1;
}

// Hand-made runs: n points at rest with the given NIS values (NaN: none).
std::vector<FilterPoint> runWithNis(const std::vector<double> &nis)
{
    std::vector<FilterPoint> run(nis.size());
    for (std::size_t i = 0; i < nis.size(); ++i)
        run[i].nis = nis[i];
    return run;
}

FilterSettings cvSettings(double q, double r)
{
    FilterSettings s;
    s.model = MotionModel::CV;
    s.q = { q, q, 0.0 };
    s.r = { r, r };
    return s;
}

} // namespace

class TestDivergence : public QObject
{
    Q_OBJECT

private slots:
    void inconsistencyAgainstClosedForms()
    {
        // Consistent: 30 values of 2 (the mean of χ²₂).
        DivergenceCriteria criteria;
        QCOMPARE(criteria.nisWindow, 10);
        QCOMPARE(criteria.falseAlarm, 0.01);
        std::vector<double> nis(30, 2.0);
        nis[0] = kNaN; // the first point has no NIS
        const auto run = runWithNis(nis);
        RunConsistency c = assessConsistency(run, run, MotionModel::CV, criteria);
        QVERIFY(!c.inconsistent && !c.lost());
        QCOMPARE(c.nisCount, 29);
        QCOMPARE(c.nisMean, 2.0);
        QCOMPARE(c.nisOutside95, 0.0); // 2 lies inside [0.0506, 7.378]
        // The segment's mean: the sum of 29 values is χ²₅₈; two-sided at half the false alarm.
        const double high = chiSquareQuantile(58, 1.0 - 0.01 / 4) / 29;
        const double low = chiSquareQuantile(58, 0.01 / 4) / 29;
        std::fill(nis.begin() + 1, nis.end(), high + 1e-9);
        ConsistencyFinding f = findInconsistency(runWithNis(nis), criteria);
        QCOMPARE(f.reason, DivergenceReason::NisMeanHigh);
        QVERIFY(std::abs(f.bound - high) < 1e-9);
        std::fill(nis.begin() + 1, nis.end(), high - 1e-6);
        QCOMPARE(findInconsistency(runWithNis(nis), criteria).reason == DivergenceReason::NisMeanHigh, false);
        std::fill(nis.begin() + 1, nis.end(), low - 1e-9);
        f = findInconsistency(runWithNis(nis), criteria);
        QCOMPARE(f.reason, DivergenceReason::NisMeanLow);
        QVERIFY(std::abs(f.bound - low) < 1e-9);
        // One window: 100 values of 1.8 (the mean inside its interval) with ten raised to just above
        // the window's bound, χ²₂₀(1 − α/2/91)/10 for the 91 windows of 10.
        nis.assign(101, 1.8);
        nis[0] = kNaN;
        const double window = chiSquareQuantile(20, 1.0 - 0.01 / 2 / 91) / 10;
        for (int i = 41; i <= 50; ++i)
            nis[std::size_t(i)] = window + 1e-6;
        f = findInconsistency(runWithNis(nis), criteria);
        QCOMPARE(f.reason, DivergenceReason::NisWindow);
        QCOMPARE(f.index, 50); // the last point of the first offending window
        QVERIFY(std::abs(f.bound - window) < 1e-9);
        for (int i = 41; i <= 50; ++i)
            nis[std::size_t(i)] = window - 1e-4;
        QVERIFY(!findInconsistency(runWithNis(nis), criteria));
        // Refused and restarted points are not tested (their NIS is what the gate refused).
        auto refused = runWithNis(std::vector<double>(30, 2.0));
        refused[7].nis = 1e6;
        refused[7].gated = true;
        QVERIFY(!findInconsistency(refused, criteria));
    }

    void shareOutsideTheTwoSidedInterval()
    {
        // [χ²₂(0.025), χ²₂(0.975)] = [−2 ln 0.975, −2 ln 0.025] = [0.0506, 7.3778].
        const auto run = runWithNis(std::vector<double> { kNaN, 0.01, 0.06, 3.0, 7.3, 7.5, 1.0, 2.0 });
        const RunConsistency c = assessConsistency(run, run, MotionModel::CV, {});
        QCOMPARE(c.nisCount, 7);
        QCOMPARE(c.nisOutside95, 2.0 / 7.0); // 0.01 below, 7.5 above
    }

    // The mean the inconsistency test reads is the screen's accepted points' (RunConsistency::
    // testedNisMean, which the NIS figure shows): a screen that restarted on a start-up transient
    // leaves it out, while nisMean is the run's own.
    void testedMeanIsTheScreensAcceptedPoints()
    {
        const auto run = runWithNis(std::vector<double> { kNaN, 20.0, 9.0, 1.0, 1.0, 0.5, 0.5 });
        auto screen = run;
        screen[1].reinitialized = true; // refused while unconfirmed: a restart
        screen[1].restart = RestartCause::Unconfirmed;
        screen[2].nis = kNaN; // the restart's first point has no innovation
        screen[5].gated = true;
        const RunConsistency c = assessConsistency(run, screen, MotionModel::CV, {});
        QCOMPARE(c.nisCount, 6);
        QCOMPARE(c.nisMean, 32.0 / 6.0);
        QCOMPARE(c.testedNisCount, 3); // k = 3, 4, 6
        QCOMPARE(c.testedNisMean, 2.5 / 3.0);
        // No accepted point: no tested mean.
        auto none = screen;
        for (FilterPoint &p : none)
            p.gated = true;
        const RunConsistency d = assessConsistency(run, none, MotionModel::CV, {});
        QCOMPARE(d.testedNisCount, 0);
        QVERIFY(std::isnan(d.testedNisMean));
    }

    void lostTrackAgainstClosedForms()
    {
        const DivergenceCriteria criteria; // w = 10: two give-ups within 20 points
        const auto run = runWithNis(std::vector<double>(80, 2.0));
        // The screen gives up once (refusals from k = 10, restart at 12): a burst of glitches, no loss.
        auto screen = run;
        screen[10].gated = screen[11].gated = true;
        screen[12].reinitialized = true;
        screen[12].restart = RestartCause::Refused;
        RunConsistency c = assessConsistency(run, screen, MotionModel::CV, criteria);
        QVERIFY(!c.lost());
        QCOMPARE(c.outliers, 2);
        QCOMPARE(c.outlierIndex, (std::vector<int> { 10, 11 }));
        // Again 21 points later: still no loss; 20 points later: lost from the first refusal (k = 10).
        screen[33].gated = true;
        screen[34].reinitialized = true;
        screen[34].restart = RestartCause::Refused;
        QVERIFY(!assessConsistency(run, screen, MotionModel::CV, criteria).lost());
        screen[33].gated = false;
        screen[34] = run[34];
        screen[31].gated = true;
        screen[32].reinitialized = true;
        screen[32].restart = RestartCause::Speed;
        c = assessConsistency(run, screen, MotionModel::CV, criteria);
        QVERIFY(c.lost());
        QCOMPARE(c.lostTrack.reason, DivergenceReason::Innovations);
        QCOMPARE(c.lostTrack.index, 10);
        QCOMPARE(divergenceReasonKey(c.lostTrack.reason), QStringLiteral("innovations"));
        // Restarts that are no give-up (the point after a start refuting it) do not count.
        screen = run;
        screen[5].reinitialized = screen[6].reinitialized = true;
        screen[5].restart = screen[6].restart = RestartCause::Unconfirmed;
        QVERIFY(!assessConsistency(run, screen, MotionModel::CV, criteria).lost());

        // The run itself over the speed bound for 9 points in a row: a transient; for 10: lost from
        // the first. ω counts for CT only.
        auto fast = run;
        for (int k = 20; k < 29; ++k)
            fast[std::size_t(k)].state(kVx) = 45.0;
        QVERIFY(!assessConsistency(fast, run, MotionModel::CV, criteria).lost());
        fast[29].state(kVx) = 45.0;
        c = assessConsistency(fast, run, MotionModel::CV, criteria);
        QCOMPARE(c.lostTrack.reason, DivergenceReason::Speed);
        QCOMPARE(c.lostTrack.index, 20);
        auto spinning = run;
        for (int k = 3; k < 13; ++k)
            spinning[std::size_t(k)].state(kOmega) = -1.6;
        QVERIFY(!assessConsistency(spinning, run, MotionModel::CV, criteria).lost()); // ω: no CV state
        c = assessConsistency(spinning, run, MotionModel::CT, criteria);
        QCOMPARE(c.lostTrack.reason, DivergenceReason::TurnRate);
        QCOMPARE(c.lostTrack.index, 3);
        c.lostTrack.firstK = 4;
        QCOMPARE(c.lostTrack.description(), QStringLiteral("turn rate above 1.5 rad/s from k = 4"));
        // A non-finite state is lost at once.
        auto broken = run;
        broken[40].state(kX) = kNaN;
        c = assessConsistency(broken, run, MotionModel::CV, criteria);
        QCOMPARE(c.lostTrack.reason, DivergenceReason::NonFinite);
        QCOMPARE(c.lostTrack.index, 40);
    }

    void falseAlarmsDoNotGrowWithLength_data()
    {
        QTest::addColumn<int>("seconds");
        QTest::addColumn<double>("glitchRate");
        for (const int seconds : { 20, 60, 200, 600 }) {
            QTest::addRow("%d s", seconds) << seconds << 0.0;
            QTest::addRow("%d s, 10 %% glitches", seconds) << seconds << 0.1;
        }
    }
    void falseAlarmsDoNotGrowWithLength()
    {
        // 200 Monte Carlo flights of the CV model filtered with the true q and r (q = 0.05 m²/s³,
        // σ = 7 m, initial speed from the filter's prior σ_v = 3 m/s: the flights stay under the
        // 40 m/s bound). No glitches: inconsistent or lost track is a false alarm, at most 5 % at
        // every length. 10 % glitches (80–400 m away): the raw run loses track on at most 5 %, and the
        // glitches are counted as outliers.
        QFETCH(int, seconds);
        QFETCH(double, glitchRate);
        FilterSettings s = cvSettings(0.05, 49.0);
        s.init.sigmaV = 3.0;
        std::mt19937 rng(2026 + seconds + int(glitchRate * 100));
        int inconsistent = 0, lost = 0, glitches = 0, glitchesCounted = 0, outliers = 0;
        std::vector<FilterPoint> out;
        for (int i = 0; i < 200; ++i) {
            Flight f = cvFlight(seconds, 0.05, 49.0, 3.0, rng);
            addGlitches(f, glitchRate, rng);
            const RunConsistency c = judge(f, s, out);
            inconsistent += bool(c.inconsistent) && !c.lost();
            lost += c.lost();
            outliers += c.outliers;
            for (std::size_t k = 0; k < f.glitch.size(); ++k)
                if (f.glitch[k]) {
                    ++glitches;
                    glitchesCounted += std::count(c.outlierIndex.begin(), c.outlierIndex.end(), int(k)) > 0;
                }
        }
        qInfo(
            "%d s, glitches %.0f %%: inconsistent %d, lost track %d of 200; outliers %d, of the %d glitches "
            "%d counted",
            seconds, 100 * glitchRate, inconsistent, lost, outliers, glitches, glitchesCounted);
        QVERIFY2(lost <= 10, qPrintable(QString::number(lost)));
        if (glitchRate == 0.0) {
            QVERIFY2(inconsistent + lost <= 10, qPrintable(QString::number(inconsistent + lost)));
        } else {
            QVERIFY2(glitchesCounted >= 0.95 * glitches,
                qPrintable(QStringLiteral("%1 of %2").arg(glitchesCounted).arg(glitches)));
        }
    }

    void aCvFilterOnATurnLosesTrack()
    {
        // 40 s straight at 10 m/s, then a 0.3 rad/s turn (3 m/s²) for 80 s, σ = 5 m. A CV filter
        // with q = 9 m²/s³ (a² T) follows it; one with a thousandth of that cannot: lost track on
        // at least 95 % of 200 flights, first k within 5 points of the departure the truth shows.
        std::mt19937 rng(27);
        int lostTight = 0, within = 0, lostLoose = 0;
        std::vector<FilterPoint> out;
        for (int i = 0; i < 200; ++i) {
            const Flight f = turnFlight(120, 40, 10.0, 0.3, 5.0, rng);
            const RunConsistency tight = judge(f, cvSettings(0.009, 25.0), out);
            const int departed = departure(out, f);
            if (tight.lost()) {
                ++lostTight;
                within += departed >= 0 && std::abs(tight.lostTrack.index - departed) <= 5;
            }
            lostLoose += judge(f, cvSettings(9.0, 25.0), out).lost();
        }
        qInfo("CV q/1000 on a turn: lost %d of 200, first k within 5 of the departure %d; q matched: lost %d",
            lostTight, within, lostLoose);
        QVERIFY(lostTight >= 190);
        QVERIFY(within >= 190);
        QVERIFY(lostLoose <= 10);
    }

    void aCtRunWhoseTurnRateRunsAwayLosesTrack()
    {
        // A 15 m/s, 0.25 rad/s turn at 1 Hz with 7 m noise and 12.5 % glitches, a CT filter with
        // q_ω = 5 rad²/s³: ω runs away. Lost track on at least 95 % of 200 flights, first k within 5
        // points of the first |ω| over the bound; the same filter with q_ω = 1e-4 on the clean
        // flight keeps the track.
        std::mt19937 rng(11);
        FilterSettings loose;
        loose.model = MotionModel::CT;
        loose.q = { 0.05, 0.05, 5.0 };
        loose.r = { 49.0, 49.0 };
        FilterSettings tight = loose;
        tight.q.third = 1e-4;
        int lost = 0, within = 0, cleanLost = 0;
        std::vector<FilterPoint> out;
        for (int i = 0; i < 200; ++i) {
            Flight f = turnFlight(60, 0, 15.0, 0.25, 7.0, rng);
            cleanLost += judge(f, tight, out).lost();
            addGlitches(f, 0.125, rng);
            const RunConsistency c = judge(f, loose, out);
            int departed = -1;
            for (std::size_t k = 0; k < out.size() && departed < 0; ++k)
                if (std::abs(out[k].state(kOmega)) > DivergenceCriteria {}.maxTurnRateRadps)
                    departed = int(k);
            if (c.lost()) {
                ++lost;
                within += departed >= 0 && std::abs(c.lostTrack.index - departed) <= 5;
            }
        }
        qInfo("CT with runaway omega: lost %d of 200, within 5 points %d; clean CT lost %d", lost, within,
            cleanLost);
        QVERIFY(lost >= 190);
        QVERIFY(within >= 190);
        QVERIFY(cleanLost <= 10);
    }

    void theAnalysisCarriesTheVerdicts()
    {
        // On the demo: every filtered segment has a raw and a clean verdict with k in the segment; the
        // raw runs' outliers are the glitches; the timeline hatches (SegmentResult::lostTrack) only
        // where a run lost track.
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
                for (const ConsistencyFinding *f : { &c->lostTrack, &c->inconsistent }) {
                    if (!*f)
                        continue;
                    if (f->index >= 0)
                        QVERIFY(f->firstK >= s.firstPoint + 1 && f->firstK <= s.lastPoint + 1);
                    QVERIFY(!f->description().isEmpty());
                }
            }
            QCOMPARE(s.lostTrack(), s.consistencyRaw.lost() || s.consistencyClean.lost());
            rawDiverged += s.consistencyRaw.lost();
            cleanDiverged += s.consistencyClean.lost();
            qInfo("%s: raw %d outliers%s%s; clean%s%s", qPrintable(s.segment.name), s.consistencyRaw.outliers,
                s.consistencyRaw.inconsistent ? ", inconsistent" : "",
                s.consistencyRaw.lost() ? ", LOST" : "",
                s.consistencyClean.inconsistent ? " inconsistent" : "",
                s.consistencyClean.lost() ? " LOST" : "");
        }
        qInfo("demo: %d filtered segments, raw runs lost track %d, clean runs %d", filtered, rawDiverged,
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
                for (const char *field : { "nis_mean", "nis_outside_95", "outliers", "inconsistent",
                         "lost_track", "first_k", "reason", "diverged" })
                    QVERIFY2(run.contains(QLatin1String(field)), field);
            }
            const QJsonObject raw = c.value(QStringLiteral("raw")).toObject();
            QCOMPARE(raw.value(QStringLiteral("lost_track")).toBool(), s.consistencyRaw.lost());
            QCOMPARE(
                raw.value(QStringLiteral("diverged")).toBool(), s.consistencyRaw.lost()); // for one version
            QCOMPARE(raw.value(QStringLiteral("inconsistent")).toBool(), bool(s.consistencyRaw.inconsistent));
            QCOMPARE(raw.value(QStringLiteral("outliers")).toInt(), s.consistencyRaw.outliers);
            QCOMPARE(raw.value(QStringLiteral("nis_mean")).toDouble(), s.consistencyRaw.nisMean);
            const ConsistencyFinding &f = s.consistencyRaw.primary();
            if (f) {
                QCOMPARE(raw.value(QStringLiteral("reason")).toString(), divergenceReasonKey(f.reason));
                if (f.firstK > 0)
                    QCOMPARE(raw.value(QStringLiteral("first_k")).toInt(), f.firstK);
            } else {
                QVERIFY(raw.value(QStringLiteral("first_k")).isNull());
                QVERIFY(raw.value(QStringLiteral("reason")).isNull());
            }
        }
    }

    void reinitializationRestartsWhereTheRunDiverged()
    {
        // A CT run that reaches an absurd turn rate: with filter.divergence.reinitialize it restarts
        // where it lost track; the verdict keeps the first loss.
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
            QCOMPARE(b.consistencyRaw.lost(), a.consistencyRaw.lost());
            QCOMPARE(b.consistencyRaw.lostTrack.firstK, a.consistencyRaw.lostTrack.firstK);
            restarts += b.consistencyRaw.reinitializations;
            if (!a.consistencyRaw.lost())
                QCOMPARE(b.statistics(Estimator::EkfRaw).mean,
                    a.statistics(Estimator::EkfRaw).mean); // untouched where the track was kept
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
        project->filter.divergence.falseAlarm = 0.05;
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
        // So is a false-alarm probability outside (0, 0.5].
        filter.remove(QStringLiteral("bounds"));
        filter.insert(QStringLiteral("divergence"), QJsonObject { { QStringLiteral("false_alarm"), 0.7 } });
        root.insert(QStringLiteral("filter"), filter);
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(QJsonDocument(root).toJson());
        f.close();
        bad = loadProject(path);
        QVERIFY(!bad);
        QVERIFY2(bad.error().toString().contains(QStringLiteral("divergence.false_alarm")),
            qPrintable(bad.error().toString()));
    }
};

QTEST_GUILESS_MAIN(TestDivergence)
#include "tst_divergence.moc"
