// Issue #15's automatic tools on a one-hour flight (targets: clock-offset search ≤ 200 ms, automatic
// segmentation ≤ 100 ms): a racetrack over the demo field of CV, CA and CT legs (36,000 truth samples
// at 10 Hz, ~3,600 RF estimates with the demo's glitches), the estimates 0.7 s late.

#include "analysis/analysisrun.h"
#include "analysis/autosegmenter.h"
#include "analysis/offsetestimator.h"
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
        e = estimateClockOffset(run.data.truthSeries(), run.data.estimatesLocal, run.project.alignment);
        benchmark::DoNotOptimize(e.offsetS);
    }
    state.counters["estimates"] = double(run.data.estimatesLocal.size());
    state.counters["offset_s"] = e.offsetS;
    state.counters["confidence_s"] = e.confidenceS;
}

void BM_AutoSegment_OneHour(benchmark::State &state)
{
    const AnalysisRun &run = racetrackHour();
    std::size_t n = 0;
    for (auto _ : state) {
        const auto segments = autoSegment(run.data.truthT, run.data.truthX, run.data.truthY);
        n = segments.size();
        benchmark::DoNotOptimize(n);
    }
    state.counters["truth_samples"] = double(run.data.truthT.size());
    state.counters["segments"] = double(n);
}

} // namespace

BENCHMARK(BM_OffsetSearch_OneHour)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AutoSegment_OneHour)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
