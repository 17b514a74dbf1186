// Issue #15's automatic tools (targets: clock-offset search ≤ 200 ms and automatic segmentation
// ≤ 100 ms on a one-hour flight, tuning every segment of the demo ≤ 2 s; reported: the RF-only
// segmentation and the strategy comparison of the hour). The one-hour flight: a racetrack
// over the demo field of CV, CA and CT legs (36,000 truth samples at 10 Hz, ~3,600 RF estimates with the
// demo's glitches), the estimates 0.7 s late.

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
BENCHMARK(BM_RfSegment_OneHour)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Strategies_OneHour)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK_MAIN();
