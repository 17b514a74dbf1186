// Automatic segmentation from the truth (analysis/autosegmenter): on 50 simulated flights with known
// CV/CA/CT/hover legs (sim/randomflight), the proposed boundaries fall within 1 s of the true switches
// for ≥ 90 % of them (and few boundaries are proposed where nothing switched), and the labels are
// right for ≥ 80 % of the flown time; gaps become excluded segments; the penalty and the minimum
// duration act as documented; the project's "segmentation": {"mode": "auto"} fills report.json's
// segments like hand-made ones. The bounded search (issue #29) finds the exact optimum of step 3 —
// checked against an independent optimal partitioning — on those flights, the real one and a smooth
// survey whose lines are ten times its look-back, stays between the exact and the bounded optimum
// where it cannot, and a cancelled call stops at once.

#include "analysis/analysisrun.h"
#include "analysis/autosegmenter.h"
#include "analysis/prepareddata.h"
#include "analysis/rfsegmenter.h"
#include "export/reportjson.h"
#include "geo/localframe.h"
#include "io/trackreader.h"
#include "sim/experimentsimulator.h"
#include "sim/randomflight.h"
#include "sim/simulationwriter.h"
#include "sim/trajectory.h"
#include "sim/truthrfsimulation.h"
#include "tracking/modelregistry.h"
#include "util/progress.h"

#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonObject>
#include <QMap>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

using namespace skytrace;

namespace {

struct Flight
{
    std::vector<double> t, x, y;
    sim::Trajectory trajectory { Eigen::Vector2d::Zero(), 0.0, 0.0, {} };
};

Flight simulate(const sim::Scenario &scenario)
{
    auto result = sim::ExperimentSimulator::run(scenario);
    if (!result)
        qFatal("%s", qPrintable(result.error().toString()));
    double lat = 0, lon = 0;
    for (const Sensor &s : result->sensors) {
        lat += s.lat / double(result->sensors.size());
        lon += s.lon / double(result->sensors.size());
    }
    auto frame = LocalFrame::create(FrameSpec {}, lat, lon);
    Flight f;
    const TimeNs t0 = result->truth.fixes.front().t;
    for (const GeoFix &fix : result->truth.fixes) {
        const Eigen::Vector2d p = frame->toLocal(fix.lat, fix.lon);
        f.t.push_back(nsToSeconds(fix.t - t0));
        f.x.push_back(p.x());
        f.y.push_back(p.y());
    }
    f.trajectory = sim::Trajectory(Eigen::Vector2d::Zero(), 0.0, scenario.startHeadingDeg, scenario.legs);
    return f;
}

Flight fromTrack(const Track &track)
{
    auto frame = LocalFrame::create(FrameSpec {}, track.fixes.front().lat, track.fixes.front().lon);
    Flight f;
    for (const GeoFix &fix : track.fixes) {
        const Eigen::Vector2d p = frame->toLocal(fix.lat, fix.lon);
        f.t.push_back(nsToSeconds(fix.t - track.fixes.front().t));
        f.x.push_back(p.x());
        f.y.push_back(p.y());
    }
    return f;
}

// bench_autotools' smooth survey (lawnmower lines of 10 min at 14 m/s, 60 s half turns, 2 cm of GPS
// noise) at 10 Hz: the optimum's lines are ten times the default look-back.
Flight smoothSurvey(double durationS)
{
    constexpr double dt = 0.1, line = 600.0, turn = 60.0, ramp = 5.0;
    constexpr double rate = std::numbers::pi / (turn - ramp);
    Flight f;
    std::mt19937_64 random(29);
    std::normal_distribution<double> noise(0.0, 0.02);
    double x = 0.0, y = 0.0, heading = 0.0;
    for (std::size_t i = 0; double(i) * dt < durationS; ++i) {
        const double t = double(i) * dt;
        f.t.push_back(t);
        f.x.push_back(x + noise(random));
        f.y.push_back(y + noise(random));
        const double u = std::fmod(t, line + turn) - line;
        const double sign = std::fmod(std::floor(t / (line + turn)), 2.0) == 0.0 ? 1.0 : -1.0;
        double omega = 0.0017 * std::sin(2.0 * std::numbers::pi * t / 45.0);
        if (u >= 0.0)
            omega = sign * rate * std::min({ 1.0, u / ramp, (turn - u) / ramp });
        const double speed = 14.0 + 0.05 * std::sin(2.0 * std::numbers::pi * t / 60.0);
        x += speed * std::cos(heading) * dt;
        y += speed * std::sin(heading) * dt;
        heading += omega * dt;
    }
    return f;
}

// Step 3's objective, computed apart from the segmenter: optimal partitioning (every start of the
// last segment weighed at every sample, no pruning) over the same cost, from cumulative sums in long
// double with the times counted from the block's start; with maxLength, only segmentations whose
// segments are at most that long.
struct Partition
{
    std::vector<std::size_t> cuts;
    double objective = 0.0;
};

class ReferenceCosts
{
public:
    ReferenceCosts(const std::vector<double> &t, const AutoSegmentFeatures &features, std::size_t block)
    {
        const AutoSegmentFeatures::Block &b = features.blocks[block];
        const std::size_t n = b.end - b.begin;
        m_sums.assign(n + 1, {});
        for (std::size_t k = 0; k < n; ++k) {
            const double u = t[b.begin + k] - t[b.begin];
            auto &s = m_sums[k + 1];
            s = m_sums[k];
            s[0] += 1;
            s[1] += u;
            s[2] += u * u;
            for (std::size_t f = 0; f < 3; ++f) {
                const double y = features.features[f][b.begin + k] / b.scale[f];
                s[3 + f] += y;
                s[6 + f] += u * y;
                s[9 + f] += y * y;
            }
        }
    }

    double operator()(std::size_t a, std::size_t b) const
    {
        std::array<double, 12> d;
        for (std::size_t i = 0; i < d.size(); ++i)
            d[i] = m_sums[b][i] - m_sums[a][i];
        const double uu = d[2] - d[1] * d[1] / d[0];
        double cost = 0;
        for (std::size_t f = 0; f < 3; ++f) {
            const double yy = d[9 + f] - d[3 + f] * d[3 + f] / d[0];
            const double uy = d[6 + f] - d[1] * d[3 + f] / d[0];
            cost += uu > 1e-12 ? yy - uy * uy / uu : yy;
        }
        return std::max(0.0, cost);
    }

private:
    std::vector<std::array<double, 12>> m_sums;
};

Partition optimalPartition(const ReferenceCosts &cost, std::size_t n, std::size_t minLength, double penalty,
    std::size_t maxLength = std::numeric_limits<std::size_t>::max())
{
    std::vector<double> best(n + 1, std::numeric_limits<double>::infinity());
    std::vector<std::size_t> previous(n + 1, 0);
    best[0] = 0.0;
    for (std::size_t end = minLength; end <= n; ++end)
        for (std::size_t start = end - std::min(end, maxLength); start + minLength <= end; ++start) {
            if (start != 0 && start < minLength)
                continue;
            const double value = best[start] + cost(start, end) + penalty;
            if (value < best[end]) {
                best[end] = value;
                previous[end] = start;
            }
        }
    Partition p { { n }, best[n] };
    for (std::size_t end = n; end > 0;)
        p.cuts.push_back(end = previous[end]);
    std::reverse(p.cuts.begin(), p.cuts.end());
    return p;
}

double objectiveOf(const ReferenceCosts &cost, const std::vector<std::size_t> &cuts, double penalty)
{
    double sum = 0.0;
    for (std::size_t c = 0; c + 1 < cuts.size(); ++c)
        sum += cost(cuts[c], cuts[c + 1]) + penalty;
    return sum;
}

QString cutList(const std::vector<std::size_t> &cuts)
{
    QStringList s;
    for (std::size_t c : cuts)
        s << QString::number(c);
    return s.join(QLatin1Char(' '));
}

const Segment *segmentAt(const std::vector<Segment> &segments, double t)
{
    for (const Segment &s : segments)
        if (s.contains(t))
            return &s;
    return nullptr;
}

} // namespace

class TestAutoSegmenter : public QObject
{
    Q_OBJECT

private slots:
    void findsTheLegsOfFiftySimulatedFlights()
    {
        int switches = 0, found = 0, proposed = 0, spurious = 0;
        double flown = 0.0, right = 0.0;
        QMap<QString, double> confusion; // seconds flown, true model → label
        for (quint64 seed = 1; seed <= 50; ++seed) {
            const sim::Scenario scenario = sim::randomFlightScenario(seed, 240.0);
            const Flight f = simulate(scenario);
            const std::vector<Segment> segments = autoSegment(f.t, f.x, f.y);
            QVERIFY(!segments.empty());
            Project check;
            check.segments = segments;
            QVERIFY2(!check.validateSegments(), qPrintable(check.validateSegments().value_or(QString())));
            std::vector<double> truthSwitches;
            for (int i = 1; i < f.trajectory.legCount(); ++i)
                truthSwitches.push_back(f.trajectory.legStart(i));
            std::vector<double> boundaries;
            for (std::size_t i = 1; i < segments.size(); ++i)
                boundaries.push_back(segments[i].startS);
            const auto near = [](const std::vector<double> &set, double t) {
                return std::any_of(set.begin(), set.end(), [t](double s) { return std::abs(s - t) <= 1.0; });
            };
            for (double s : truthSwitches) {
                ++switches;
                found += near(boundaries, s) ? 1 : 0;
            }
            for (double b : boundaries) {
                ++proposed;
                spurious += near(truthSwitches, b) ? 0 : 1;
            }
            for (double t : f.t) {
                const int leg = f.trajectory.legAt(t);
                const Segment *s = segmentAt(segments, t);
                flown += 1.0;
                const QString truthModel = sim::legModelName(f.trajectory.leg(leg));
                const QString label = s ? segmentModelName(s->model) : QStringLiteral("none");
                if (label == truthModel)
                    right += 1.0;
                confusion[truthModel + QStringLiteral("→") + label] += 0.1;
            }
        }
        const double recall = double(found) / switches;
        const double labels = right / flown;
        const QString summary = QStringLiteral("%1 of %2 switches found (%3 %), %4 of %5 boundaries "
                                               "spurious, labels right for %6 % of the time")
                                    .arg(found)
                                    .arg(switches)
                                    .arg(100.0 * recall, 0, 'f', 1)
                                    .arg(spurious)
                                    .arg(proposed)
                                    .arg(100.0 * labels, 0, 'f', 1);
        qInfo("%s", qPrintable(summary));
        for (auto it = confusion.begin(); it != confusion.end(); ++it)
            qInfo("  %s: %.0f s", qPrintable(it.key()), it.value());
        QVERIFY2(recall >= 0.9, qPrintable(summary));
        QVERIFY2(labels >= 0.8, qPrintable(summary));
        // Not by cutting everywhere: most proposed boundaries are true switches.
        QVERIFY2(double(spurious) / proposed <= 0.25, qPrintable(summary));
    }

    void gapsAreExcludedAndSegmentsTileTheTruth()
    {
        sim::Scenario scenario = sim::randomFlightScenario(7, 180.0);
        scenario.truth.gaps = { { 60.0, 63.0 } };
        const Flight f = simulate(scenario);
        const std::vector<Segment> segments = autoSegment(f.t, f.x, f.y);
        const Segment *gap = segmentAt(segments, 61.5);
        QVERIFY(gap);
        QCOMPARE(gap->model, SegmentModel(SegmentModel::Excluded));
        QVERIFY(gap->name.startsWith(QStringLiteral("gap")));
        // Every truth sample is in exactly one segment; neighbours are 1 ms apart.
        for (double t : f.t)
            QVERIFY2(segmentAt(segments, t), qPrintable(QString::number(t)));
        for (std::size_t i = 1; i < segments.size(); ++i)
            QVERIFY(std::abs(segments[i].startS - segments[i - 1].endS - 0.001) < 1e-9);
        // The take-off hover is excluded.
        QCOMPARE(segments.front().model, SegmentModel(SegmentModel::Excluded));
    }

    // The gap limit follows the truth's sampling when "max_gap_s" is not set: max(1 s, 3 × the median
    // step). A 1 Hz log with dropped fixes (steps of 2 s) and one real dropout of 12 s: only the
    // dropout is a gap; the fixed 1 s of before cut the flight at every dropped fix. At 10 Hz the
    // limit stays 1 s.
    void gapLimitFollowsTheSampling()
    {
        const Flight tenHz = simulate(sim::randomFlightScenario(7, 240.0));
        QCOMPARE(autoSegmentMaxGapS(tenHz.t, {}), 1.0);
        Flight oneHz;
        std::vector<double> dropped; // the middles of the 2 s steps
        for (std::size_t i = 0; i < tenHz.t.size(); i += 10) {
            const double t = tenHz.t[i];
            const bool dropout = t > 100.0 && t < 112.0; // one step of 12 s
            const bool skipped = !dropout && i % 370 == 180; // a dropped fix now and then: a 2 s step
            if (skipped)
                dropped.push_back(t);
            if (dropout || skipped)
                continue;
            oneHz.t.push_back(t);
            oneHz.x.push_back(tenHz.x[i]);
            oneHz.y.push_back(tenHz.y[i]);
        }
        QVERIFY(dropped.size() >= 4);
        // The median step, counted apart: 1 s (all but a handful of the steps).
        std::vector<double> steps;
        for (std::size_t i = 1; i < oneHz.t.size(); ++i)
            steps.push_back(oneHz.t[i] - oneHz.t[i - 1]);
        std::sort(steps.begin(), steps.end());
        QVERIFY(std::abs(steps[steps.size() / 2] - 1.0) < 1e-9);
        QVERIFY(std::abs(autoSegmentMaxGapS(oneHz.t, {}) - 3.0) < 1e-9);
        const auto gaps = [](const std::vector<Segment> &segments) {
            return std::count_if(segments.begin(), segments.end(),
                [](const Segment &s) { return s.name.startsWith(QStringLiteral("gap")); });
        };
        const std::vector<Segment> byDefault = autoSegment(oneHz.t, oneHz.x, oneHz.y);
        QCOMPARE(gaps(byDefault), 1);
        const Segment *dropout = segmentAt(byDefault, 106.0);
        QVERIFY(dropout && dropout->name.startsWith(QStringLiteral("gap")));
        for (double t : dropped)
            QVERIFY2(!segmentAt(byDefault, t)->name.startsWith(QStringLiteral("gap")),
                qPrintable(QString::number(t)));
        // The key set to the old fixed second: every dropped fix is a gap again, and so is every
        // 1 Hz step that the simulated clock's jitter makes a little longer than 1 s.
        AutoSegmentSettings fixed;
        fixed.maxGapS = 1.0;
        QCOMPARE(autoSegmentMaxGapS(oneHz.t, fixed), 1.0);
        const std::vector<Segment> cut = autoSegment(oneHz.t, oneHz.x, oneHz.y, fixed);
        const auto longSteps = std::count_if(steps.begin(), steps.end(), [](double d) { return d > 1.0; });
        qInfo("1 Hz: %zu dropped fixes, %td steps over 1 s; gaps: %td by default, %td with 1 s",
            dropped.size(), longSteps, gaps(byDefault), gaps(cut));
        QVERIFY(gaps(cut) >= qsizetype(dropped.size()) + 1);
        QVERIFY(gaps(cut) <= longSteps);
        // And wide enough, no gap at all.
        fixed.maxGapS = 15.0;
        QCOMPARE(gaps(autoSegment(oneHz.t, oneHz.x, oneHz.y, fixed)), 0);
    }

    void penaltyAndMinimumDurationAct()
    {
        const Flight f = simulate(sim::randomFlightScenario(3, 240.0));
        AutoSegmentSettings loose, strict, longMin;
        loose.penalty = 0.2;
        strict.penalty = 20.0;
        longMin.minDurationS = 30.0;
        const auto few = autoSegment(f.t, f.x, f.y, strict);
        const auto many = autoSegment(f.t, f.x, f.y, loose);
        QVERIFY2(
            few.size() < many.size(), qPrintable(QStringLiteral("%1 %2").arg(few.size()).arg(many.size())));
        for (const Segment &s : autoSegment(f.t, f.x, f.y, longMin))
            QVERIFY2(
                s.endS - s.startS >= 29.0 || s.name.startsWith(QStringLiteral("gap")), qPrintable(s.name));
    }

    void labelsComeFromTheRegistry()
    {
        // A pure constant turn: labelled CT, and only registry models (or excluded) are ever used.
        sim::Scenario scenario = sim::randomFlightScenario(1, 60.0);
        scenario.legs = { sim::Leg::cv(5.0, 12.0, 0.0), sim::Leg::ct(40.0, 12.0) };
        const Flight f = simulate(scenario);
        AutoSegmentSettings one;
        one.penalty = 1e3;
        const auto segments = autoSegment(f.t, f.x, f.y);
        const Segment *turn = segmentAt(segments, 30.0);
        QVERIFY(turn);
        QCOMPARE(segmentModelName(turn->model), QStringLiteral("CT"));
        for (const Segment &s : segments)
            QVERIFY(s.model == SegmentModel::Excluded || modelInfo(s.model));
    }

    void demoAutoSegmentationMatchesTheHandMadeOne()
    {
        auto manual = loadProject(QStringLiteral(SKYTRACE_SOURCE_DIR "/resources/demo/demo.skytrace.json"));
        QVERIFY(manual);
        Project automatic = *manual;
        automatic.segments.clear();
        automatic.segmentation.automatic = true;
        auto hand = runAnalysis(*manual);
        auto found = runAnalysis(automatic);
        QVERIFY(hand && found);
        const auto table = [](const AnalysisRun &run) {
            QString text;
            for (const SegmentResult &s : run.result.segments)
                if (s.filtered())
                    text += QStringLiteral("  %1 %2 %3–%4 s n=%5 RF %6 m EKF %7 m\n")
                                .arg(s.segment.name, segmentModelName(s.model))
                                .arg(s.segment.startS, 0, 'f', 1)
                                .arg(s.segment.endS, 0, 'f', 1)
                                .arg(s.nClean)
                                .arg(s.rfClean.mean, 0, 'f', 2)
                                .arg(s.statistics(Estimator::EkfClean).mean, 0, 'f', 2);
            return text;
        };
        qInfo("hand-made, EKF clean mean %.2f m over %d points:\n%s",
            hand->result.run(Estimator::EkfClean).stats.mean, hand->result.run(Estimator::EkfClean).stats.n,
            qPrintable(table(*hand)));
        qInfo("automatic, EKF clean mean %.2f m over %d points:\n%s",
            found->result.run(Estimator::EkfClean).stats.mean, found->result.run(Estimator::EkfClean).stats.n,
            qPrintable(table(*found)));
        QVERIFY(found->result.run(Estimator::EkfClean).stats.n > 0);
        // Over the points both segmentations filter: the automatic one within 10 % of the hand-made.
        double handSum = 0, autoSum = 0;
        int both = 0;
        for (std::size_t k = 0; k < hand->result.points.size(); ++k) {
            const double a = hand->result.points[k].error(Estimator::EkfClean),
                         b = found->result.points[k].error(Estimator::EkfClean);
            if (std::isfinite(a) && std::isfinite(b)) {
                handSum += a;
                autoSum += b;
                ++both;
            }
        }
        qInfo("over the %d points both filter: hand-made %.2f m, automatic %.2f m", both, handSum / both,
            autoSum / both);
        QVERIFY(both > 100);
        QVERIFY2(std::abs(autoSum - handSum) <= 0.1 * handSum,
            qPrintable(QStringLiteral("%1 vs %2").arg(autoSum / both).arg(handSum / both)));
    }

    // The floor of the minimum duration (issue #28 item 3): points over the clean estimates' mean
    // rate, gaps (steps over 10× the median) and glitches left out. Estimates every 2 s from 0 to
    // 200 s, a 300 s gap, every 2 s from 500 to 600 s, and a glitch at 301 s: 0.5 clean per second.
    void minimumDurationHoldsTheTuningPoints()
    {
        PreparedData data;
        data.t0 = 0;
        const auto add = [&data](double t, double error) {
            PairedPoint p;
            p.t = TimeNs(std::llround(t * 1e9));
            p.truth = Eigen::Vector2d(t, 0.0);
            p.estimate = p.truth + Eigen::Vector2d(error, 0.0);
            data.alignment.pairs.push_back(p);
        };
        for (int k = 0; k <= 100; ++k)
            add(2.0 * k, 3.0);
        add(301.0, 500.0); // a glitch: not clean, and its steps are no gap
        for (int k = 0; k <= 50; ++k)
            add(500.0 + 2.0 * k, 3.0);
        QCOMPARE(segmentDurationForPoints(data, 60.0, 17), 34.0);
        // Without the clean rule the glitch splits the gap into two steps of 101 and 199 s (still
        // gaps): the same rate.
        QCOMPARE(segmentDurationForPoints(data, std::numeric_limits<double>::infinity(), 17), 34.0);
        QCOMPARE(segmentDurationForPoints(PreparedData {}, 60.0, 17), 0.0);

        SegmentationSettings settings;
        settings.settings.minDurationS = 3.0;
        settings.rf.minDurationS = 50.0;
        const SegmentationSettings raised = withMinimumPoints(settings, data, 60.0, 17);
        QCOMPARE(raised.settings.minDurationS, 34.0); // raised
        QCOMPARE(raised.rf.minDurationS, 50.0); // already longer
        // What tuning needs for the process noise of any model (CT's q.x, q.y, q ω), and with r.
        Project project;
        QCOMPARE(minimumAutoSegmentPoints(project), 17);
        project.tuning = TuningOptions {};
        project.tuning->tuneR = true;
        QCOMPARE(minimumAutoSegmentPoints(project), 27);
    }

    // On the demo (about 0.85 clean estimates a second) the default 3 s minimum proposes segments of
    // a few estimates, which tuning would fit to their noise; the raised minimum gives every moving
    // segment at least the 12 a CV or CA q needs and most of them the 17 of CT's (the rate is the
    // flight's mean: where detections are sparser a segment holds fewer, and tuning says so).
    void demoAutomaticSegmentsCanBeTuned()
    {
        auto demo = loadProject(QStringLiteral(SKYTRACE_SOURCE_DIR "/resources/demo/demo.skytrace.json"));
        QVERIFY(demo);
        demo->segments.clear();
        demo->segmentation.automatic = true;
        auto run = runAnalysis(*demo);
        QVERIFY2(run, qPrintable(run ? QString() : run.error().toString()));
        const int needed = minimumAutoSegmentPoints(*demo);
        const auto clean = [&](const Segment &s) {
            int n = 0;
            for (const PairedPoint &p : run->data->alignment.pairs)
                n += s.contains(run->data->toSeconds(p.t))
                    && (p.estimate - p.truth).norm() <= demo->maxErrorM;
            return n;
        };
        const auto summary = [&](const std::vector<Segment> &segments, int *fewest, int *below) {
            QString text;
            *fewest = std::numeric_limits<int>::max();
            *below = 0;
            for (const Segment &s : segments)
                if (s.model != SegmentModel::Excluded) {
                    const int n = clean(s);
                    *fewest = std::min(*fewest, n);
                    *below += n < needed ? 1 : 0;
                    text += QStringLiteral(" %1 %2 s: %3")
                                .arg(s.name)
                                .arg(s.endS - s.startS, 0, 'f', 1)
                                .arg(n);
                }
            return text;
        };
        int fewest = 0, below = 0, fewestBefore = 0, belowBefore = 0;
        const QString after = summary(run->project.segments, &fewest, &below);
        const QString before = summary(
            autoSegment(run->data->truthT, run->data->truthX, run->data->truthY, demo->segmentation.settings),
            &fewestBefore, &belowBefore);
        qInfo("clean estimates per moving segment, %d needed; 3 s minimum:%s", needed, qPrintable(before));
        qInfo("raised to %.1f s:%s", segmentDurationForPoints(*run->data, demo->maxErrorM, needed),
            qPrintable(after));
        QVERIFY2(fewestBefore < 12, qPrintable(before)); // what the issue saw
        QVERIFY2(fewest >= 12, qPrintable(after));
        QVERIFY2(below <= 2 && below < belowBefore, qPrintable(after));
    }

    void realFlightWithSimulatedEstimates()
    {
        const QString csv = QStringLiteral(SKYTRACE_TEST_DATA_DIR "/flights/dji-air2s-airdata.csv");
        auto truth = readTrack(csv, InputRole::Truth);
        QVERIFY(truth);
        sim::TruthRfSettings rf;
        rf.seed = 3;
        auto simulated = sim::simulateRfForTruth(*truth, sim::squareLayout(*truth, 300.0), rf);
        QVERIFY(simulated);
        // SKYTRACE_AUTOSEG_OUT keeps the project (to look at it: skytrace --headless --project …).
        QTemporaryDir temp;
        const QString dir = qEnvironmentVariable("SKYTRACE_AUTOSEG_OUT", temp.path());
        const auto files = sim::rfSimulationFiles(dir, QStringLiteral("air2s"), false);
        QVERIFY(sim::writeRfSimulation(*simulated, files));
        InputSpec truthSpec;
        truthSpec.path = csv;
        Project project = sim::projectForRfSimulation(truthSpec, *truth, files);
        project.segments.clear();
        project.segmentation.automatic = true;
        QVERIFY(saveProject(project, dir + QStringLiteral("/air2s-auto.skytrace.json")));
        auto run = runAnalysis(project);
        QVERIFY2(run, qPrintable(run ? QString() : run.error().toString()));
        const std::vector<double> speed = [&] {
            std::vector<double> v;
            for (const Segment &s : run->project.segments) {
                double sum = 0;
                int n = 0;
                for (std::size_t i = 1; i < run->data->truthT.size(); ++i)
                    if (s.contains(run->data->truthT[i])) {
                        const double dt = run->data->truthT[i] - run->data->truthT[i - 1];
                        if (dt > 0 && dt < 1.0) {
                            sum += std::hypot(run->data->truthX[i] - run->data->truthX[i - 1],
                                       run->data->truthY[i] - run->data->truthY[i - 1])
                                / dt;
                            ++n;
                        }
                    }
                v.push_back(n ? sum / n : 0.0);
            }
            return v;
        }();
        QString text;
        for (std::size_t i = 0; i < run->project.segments.size(); ++i) {
            const Segment &s = run->project.segments[i];
            text += QStringLiteral("  %1 %2 %3–%4 s (%5 s), mean speed %6 m/s\n")
                        .arg(s.name, segmentModelName(s.model))
                        .arg(s.startS, 0, 'f', 1)
                        .arg(s.endS, 0, 'f', 1)
                        .arg(s.endS - s.startS, 0, 'f', 1)
                        .arg(speed[i], 0, 'f', 1);
        }
        qInfo("real flight, %d segments, EKF clean mean %.2f m (RF %.2f m):\n%s",
            int(run->project.segments.size()), run->result.run(Estimator::EkfClean).stats.mean,
            run->result.rfClean.mean, qPrintable(text));
        // The same flight segmented from its simulated RF estimates alone (docs/autosegmentation.md §6).
        const RfSegmentation rfOnly = autoSegmentFromRf(rfMeasurements(*run->data));
        const SegmentationAgreement agreement
            = compareSegmentations(run->project.segments, rfOnly.segments, 3.0);
        QString rfText;
        for (const Segment &s : rfOnly.segments)
            rfText += QStringLiteral("  %1 %2 %3–%4 s\n")
                          .arg(s.name, segmentModelName(s.model))
                          .arg(s.startS, 0, 'f', 1)
                          .arg(s.endS, 0, 'f', 1);
        qInfo("from the RF estimates alone: %d segments, boundaries within 3 s of the truth-based ones %.0f "
              "%%, "
              "same model %.0f %% of the time:\n%s",
            int(rfOnly.segments.size()), 100.0 * agreement.boundaryRecall, 100.0 * agreement.labelAgreement,
            qPrintable(rfText));
        QVERIFY(!rfOnly.segments.empty());
        QVERIFY(run->project.segments.size() >= 3);
        // The log starts on the ground: the first segment is the take-off, excluded.
        QCOMPARE(run->project.segments.front().model, SegmentModel(SegmentModel::Excluded));
        QVERIFY(run->result.run(Estimator::EkfClean).stats.n > 100);
    }

    void boundedSearchFindsTheExactOptimum_data()
    {
        QTest::addColumn<QString>("kind");
        QTest::addColumn<int>("seed");
        QTest::addColumn<double>("minimumS");
        for (int seed = 1; seed <= 50; ++seed)
            QTest::addRow("random flight %d", seed) << QStringLiteral("random") << seed << 3.0;
        QTest::newRow("with a gap") << QStringLiteral("gap") << 7 << 3.0;
        QTest::newRow("real flight") << QStringLiteral("real") << 0 << 3.0;
        QTest::newRow("smooth survey, 20 min") << QStringLiteral("survey") << 0 << 3.0;
        // Where PELT's pruning without the delay (see autosegmenter.cpp, Candidate) missed the optimum.
        for (int seed : { 3, 8, 33, 49 })
            QTest::addRow("random flight %d, 30 s minimum", seed) << QStringLiteral("random") << seed << 30.0;
    }

    // The search with its bounded look-back, joins and second pass finds what optimal partitioning
    // finds, and so does the exact (unbounded) PELT, cut for cut — the survey's lines included, which
    // are ten times the look-back (so its bounded optimum differs, and the later passes put it right)
    // — and the same segments.
    void boundedSearchFindsTheExactOptimum()
    {
        QFETCH(QString, kind);
        QFETCH(int, seed);
        QFETCH(double, minimumS);
        AutoSegmentSettings settings;
        settings.minDurationS = minimumS;
        Flight f;
        if (kind == QLatin1String("real")) {
            auto track = readTrack(
                QStringLiteral(SKYTRACE_TEST_DATA_DIR "/flights/dji-air2s-airdata.csv"), InputRole::Truth);
            QVERIFY(track);
            f = fromTrack(*track);
        } else if (kind == QLatin1String("survey")) {
            f = smoothSurvey(1200.0);
        } else {
            sim::Scenario scenario
                = sim::randomFlightScenario(quint64(seed), kind == QLatin1String("gap") ? 180.0 : 240.0);
            if (kind == QLatin1String("gap"))
                scenario.truth.gaps = { { 60.0, 63.0 } };
            f = simulate(scenario);
        }
        const AutoSegmentFeatures features = autoSegmentFeatures(f.t, f.x, f.y, settings);
        QVERIFY(!features.blocks.empty());
        const AutoSegmentSearch fast;
        AutoSegmentSearch exact;
        exact.maxLookbackS = std::numeric_limits<double>::infinity();
        const std::size_t lookback = std::size_t(std::lround(fast.maxLookbackS / features.stepS));
        std::size_t longest = 0;
        for (std::size_t b = 0; b < features.blocks.size(); ++b) {
            const AutoSegmentFeatures::Block &block = features.blocks[b];
            const AutoSegmentCuts found = autoSegmentChangePoints(f.t, features, b, fast);
            const AutoSegmentCuts pelt = autoSegmentChangePoints(f.t, features, b, exact);
            if (!block.searched) {
                QCOMPARE(found.cuts, pelt.cuts);
                continue;
            }
            const ReferenceCosts cost(f.t, features, b);
            const Partition optimum
                = optimalPartition(cost, block.end - block.begin, features.minLength, block.penalty);
            QVERIFY2(found.cuts == optimum.cuts,
                qPrintable(QStringLiteral("block %1\nfound   %2 (%3)\noptimum %4 (%5)")
                               .arg(b)
                               .arg(cutList(found.cuts))
                               .arg(found.objective, 0, 'f', 4)
                               .arg(cutList(optimum.cuts))
                               .arg(optimum.objective, 0, 'f', 4)));
            QCOMPARE(pelt.cuts, optimum.cuts);
            // The objective it states is that of its cuts.
            QVERIFY(std::abs(found.objective - optimum.objective) <= 1e-9 * optimum.objective);
            for (std::size_t c = 0; c + 1 < optimum.cuts.size(); ++c)
                longest = std::max(longest, optimum.cuts[c + 1] - optimum.cuts[c]);
        }
        if (kind == QLatin1String("survey"))
            QVERIFY2(longest > lookback, qPrintable(QStringLiteral("%1 %2").arg(longest).arg(lookback)));
        const std::vector<Segment> a = autoSegment(f.t, f.x, f.y, settings, fast),
                                   b = autoSegment(f.t, f.x, f.y, settings, exact);
        QCOMPARE(a.size(), b.size());
        for (std::size_t i = 0; i < a.size(); ++i) {
            QCOMPARE(a[i].name, b[i].name);
            QCOMPARE(a[i].startS, b[i].startS);
            QCOMPARE(a[i].endS, b[i].endS);
            QCOMPARE(a[i].model, b[i].model);
        }
    }

    // With a look-back as short as allowed (4 minimum durations: 12 s, shorter than many legs and
    // hovers), the stated bound: the exact optimum ≤ the result ≤ the optimum over segmentations
    // with no segment longer than the look-back, both from optimal partitioning; equal to the exact
    // optimum where that has no longer segment.
    void shortLookBackStaysWithinTheStatedBound()
    {
        AutoSegmentSearch shortSearch;
        shortSearch.maxLookbackS = 12.0;
        int blocks = 0, bound = 0, exact = 0, improved = 0;
        double excess = 0.0; // the largest (result − optimum) / (bounded optimum − optimum)
        for (quint64 seed = 1; seed <= 20; ++seed) {
            const Flight f = simulate(sim::randomFlightScenario(seed, 240.0));
            const AutoSegmentFeatures features = autoSegmentFeatures(f.t, f.x, f.y);
            const std::size_t lookback = 4 * features.minLength;
            for (std::size_t b = 0; b < features.blocks.size(); ++b) {
                const AutoSegmentFeatures::Block &block = features.blocks[b];
                if (!block.searched)
                    continue;
                ++blocks;
                const std::size_t n = block.end - block.begin;
                const ReferenceCosts cost(f.t, features, b);
                const AutoSegmentCuts found = autoSegmentChangePoints(f.t, features, b, shortSearch);
                const Partition optimum = optimalPartition(cost, n, features.minLength, block.penalty);
                const Partition bounded
                    = optimalPartition(cost, n, features.minLength, block.penalty, lookback);
                const double tolerance = 1e-9 * optimum.objective;
                const double objective = objectiveOf(cost, found.cuts, block.penalty);
                QVERIFY(std::abs(objective - found.objective) <= tolerance);
                QVERIFY2(
                    objective >= optimum.objective - tolerance && objective <= bounded.objective + tolerance,
                    qPrintable(QStringLiteral("seed %1: %2 ≤ %3 ≤ %4")
                                   .arg(seed)
                                   .arg(optimum.objective)
                                   .arg(objective)
                                   .arg(bounded.objective)));
                std::size_t longest = 0;
                for (std::size_t c = 0; c + 1 < optimum.cuts.size(); ++c)
                    longest = std::max(longest, optimum.cuts[c + 1] - optimum.cuts[c]);
                if (longest <= lookback) {
                    ++bound;
                    QCOMPARE(found.cuts, optimum.cuts);
                }
                exact += found.cuts == optimum.cuts ? 1 : 0;
                improved += objective < bounded.objective - tolerance ? 1 : 0;
                if (bounded.objective > optimum.objective + tolerance)
                    excess = std::max(
                        excess, (objective - optimum.objective) / (bounded.objective - optimum.objective));
            }
        }
        qInfo("look-back 12 s: %d blocks, %d of them without an optimal segment longer, %d found exactly, %d "
              "below the bounded optimum; at worst %.1f %% of the way from the optimum to the bounded one",
            blocks, bound, exact, improved, 100.0 * excess);
        QVERIFY(improved > 0); // the joins did something
    }

    void cancelledSearchStopsAtOnce_data()
    {
        QTest::addColumn<double>("lookbackS");
        QTest::newRow("bounded") << 60.0;
        QTest::newRow("exact (quadratic here: 36,000 samples)") << std::numeric_limits<double>::infinity();
    }

    // A reporter that cancels itself at a tenth of the work: no segment, and no report after the
    // cancel (the search looks at the flag every 2^20 cost evaluations, a few milliseconds, and
    // reports only then; the exact search would need ~8 s more here). Not cancelled, a reporter
    // changes nothing and goes from 0 to 1.
    void cancelledSearchStopsAtOnce()
    {
        QFETCH(double, lookbackS);
        const Flight f = smoothSurvey(3600.0);
        double cancelledAt = -1.0;
        int after = 0;
        ProgressReporter cancelling([&](double fraction, const QString &) {
            if (cancelling.isCancelled())
                ++after;
            else if (fraction >= 0.1) {
                cancelledAt = fraction;
                cancelling.cancel();
            }
        });
        AutoSegmentSearch search;
        search.maxLookbackS = lookbackS;
        search.progress = &cancelling;
        QElapsedTimer timer;
        timer.start();
        QVERIFY(autoSegment(f.t, f.x, f.y, {}, search).empty());
        qInfo("cancelled at %.3f, returned after %lld ms", cancelledAt, timer.elapsed());
        QVERIFY(cancelledAt >= 0.1 && cancelledAt < 0.5);
        QCOMPARE(after, 0);
        // Cancelled before it starts: nothing past the features.
        ProgressReporter cancelled;
        cancelled.cancel();
        search.progress = &cancelled;
        QVERIFY(autoSegment(f.t, f.x, f.y, {}, search).empty());
        QVERIFY(cancelled.fraction() <= 0.05);
        if (std::isinf(lookbackS))
            return;
        std::vector<double> fractions;
        ProgressReporter watching([&](double fraction, const QString &) { fractions.push_back(fraction); });
        search.progress = &watching;
        const std::vector<Segment> watched = autoSegment(f.t, f.x, f.y, {}, search);
        QVERIFY(!watched.empty());
        const std::vector<Segment> plain = autoSegment(f.t, f.x, f.y);
        QCOMPARE(watched.size(), plain.size());
        for (std::size_t i = 0; i < plain.size(); ++i)
            QCOMPARE(watched[i].startS, plain[i].startS);
        QVERIFY(fractions.size() > 10);
        QVERIFY(std::is_sorted(fractions.begin(), fractions.end()));
        QCOMPARE(fractions.back(), 1.0);
    }

    void headlessAutoModeFillsTheReport()
    {
        const sim::Scenario scenario = sim::randomFlightScenario(5, 120.0);
        auto result = sim::ExperimentSimulator::run(scenario);
        QVERIFY(result);
        QTemporaryDir dir;
        const Status written = sim::SimulationWriter::writeAll(*result, dir.path());
        QVERIFY2(written, qPrintable(written ? QString() : written.error().toString()));
        auto project = loadProject(dir.filePath(QStringLiteral("demo.skytrace.json")));
        QVERIFY2(project, qPrintable(project ? QString() : project.error().toString()));
        project->segments.clear();
        project->segmentation.automatic = true;
        project->segmentation.settings.penalty = 1.5;
        const QString path = dir.filePath(QStringLiteral("auto.skytrace.json"));
        QVERIFY(saveProject(*project, path));
        auto loaded = loadProject(path);
        QVERIFY2(loaded, qPrintable(loaded ? QString() : loaded.error().toString()));
        QVERIFY(loaded->segmentation.automatic);
        QCOMPARE(loaded->segmentation.settings.penalty, 1.5);
        QVERIFY(loaded->segments.empty());
        auto run = runAnalysis(*loaded);
        QVERIFY2(run, qPrintable(run ? QString() : run.error().toString()));
        // The minimum duration raised to what the estimates' rate needs for tuning (issue #28).
        const SegmentationSettings used = withMinimumPoints(
            loaded->segmentation, *run->data, loaded->maxErrorM, minimumAutoSegmentPoints(*loaded));
        QVERIFY(used.settings.minDurationS > loaded->segmentation.settings.minDurationS);
        const auto expected
            = autoSegment(run->data->truthT, run->data->truthX, run->data->truthY, used.settings);
        QCOMPARE(run->project.segments.size(), expected.size());
        const QJsonArray segments = buildReportJson(run->project, *run->experiment, *run->data, run->result)
                                        .value(QStringLiteral("segments"))
                                        .toArray();
        QCOMPARE(segments.size(), qsizetype(expected.size()));
        for (qsizetype i = 0; i < segments.size(); ++i) {
            const QJsonObject s = segments[i].toObject();
            QCOMPARE(s.value(QStringLiteral("name")).toString(), expected[std::size_t(i)].name);
            QCOMPARE(s.value(QStringLiteral("start_s")).toDouble(), expected[std::size_t(i)].startS);
            QCOMPARE(s.value(QStringLiteral("model")).toString(),
                segmentModelName(expected[std::size_t(i)].model));
        }
        // Auto with hand-made segments is refused; a bad mode is named.
        QVERIFY(!parseProject(R"({"skytrace": 1, "truth": "t.csv", "segmentation": {"mode": "auto"},
            "segments": [{"start_s": 0, "end_s": 1}]})",
            path));
        auto bad
            = parseProject(R"({"skytrace": 1, "truth": "t.csv", "segmentation": {"mode": "magic"}})", path);
        QVERIFY(!bad && bad.error().message.contains(QStringLiteral("segmentation.mode")));
        // "max_gap_s": read, written back only when set, out of range named.
        auto gap = parseProject(
            R"({"skytrace": 1, "truth": "t.csv", "segmentation": {"mode": "auto", "max_gap_s": 2.5}})", path);
        QVERIFY2(gap, qPrintable(gap ? QString() : gap.error().toString()));
        QCOMPARE(gap->segmentation.settings.maxGapS.value_or(-1.0), 2.5);
        QVERIFY(!loaded->segmentation.settings.maxGapS);
        for (const char *value : { "0", "-1", "1e9", "\"wide\"" }) {
            const QByteArray json
                = QByteArray(
                      R"({"skytrace": 1, "truth": "t.csv", "segmentation": {"mode": "auto", "max_gap_s": )")
                + value + "}}";
            auto refused = parseProject(json, path);
            QVERIFY2(!refused, value);
            QVERIFY2(refused.error().message.contains(QStringLiteral("segmentation.max_gap_s")),
                qPrintable(refused.error().toString()));
            QCOMPARE(refused.error().file, path);
        }
    }
};

QTEST_GUILESS_MAIN(TestAutoSegmenter)
#include "tst_autosegmenter.moc"
