// Issue #15's automatic tools (targets: clock-offset search ≤ 200 ms and automatic segmentation
// ≤ 100 ms on a one-hour flight, tuning every segment of the demo ≤ 2 s; reported: the RF-only
// segmentation and the strategy comparison of the hour). The one-hour flight: a racetrack
// over the demo field of CV, CA and CT legs (36,000 truth samples at 10 Hz, ~3,600 RF estimates with the
// demo's glitches), the estimates 0.7 s late.
// Issue #29: automatic segmentation of smooth flights of 1 h to 24 h (target: 3 h under 2 s, the time
// per sample growing at most 1.3× per doubling) and of the 17.9 M-row flight (one iteration each).

#include "analysis/analysisrun.h"
#include "analysis/autosegmenter.h"
#include "analysis/offsetestimator.h"
#include "analysis/rfsegmenter.h"
#include "analysis/strategies.h"
#include "analysis/tuning.h"
#include "sim/demoscenario.h"
#include "sim/experimentsimulator.h"
#include "sim/simulationwriter.h"

#include <QTemporaryDir>

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>

using namespace skytrace;

namespace {

const AnalysisRun &racetrackHour()
{
    static QTemporaryDir dir;
    static AnalysisRun run = [] {
        sim::Scenario s = sim::demoScenario();
        s.legs.clear();
        s.legs.push_back(sim::Leg::hover(10.0, 2.0));
        s.legs.push_back(sim::Leg::caAlongTrack(5.0, 2.0));
        for (double t = 15.0; t < 3600.0; t += 42.0) {
            s.legs.push_back(sim::Leg::cv(20.0));
            s.legs.push_back(sim::Leg::caAlongTrack(5.0, 1.0));
            s.legs.push_back(sim::Leg::ct(12.0, 15.0));
            s.legs.push_back(sim::Leg::caAlongTrack(5.0, -1.0));
        }
        s.truth.gaps.clear();
        s.rf.dropoutProbability = 0.0;
        s.rf.syncProbability = 0.0;
        auto result = sim::ExperimentSimulator::run(s);
        if (!result)
            qFatal("%s", qPrintable(result.error().toString()));
        for (sim::SimulatedEstimate &e : result->estimates)
            e.fix.t -= secondsToNs(0.7);
        sim::SimulationFileNames names;
        names.project = QStringLiteral("racetrack.skytrace.json");
        if (!sim::SimulationWriter::writeAll(*result, dir.path(), names))
            qFatal("cannot write the one-hour flight");
        auto project = loadProject(dir.path() + QLatin1Char('/') + names.project);
        if (!project)
            qFatal("%s", qPrintable(project.error().toString()));
        project->alignment.offsetS = 0.7;
        auto analysed = runAnalysis(*project);
        if (!analysed)
            qFatal("%s", qPrintable(analysed.error().toString()));
        return std::move(analysed).value();
    }();
    return run;
}

struct Truth
{
    std::vector<double> t, x, y;
};

// A survey flown smoothly, the case PELT could not prune (issue #29): lawnmower lines of 10 min at
// 14 m/s (8.4 km), the speed drifting ±5 cm/s over a minute and the heading wandering 0.1 °/s, joined
// by 180° turns of 60 s (3.3 °/s) whose rate ramps in and out over 5 s; 2 cm of GPS noise. Each line
// and each turn is one segment of the optimum. Truth arrays directly: the segmenter's input, no files.
Truth smoothSurvey(std::size_t samples)
{
    constexpr double dt = 0.1, line = 600.0, turn = 60.0, ramp = 5.0;
    constexpr double rate = std::numbers::pi / (turn - ramp); // the ramps turn half as fast
    Truth f;
    f.t.resize(samples);
    f.x.resize(samples);
    f.y.resize(samples);
    std::mt19937_64 random(29);
    std::normal_distribution<double> noise(0.0, 0.02);
    double x = 0.0, y = 0.0, heading = 0.0;
    for (std::size_t i = 0; i < samples; ++i) {
        const double t = double(i) * dt;
        f.t[i] = t;
        f.x[i] = x + noise(random);
        f.y[i] = y + noise(random);
        const double lap = std::fmod(t, line + turn), u = lap - line;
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

// The worst case of the unbounded search: one wide orbit (0.57 °/s at 14 m/s, a radius of 1.4 km) for
// the whole flight, the speed drifting ±5 cm/s, 2 cm of GPS noise — one segment, so no candidate is
// ever pruned.
Truth orbit(std::size_t samples)
{
    constexpr double dt = 0.1, rate = 0.01;
    Truth f;
    f.t.resize(samples);
    f.x.resize(samples);
    f.y.resize(samples);
    std::mt19937_64 random(29);
    std::normal_distribution<double> noise(0.0, 0.02);
    double x = 0.0, y = 0.0, heading = 0.0;
    for (std::size_t i = 0; i < samples; ++i) {
        const double t = double(i) * dt;
        f.t[i] = t;
        f.x[i] = x + noise(random);
        f.y[i] = y + noise(random);
        const double speed = 14.0 + 0.05 * std::sin(2.0 * std::numbers::pi * t / 60.0);
        x += speed * std::cos(heading) * dt;
        y += speed * std::sin(heading) * dt;
        heading += rate * dt;
    }
    return f;
}

// tests/bench/make_big_flight.py's racetrack (30 s legs at 10 m/s, 12 s half turns; its 17.9 M rows
// are the scale check of issue #14), positions rounded to 1 mm as its 8-decimal degrees are.
Truth bigRacetrack(std::size_t samples)
{
    constexpr double speed = 10.0, leg = 30.0, turn = 12.0, lap = 2.0 * (leg + turn);
    const double radius = speed * turn / std::numbers::pi;
    Truth f;
    f.t.resize(samples);
    f.x.resize(samples);
    f.y.resize(samples);
    for (std::size_t i = 0; i < samples; ++i) {
        const double t = double(i) / 10.0;
        double u = std::fmod(t, lap), x, y;
        if (u < leg) {
            x = -150.0 + speed * u;
            y = -radius;
        } else if ((u -= leg) < turn) {
            const double a = -std::numbers::pi / 2 + std::numbers::pi * u / turn;
            x = 150.0 + radius * std::cos(a);
            y = radius * std::sin(a);
        } else if ((u -= turn) < leg) {
            x = 150.0 - speed * u;
            y = radius;
        } else {
            const double a = std::numbers::pi / 2 + std::numbers::pi * (u - leg) / turn;
            x = -150.0 + radius * std::cos(a);
            y = radius * std::sin(a);
        }
        f.t[i] = t;
        f.x[i] = std::round(x * 1000.0) / 1000.0;
        f.y[i] = std::round(y * 1000.0) / 1000.0;
    }
    return f;
}

void runAutoSegment(benchmark::State &state, const Truth &f)
{
    std::size_t n = 0;
    for (auto _ : state) {
        const auto segments = autoSegment(f.t, f.x, f.y);
        n = segments.size();
        benchmark::DoNotOptimize(n);
    }
    state.counters["truth_samples"] = double(f.t.size());
    state.counters["segments"] = double(n);
    // Seconds per sample: what must grow at most 1.3× per doubling of the flight.
    state.counters["s_per_sample"] = benchmark::Counter(
        double(f.t.size()), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// Arguments: hours at 10 Hz; the survey (0) or the orbit (1).
void BM_AutoSegment_Smooth(benchmark::State &state)
{
    const std::size_t samples = std::size_t(state.range(0)) * 36'000;
    runAutoSegment(state, state.range(1) ? orbit(samples) : smoothSurvey(samples));
}

// The 17.9 M-row flight (20.7 days at 10 Hz): make_big_flight.py's racetrack (0) and the smooth
// survey (1).
void BM_AutoSegment_BigFlight(benchmark::State &state)
{
    constexpr std::size_t rows = 17'900'000;
    runAutoSegment(state, state.range(0) ? smoothSurvey(rows) : bigRacetrack(rows));
}

void BM_OffsetSearch_OneHour(benchmark::State &state)
{
    const AnalysisRun &run = racetrackHour();
    OffsetEstimate e;
    for (auto _ : state) {
        e = estimateClockOffset(run.data->truthSeries(), run.data->estimatesLocal, run.project.alignment);
        benchmark::DoNotOptimize(e.offsetS);
    }
    state.counters["estimates"] = double(run.data->estimatesLocal.size());
    state.counters["offset_s"] = e.offsetS;
    state.counters["confidence_s"] = e.confidenceS;
}

void BM_AutoSegment_OneHour(benchmark::State &state)
{
    const AnalysisRun &run = racetrackHour();
    std::size_t n = 0;
    for (auto _ : state) {
        const auto segments = autoSegment(run.data->truthT, run.data->truthX, run.data->truthY);
        n = segments.size();
        benchmark::DoNotOptimize(n);
    }
    state.counters["truth_samples"] = double(run.data->truthT.size());
    state.counters["segments"] = double(n);
}

// The truth-free segmentation of the same hour (its ~3,600 RF estimates).
void BM_RfSegment_OneHour(benchmark::State &state)
{
    const AnalysisRun &run = racetrackHour();
    const std::vector<Measurement> z = rfMeasurements(*run.data);
    std::size_t n = 0;
    for (auto _ : state) {
        const RfSegmentation found = autoSegmentFromRf(z);
        n = found.segments.size();
        benchmark::DoNotOptimize(n);
    }
    state.counters["estimates"] = double(z.size());
    state.counters["segments"] = double(n);
}

// The strategy comparison (seven analyses, both segmentations, oracle and likelihood tuning) of the
// hour: what the Strategies panel's Compare and --strategies cost on a long flight.
void BM_Strategies_OneHour(benchmark::State &state)
{
    const AnalysisRun &run = racetrackHour();
    // The simulated hour has no hand-made segments: its truth-based ones stand in for them.
    Project project = run.project;
    project.segments = autoSegment(run.data->truthT, run.data->truthX, run.data->truthY);
    int common = 0;
    for (auto _ : state) {
        const StrategyComparison c = compareStrategies(*run.data, project);
        common = c.common;
        benchmark::DoNotOptimize(common);
    }
    state.counters["common_points"] = common;
}

void BM_TuneAll_Demo(benchmark::State &state)
{
    static const AnalysisRun run = [] {
        auto project = loadProject(QStringLiteral(SKYTRACE_SOURCE_DIR "/resources/demo/demo.skytrace.json"));
        if (!project)
            qFatal("%s", qPrintable(project.error().toString()));
        auto analysed = runAnalysis(*project);
        if (!analysed)
            qFatal("%s", qPrintable(analysed.error().toString()));
        return std::move(analysed).value();
    }();
    TuningOptions options;
    options.objective = state.range(0) ? TuningObjective::InnovationLikelihood : TuningObjective::Oracle;
    options.tuneR = state.range(1) != 0;
    int evaluations = 0;
    for (auto _ : state) {
        const auto fits = tuneSegments(*run.data, run.project, options);
        evaluations = 0;
        for (const SegmentTuning &f : fits)
            evaluations += f.evaluations;
        benchmark::DoNotOptimize(evaluations);
    }
    state.counters["evaluations"] = evaluations;
}

} // namespace

BENCHMARK(BM_TuneAll_Demo)
    ->ArgNames({ "likelihood", "r" })
    ->ArgsProduct({ { 0, 1 }, { 0, 1 } })
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OffsetSearch_OneHour)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AutoSegment_OneHour)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AutoSegment_Smooth)
    ->ArgNames({ "hours", "orbit" })
    ->ArgsProduct({ { 1, 3, 10, 24 }, { 0, 1 } })
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);
BENCHMARK(BM_AutoSegment_BigFlight)
    ->ArgName("smooth")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK(BM_RfSegment_OneHour)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Strategies_OneHour)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK_MAIN();
