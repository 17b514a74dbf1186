// The headless stages of issue #13 on one-hour and ten-hour simulated flights (benchflight.h):
// the track export (GPX + KML + GeoJSON), each figure in PNG + PDF + SVG at the command line's
// defaults (7.16 × 4 in, 300 dpi), and the whole `skytrace --headless` run with and without figures
// (read + prepare + analyze + tables + tracks [+ figures], staged and moved into --out).
// Arguments: hours (1 or 10); the whole run also takes figures (0/1). The ten-hour cases run one
// iteration each (seconds per iteration before the rework). Before the segment grid was paginated
// (issue #13) BM_FigureSegments drew every panel on one page (at most 20 in tall); now it writes
// every page of 24 panels. The figure benchmarks take a second argument, decimate (0/1): 0 hands
// QCustomPlot every sample as before issue #13's decimation, 1 decimates to the output's resolution
// (the default); BM_FigureTrajectory counts the truth points the plot holds.
//   build/tests/bench/bench_headless --benchmark_filter=Tracks

#include "benchflight.h"
#include "benchmain.h"
#include "commandline.h"
#include "export/trackexport.h"
#include "figures/figureexporter.h"
#include "headlessrunner.h"
#include "plots/plotdecimation.h"
#include "plots/qcpinclude.h"

#include <QDir>
#include <QTemporaryDir>
#include <QTextStream>
#include <benchmark/benchmark.h>

#include <array>
#include <map>

using namespace skytrace;

namespace {

struct Flight
{
    QTemporaryDir dir;
    QString project;
    AnalysisRun run;
};

const Flight &flight(int hours)
{
    static std::map<int, std::unique_ptr<Flight>> flights;
    std::unique_ptr<Flight> &f = flights[hours];
    if (!f) {
        f = std::make_unique<Flight>();
        f->project = bench::writeRacetrackFlight(
            f->dir.path(), hours * 3600.0, QStringLiteral("flight%1h.skytrace.json").arg(hours));
        auto project = loadProject(f->project);
        if (!project)
            qFatal("%s", qPrintable(project.error().toString()));
        auto run = runAnalysis(*project);
        if (!run)
            qFatal("%s", qPrintable(run.error().toString()));
        f->run = std::move(run).value();
    }
    return *f;
}

void counters(benchmark::State &state, const AnalysisRun &run)
{
    state.counters["truth"] = double(run.data->truthCount());
    state.counters["estimates"] = double(run.data->estimateCount());
    state.counters["segments"] = double(run.project.segments.size());
}

void BM_Tracks(benchmark::State &state)
{
    const Flight &f = flight(int(state.range(0)));
    QTemporaryDir out;
    for (auto _ : state) {
        if (const Status s = exportAllTracks(f.run, out.path()); !s)
            state.SkipWithError(qPrintable(s.error().toString()));
    }
    counters(state, f.run);
}

double resolution(const benchmark::State &state)
{
    return state.range(1) ? FigureExporter::kAutomaticResolution : 0.0;
}

// Every page of one figure in PNG + PDF + SVG, as exportAllFigures writes it.
void figure(benchmark::State &state, FigureKind kind)
{
    const Flight &f = flight(int(state.range(0)));
    QTemporaryDir out;
    for (auto _ : state) {
        if (const Status s = FigureExporter::exportFigureFiles(kind, f.run, out.path(),
                { FigureFormat::Png, FigureFormat::Pdf, FigureFormat::Svg }, QSizeF(7.16, 4.0), 300, nullptr,
                resolution(state));
            !s)
            state.SkipWithError(qPrintable(s.error().toString()));
    }
    counters(state, f.run);
    state.counters["pages"] = FigureExporter::pageCount(kind, f.run);
    if (kind == FigureKind::Trajectory) {
        // The truth points the figure's plot holds (built at the figure's logical size).
        QCustomPlot plot;
        plot.resize(687, 384);
        const double r = state.range(1) ? exportDecimationResolution(true, 300, true) : 0.0;
        FigureExporter::renderFigure(kind, f.run, &plot, PlotStyle::printStyle(7.16), 0, r);
        for (int i = 0; i < plot.plottableCount(); ++i)
            if (plot.plottable(i)->objectName() == QLatin1String("truth"))
                state.counters["truth_points"] = double(plot.plottable(i)->interface1D()->dataCount());
    }
}

void BM_FigureTrajectory(benchmark::State &state) { figure(state, FigureKind::Trajectory); }
void BM_FigureSpeed(benchmark::State &state) { figure(state, FigureKind::Speed); }
void BM_FigureCdf(benchmark::State &state) { figure(state, FigureKind::Cdf); }
void BM_FigureSegments(benchmark::State &state) { figure(state, FigureKind::Segments); }

// One figure in one format (arguments: hours, kind 0–3 = trajectory, speed, cdf, segments, format
// 0–2 = PNG, PDF, SVG): where a figure's time goes.
void BM_FigureFormat(benchmark::State &state)
{
    const Flight &f = flight(int(state.range(0)));
    const FigureKind kind = std::array { FigureKind::Trajectory, FigureKind::Speed, FigureKind::Cdf,
        FigureKind::Segments }[std::size_t(state.range(1))];
    const FigureFormat format
        = std::array { FigureFormat::Png, FigureFormat::Pdf, FigureFormat::Svg }[std::size_t(state.range(2))];
    QTemporaryDir out;
    for (auto _ : state) {
        if (const Status s = FigureExporter::exportFigureFiles(kind, f.run, out.path(), { format },
                QSizeF(7.16, 4.0), 300, nullptr, FigureExporter::kAutomaticResolution);
            !s)
            state.SkipWithError(qPrintable(s.error().toString()));
    }
    state.counters["pages"] = FigureExporter::pageCount(kind, f.run);
}

// One PNG file of one figure as the export dialog's step writes it (FigureExporter::exportFigure:
// built and rendered from the GUI thread, the painting on a pool thread while it waits; arguments:
// hours, kind 0–3).
void BM_ExportDialogPng(benchmark::State &state)
{
    const Flight &f = flight(int(state.range(0)));
    const FigureKind kind = std::array { FigureKind::Trajectory, FigureKind::Speed, FigureKind::Cdf,
        FigureKind::Segments }[std::size_t(state.range(1))];
    QTemporaryDir out;
    const QSizeF size = FigureExporter::figureSize(kind, f.run, QSizeF(7.16, 4.0), 0);
    for (auto _ : state) {
        if (const Status s = FigureExporter::exportFigure(
                kind, f.run, out.filePath(QStringLiteral("figure.png")), FigureFormat::Png, size, 300);
            !s)
            state.SkipWithError(qPrintable(s.error().toString()));
    }
}

// All figures as the headless run writes them (exportAllFigures).
void BM_Figures(benchmark::State &state)
{
    const Flight &f = flight(int(state.range(0)));
    QTemporaryDir out;
    const QStringList formats { QStringLiteral("png"), QStringLiteral("pdf"), QStringLiteral("svg") };
    for (auto _ : state) {
        if (const Status s = FigureExporter::exportAllFigures(
                f.run, out.path(), formats, { 7.16, 4.0 }, 300, nullptr, nullptr, resolution(state));
            !s)
            state.SkipWithError(qPrintable(s.error().toString()));
    }
    counters(state, f.run);
}

// The whole headless run from the project file, as `skytrace --headless --project F --out D`.
void BM_Headless(benchmark::State &state)
{
    const Flight &f = flight(int(state.range(0)));
    CommandLine options;
    options.headless = true;
    options.project = f.project;
    if (state.range(1) == 0)
        options.formats.clear(); // no figures
    QTemporaryDir out;
    int n = 0;
    for (auto _ : state) {
        options.outDir = out.filePath(QStringLiteral("run%1").arg(++n));
        QString outText, errText;
        QTextStream o(&outText), e(&errText);
        if (runHeadless(options, o, e) != ExitOk)
            state.SkipWithError(qPrintable(errText));
        state.PauseTiming();
        QDir(options.outDir).removeRecursively();
        state.ResumeTiming();
    }
    counters(state, f.run);
}

void hours(benchmark::internal::Benchmark *b) { b->ArgName("hours")->Unit(benchmark::kMillisecond); }

} // namespace

BENCHMARK(BM_Tracks)->Apply(hours)->Arg(1)->Arg(10);
void hoursDecimate(benchmark::internal::Benchmark *b)
{
    b->ArgNames({ "hours", "decimate" })->Unit(benchmark::kMillisecond)->ArgsProduct({ { 1, 10 }, { 0, 1 } });
}

BENCHMARK(BM_FigureTrajectory)->Apply(hoursDecimate);
BENCHMARK(BM_FigureSpeed)->Apply(hoursDecimate);
BENCHMARK(BM_FigureCdf)->Apply(hoursDecimate);
BENCHMARK(BM_FigureSegments)->Apply(hoursDecimate);
BENCHMARK(BM_Figures)->Apply(hoursDecimate);
BENCHMARK(BM_FigureFormat)
    ->ArgNames({ "hours", "kind", "format" })
    ->Unit(benchmark::kMillisecond)
    ->ArgsProduct({ { 1, 10 }, { 0, 1, 2, 3 }, { 0, 1, 2 } });
BENCHMARK(BM_ExportDialogPng)
    ->ArgNames({ "hours", "kind" })
    ->Unit(benchmark::kMillisecond)
    ->ArgsProduct({ { 1, 10 }, { 0, 1, 3 } });
BENCHMARK(BM_Headless)
    ->ArgNames({ "hours", "figures" })
    ->Unit(benchmark::kMillisecond)
    ->ArgsProduct({ { 1, 10 }, { 0, 1 } });

SKYTRACE_BENCHMARK_MAIN_WITH_APPLICATION()
