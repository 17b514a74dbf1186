// Latency of the live rerun (DESIGN §10: within one 60 Hz frame for the demo): from a parameter edit
// (an EditSegmentCommand pushed on the undo stack, as the q spin box does) to every view and table
// rebuilt and replotted — trajectory, timeline, CDF, segments and statistics — on the demo and on a
// simulated one-hour flight (3,600 RF estimates, 36,000 truth samples, ~170 segments), and on ten hours. The
// views are shown on the offscreen platform at the sizes they have in a 1600×1000 window.

#include "benchflight.h"
#include "benchmain.h"
#include "document/document.h"
#include "document/editsegmentcommand.h"
#include "panels/segmentspanel.h"
#include "panels/statisticspanel.h"
#include "views/cdfview.h"
#include "views/timelineview.h"
#include "views/trajectoryview.h"

#include <QHBoxLayout>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QVBoxLayout>
#include <benchmark/benchmark.h>

#include <memory>

using namespace skytrace;

namespace {

// The views and tables of the main window, laid out at about their size in the real window.
struct Workbench
{
    Document document;
    QWidget window;
    Workbench()
    {
        auto *layout = new QHBoxLayout(&window);
        auto *right = new QVBoxLayout;
        layout->addWidget(new TrajectoryView(&document), 5);
        right->addWidget(new TimelineView(&document));
        right->addWidget(new CdfView(&document));
        layout->addLayout(right, 6);
        layout->addWidget(new SegmentsPanel(&document));
        layout->addWidget(new StatisticsPanel(&document));
        window.resize(1600, 700);
        window.show();
    }
};

void runEdits(benchmark::State &state, const QString &projectPath)
{
    Workbench bench;
    const Status opened = bench.document.open(projectPath);
    if (!opened) {
        state.SkipWithError(qPrintable(opened.error().toString()));
        return;
    }
    QCoreApplication::processEvents();
    // The first segment that is filtered.
    int index = 0;
    while (bench.document.project().segments[std::size_t(index)].model == SegmentModel::Excluded)
        ++index;
    Segment segment = bench.document.project().segments[std::size_t(index)];
    double q = 0.5;
    for (auto _ : state) {
        q = q == 0.5 ? 2.0 : 0.5;
        segment.q = ProcessNoise { q, q, 0.01 };
        bench.document.undoStack()->push(new EditSegmentCommand(
            &bench.document, index, segment, QStringLiteral("q"), { .kind = SegmentEditMerge::Qx }));
        bench.document.waitForRerun();
        QCoreApplication::processEvents(); // the widgets' paint events
    }
    state.counters["points"] = double(bench.document.run()->result.points.size());
    state.counters["segments"] = double(bench.document.project().segments.size());
    state.counters["rerun_ms"] = bench.document.lastRerunMs();
}

void BM_EditToReplot_Demo(benchmark::State &state)
{
    runEdits(state, QStringLiteral(SKYTRACE_SOURCE_DIR "/resources/demo/demo.skytrace.json"));
}

void BM_EditToReplot_OneHour(benchmark::State &state)
{
    static QTemporaryDir dir;
    static const QString path
        = bench::writeRacetrackFlight(dir.path(), 3600.0, QStringLiteral("onehour.skytrace.json"));
    runEdits(state, path);
}

// Ten hours (36,000 RF estimates, 360,000 truth samples, ~1,700 segments): the rerun no longer fits
// in a frame and runs on the worker; reported, without a target (issue #13).
void BM_EditToReplot_TenHours(benchmark::State &state)
{
    static QTemporaryDir dir;
    static const QString path
        = bench::writeRacetrackFlight(dir.path(), 36000.0, QStringLiteral("tenhours.skytrace.json"));
    runEdits(state, path);
}

} // namespace

BENCHMARK(BM_EditToReplot_Demo)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_EditToReplot_OneHour)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(BM_EditToReplot_TenHours)->Unit(benchmark::kMillisecond)->MinTime(3.0);

SKYTRACE_BENCHMARK_MAIN_WITH_APPLICATION()
