#pragma once

// main() of the benchmarks that need widgets (figures, views): a QApplication on the offscreen
// platform unless QT_QPA_PLATFORM says otherwise, then Google Benchmark.

#include <QApplication>
#include <benchmark/benchmark.h>

namespace skytrace::bench {

inline int runWithApplication(int argc, char **argv)
{
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}

} // namespace skytrace::bench

#define SKYTRACE_BENCHMARK_MAIN_WITH_APPLICATION()                                                           \
    int main(int argc, char **argv) { return skytrace::bench::runWithApplication(argc, argv); }
