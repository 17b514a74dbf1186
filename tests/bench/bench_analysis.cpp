// The live-rerun cost of the analysis itself (issue: demo re-analysis ≤ 1 ms, one-hour flight ≤ 10 ms):
// analyze() over prepared data — cleaning, per-segment EKF on raw and clean points, statistics and
// CDFs — without files or PROJ, exactly what a parameter edit reruns. Also the prepare stage (frame
// conversion + alignment) that frame/alignment edits rerun.

#include "analysis/analysisrun.h"
#include "benchflight.h"

#include <QTemporaryDir>

#include <benchmark/benchmark.h>

using namespace skytrace;

namespace {

AnalysisRun loadRun(const QString &projectPath)
{
    auto project = loadProject(projectPath);
    if (!project)
        qFatal("%s", qPrintable(project.error().toString()));
    auto run = runAnalysis(*project);
    if (!run)
        qFatal("%s", qPrintable(run.error().toString()));
    return std::move(run).value();
}

// One hour: straight 30 s legs and 12 s turns over the demo field, each its own segment.
const AnalysisRun &oneHourRun()
{
    static QTemporaryDir dir;
    static AnalysisRun run
        = loadRun(bench::writeRacetrackFlight(dir.path(), 3600.0, QStringLiteral("onehour.skytrace.json")));
    return run;
}

const AnalysisRun &demoRun()
{
    static AnalysisRun run
        = loadRun(QStringLiteral(SKYTRACE_SOURCE_DIR "/resources/demo/demo.skytrace.json"));
    return run;
}

void reanalyze(benchmark::State &state, const AnalysisRun &run, bool gatingAndSmoother, bool imm = false)
{
    Project project = run.project;
    project.filter.gating.enabled = gatingAndSmoother;
    project.filter.smoother = gatingAndSmoother;
    project.filter.imm.enabled = imm;
    for (auto _ : state) {
        AnalysisResult result = analyze(*run.data, project);
        benchmark::DoNotOptimize(result.run(Estimator::EkfClean).stats.mean);
    }
    state.counters["points"] = double(run.result.points.size());
    state.counters["segments"] = double(run.project.segments.size());
}

void BM_Reanalyze_Demo(benchmark::State &state) { reanalyze(state, demoRun(), false); }
void BM_Reanalyze_Demo_GatingSmoother(benchmark::State &state) { reanalyze(state, demoRun(), true); }
void BM_Reanalyze_OneHour(benchmark::State &state) { reanalyze(state, oneHourRun(), false); }
void BM_Reanalyze_OneHour_GatingSmoother(benchmark::State &state) { reanalyze(state, oneHourRun(), true); }

// Everything on: the gated run, the smoother and the IMM over the whole flight (raw and clean).
void BM_Reanalyze_Demo_All(benchmark::State &state) { reanalyze(state, demoRun(), true, true); }
void BM_Reanalyze_OneHour_All(benchmark::State &state) { reanalyze(state, oneHourRun(), true, true); }

void BM_Prepare_Demo(benchmark::State &state)
{
    const AnalysisRun &run = demoRun();
    for (auto _ : state) {
        auto data = prepareData(*run.experiment, run.project);
        benchmark::DoNotOptimize(data.hasValue());
    }
}

} // namespace

BENCHMARK(BM_Reanalyze_Demo)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Reanalyze_Demo_GatingSmoother)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Reanalyze_OneHour)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Reanalyze_OneHour_GatingSmoother)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Reanalyze_Demo_All)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Reanalyze_OneHour_All)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Prepare_Demo)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
