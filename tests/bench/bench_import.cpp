// Import speed of the CSV truth reader (DESIGN §2): a 1,000,000-row file with ISO timestamps (ms),
// lat, lon and alt, generated once into a temporary directory. Target: ≥ 2 million rows/s.

#include "io/trackreader.h"

#include <QFile>
#include <QTemporaryDir>

#include <benchmark/benchmark.h>

#include <cstdio>
#include <memory>

using namespace skytrace;

namespace {

constexpr int kRows = 1000000;

const QString &truthFile()
{
    static std::unique_ptr<QTemporaryDir> dir;
    static QString path;
    if (path.isEmpty()) {
        dir = std::make_unique<QTemporaryDir>();
        path = dir->filePath(QStringLiteral("truth.csv"));
        QFile file(path);
        if (!file.open(QIODevice::WriteOnly))
            qFatal("cannot write %s", qPrintable(path));
        QByteArray block = QByteArrayLiteral("time,lat,lon,alt\n");
        char line[128];
        // 10 Hz from 2021-09-06T02:47:58Z, a slow spiral around a point.
        const qint64 t0 = 1630896478000;
        for (int i = 0; i < kRows; ++i) {
            const qint64 ms = t0 + qint64(i) * 100;
            const qint64 s = ms / 1000;
            const qint64 days = s / 86400;
            const int sod = int(s % 86400);
            // days since epoch → civil date (the range 2021-09 .. 2021-10 only: 1e6 rows at 10 Hz = 27.8 h)
            const int dayOfMonth = int(days - 18876) + 6; // 2021-09-06 is day 18876
            const int month = dayOfMonth > 30 ? 10 : 9;
            const int day = dayOfMonth > 30 ? dayOfMonth - 30 : dayOfMonth;
            const int n = std::snprintf(line, sizeof line,
                "2021-%02d-%02dT%02d:%02d:%02d.%03dZ,%.8f,%.8f,%.2f\n", month, day, sod / 3600, sod / 60 % 60,
                sod % 60, int(ms % 1000), 47.5726 + 1e-4 * std::sin(i * 1e-3),
                -122.6266 + 1e-4 * std::cos(i * 1e-3), 30.0 + (i % 1000) * 0.01);
            block.append(line, n);
            if (block.size() > (1 << 20)) {
                file.write(block);
                block.clear();
            }
        }
        file.write(block);
    }
    return path;
}

void BM_ReadTruthCsv(benchmark::State &state)
{
    const QString &path = truthFile();
    qint64 rows = 0;
    for (auto _ : state) {
        ReadReport report;
        auto track = readTrack(path, InputRole::Truth, {}, &report);
        if (!track) {
            state.SkipWithError(qPrintable(track.error().toString()));
            break;
        }
        if (track->fixes.size() != size_t(kRows)) {
            state.SkipWithError("wrong number of rows");
            break;
        }
        benchmark::DoNotOptimize(track->fixes.data());
        rows += report.rowsRead;
    }
    state.counters["rows"] = benchmark::Counter(double(rows), benchmark::Counter::kIsRate);
    state.counters["bytes"] = benchmark::Counter(double(QFile(path).size()) * double(state.iterations()),
        benchmark::Counter::kIsRate, benchmark::Counter::kIs1024);
}

} // namespace

// Real time: the rate includes reading the file, as a user waits for it.
BENCHMARK(BM_ReadTruthCsv)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

BENCHMARK_MAIN();
