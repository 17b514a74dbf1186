// skytrace-sim: generate a simulated passive-RF experiment (truth, estimates, sensors, project).
//   skytrace-sim --demo --out DIR [--seed N] [--quiet]
//   skytrace-sim --truth FILE [--sensors FILE | --sensor-layout square:300] --out DIR [--seed N]
//                [--timing-sigma-ns 15] [--glitch-rate 0.1] [--rate-hz 1]
// The first simulates the demo scenario; the second simulates an RF network's estimates for a real
// flight log (read by the normal readers) and writes <stem>-rf-estimates.csv, <stem>-rf-sensors.csv
// and <stem>-rf.skytrace.json, a project that opens directly. Prints the error statistics of the
// estimates against the truth, so that the demo can be checked against the paper's numbers
// (DESIGN §11). Exit codes: 0 ok, 1 usage, 2 bad input, 3 cannot write.

#include "analysis/experiment.h"
#include "geo/localframe.h"
#include "io/trackreader.h"
#include "rf/tdoacrlb.h"
#include "sim/demoscenario.h"
#include "sim/experimentsimulator.h"
#include "sim/simulationwriter.h"
#include "sim/truthrfsimulation.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTextStream>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace skytrace;

namespace {

double percentile(std::vector<double> values, double p)
{
    if (values.empty())
        return std::nan("");
    std::sort(values.begin(), values.end());
    const double pos = p * double(values.size() - 1);
    const size_t lo = size_t(std::floor(pos));
    const size_t hi = std::min(lo + 1, values.size() - 1);
    return values[lo] + (pos - double(lo)) * (values[hi] - values[lo]);
}

QByteArray diagnosticsCsv(const sim::SimulationResult &result)
{
    // GDOP at the true position (nominal flight altitude), in a frame built like the simulator's.
    double lat = 0.0;
    double lon = 0.0;
    for (const Sensor &s : result.sensors) {
        lat += s.lat;
        lon += s.lon;
    }
    const auto frame
        = LocalFrame::create(FrameSpec {}, lat / result.sensors.size(), lon / result.sensors.size());
    std::vector<Eigen::Vector3d> sensors;
    for (const Sensor &s : result.sensors) {
        const Eigen::Vector2d xy = frame->toLocal(s.lat, s.lon);
        sensors.push_back({ xy.x(), xy.y(), s.alt });
    }
    QByteArray out = "t_s,error_m,glitch,multipath,gdop,truth_x_m,truth_y_m,est_x_m,est_y_m\n";
    const TimeNs t0 = result.truth.fixes.empty() ? 0 : result.truth.fixes.front().t;
    for (const sim::SimulatedEstimate &e : result.estimates) {
        const double gdop
            = rf::gdopAt(sensors, { e.truthLocal.x(), e.truthLocal.y(), sensors[0].z() + 36.0 });
        out += QByteArray::number(nsToSeconds(e.fix.t - t0), 'f', 3) + ','
            + QByteArray::number(e.errorM, 'f', 2) + ',' + QByteArray::number(int(e.glitch)) + ','
            + QByteArray::number(int(e.multipath)) + ',' + QByteArray::number(gdop, 'f', 3) + ','
            + QByteArray::number(e.truthLocal.x(), 'f', 2) + ','
            + QByteArray::number(e.truthLocal.y(), 'f', 2) + ',' + QByteArray::number(e.local.x(), 'f', 2)
            + ',' + QByteArray::number(e.local.y(), 'f', 2) + '\n';
    }
    return out;
}

void printSummary(const sim::SimulationResult &result, QTextStream &out)
{
    std::vector<double> clean;
    double rawMax = 0.0;
    int glitches = 0;
    for (const sim::SimulatedEstimate &e : result.estimates) {
        rawMax = std::max(rawMax, e.errorM);
        if (e.errorM > 60.0)
            ++glitches;
        else
            clean.push_back(e.errorM);
    }
    double mean = 0.0;
    for (double d : clean)
        mean += d;
    mean /= std::max<size_t>(clean.size(), 1);
    const int k = int(result.estimates.size());
    out << "truth samples   " << result.truth.fixes.size() << "\n"
        << "flight duration " << QString::number(result.flightDurationS, 'f', 1) << " s\n"
        << "detections      " << result.detections << " (dropped " << result.droppedDetections
        << ", unsolved " << result.unsolved << ")\n"
        << "estimates K     " << k << "\n"
        << "error > 60 m    " << glitches << " ("
        << QString::number(100.0 * glitches / std::max(k, 1), 'f', 1) << " %)\n"
        << "clean mean      " << QString::number(mean, 'f', 2) << " m\n"
        << "clean p90       " << QString::number(percentile(clean, 0.9), 'f', 2) << " m\n"
        << "clean max       " << QString::number(percentile(clean, 1.0), 'f', 2) << " m\n"
        << "raw max         " << QString::number(rawMax, 'f', 2) << " m\n"
        << "segments\n";
    for (const sim::SimulatedSegment &s : result.segments) {
        out << "  " << s.name.leftJustified(9) << s.model.leftJustified(9)
            << QString::number(s.startS, 'f', 3) << " – " << QString::number(s.endS, 'f', 3) << " s\n";
    }
}

// --truth: reads the flight and the sensors (or makes the layout), simulates, writes the estimates,
// the sensors and a project next to each other. Returns the exit code.
int simulateForTruth(const QString &truthPath, const QString &sensorsPath, const QString &layout,
    const sim::TruthRfSettings &settings, const QString &outDir, Expected<sim::SimulationResult> &result,
    QTextStream &err)
{
    InputSpec truthSpec;
    truthSpec.path = QFileInfo(truthPath).absoluteFilePath();
    auto truth = readTrack(truthSpec.path, InputRole::Truth, readOptionsFor(truthSpec));
    if (!truth) {
        err << "skytrace-sim: " << truth.error().toString() << "\n";
        return 2;
    }
    Expected<std::vector<Sensor>> sensors = sensorsPath.isEmpty()
        ? sim::sensorLayout(layout, *truth)
        : readSensors(QFileInfo(sensorsPath).absoluteFilePath(), ReadOptions {});
    if (!sensors) {
        err << "skytrace-sim: " << sensors.error().toString() << "\n";
        return sensorsPath.isEmpty() ? 1 : 2;
    }
    result = sim::simulateRfForTruth(*truth, *sensors, settings);
    if (!result) {
        err << "skytrace-sim: " << result.error().toString() << "\n";
        return 2;
    }
    const QString stem = QFileInfo(truthPath).completeBaseName();
    const sim::RfSimulationFiles files = sim::rfSimulationFiles(outDir, stem, false);
    const QString projectPath = QDir(outDir).absoluteFilePath(stem + QStringLiteral("-rf.skytrace.json"));
    Status written = sim::writeRfSimulation(*result, files);
    if (written)
        written = saveProject(sim::projectForRfSimulation(truthSpec, *truth, files), projectPath);
    if (!written) {
        err << "skytrace-sim: " << written.error().toString() << "\n";
        return 3;
    }
    QTextStream(stdout) << "project         " << projectPath << "\n";
    return 0;
}

} // namespace

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("skytrace-sim"));
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Simulate a passive-RF UAV localization experiment."));
    parser.addHelpOption();
    const QCommandLineOption demo(
        QStringLiteral("demo"), QStringLiteral("Simulate the demo scenario (DESIGN §11)."));
    const QCommandLineOption outDir(
        QStringLiteral("out"), QStringLiteral("Output directory."), QStringLiteral("DIR"));
    const QCommandLineOption seed(
        QStringLiteral("seed"), QStringLiteral("Random seed (default: the demo's)."), QStringLiteral("N"));
    const QCommandLineOption quiet(QStringLiteral("quiet"), QStringLiteral("Do not print the statistics."));
    const QCommandLineOption diagnostics(QStringLiteral("diagnostics"),
        QStringLiteral("Also write per-estimate diagnostics (error, glitch, "
                       "multipath, GDOP) to FILE."),
        QStringLiteral("FILE"));
    const QCommandLineOption truthFile(QStringLiteral("truth"),
        QStringLiteral("Simulate RF estimates for this flight log (any truth format)."),
        QStringLiteral("FILE"));
    const QCommandLineOption sensorsFile(QStringLiteral("sensors"),
        QStringLiteral("Sensor positions (any sensors format)."), QStringLiteral("FILE"));
    const QCommandLineOption layout(QStringLiteral("sensor-layout"),
        QStringLiteral("Sensor layout around the flight: square:SIDE_M (default square:300)."),
        QStringLiteral("LAYOUT"));
    const QCommandLineOption timingSigma(QStringLiteral("timing-sigma-ns"),
        QStringLiteral("Arrival-time noise per sensor in ns (default 15)."), QStringLiteral("NS"));
    const QCommandLineOption glitchRate(QStringLiteral("glitch-rate"),
        QStringLiteral("Share of detections from another emitter (default 0.1)."), QStringLiteral("P"));
    const QCommandLineOption rateHz(QStringLiteral("rate-hz"),
        QStringLiteral("Mean estimate rate in Hz (default 1)."), QStringLiteral("HZ"));
    parser.addOptions({ demo, truthFile, sensorsFile, layout, timingSigma, glitchRate, rateHz, outDir, seed,
        quiet, diagnostics });
    parser.process(app);

    QTextStream err(stderr);
    if (parser.isSet(demo) == parser.isSet(truthFile) || !parser.isSet(outDir)
        || (parser.isSet(sensorsFile) && parser.isSet(layout))) {
        err << "usage: skytrace-sim --demo --out DIR [--seed N]\n"
               "       skytrace-sim --truth FILE [--sensors FILE | --sensor-layout square:300] --out DIR\n"
               "                    [--seed N] [--timing-sigma-ns 15] [--glitch-rate 0.1] [--rate-hz 1]\n";
        return 1;
    }
    quint64 seedValue = parser.isSet(demo) ? sim::kDemoSeed : 1;
    if (parser.isSet(seed)) {
        bool ok = false;
        seedValue = parser.value(seed).toULongLong(&ok);
        if (!ok) {
            err << "skytrace-sim: --seed needs a non-negative integer\n";
            return 1;
        }
    }
    Expected<sim::SimulationResult> result = makeError(QString());
    if (parser.isSet(demo)) {
        result = sim::ExperimentSimulator::run(sim::demoScenario(seedValue));
        if (!result) {
            err << "skytrace-sim: " << result.error().toString() << "\n";
            return 1;
        }
        const Status written = sim::SimulationWriter::writeAll(*result, parser.value(outDir));
        if (!written) {
            err << "skytrace-sim: " << written.error().toString() << "\n";
            return 3;
        }
    } else {
        sim::TruthRfSettings settings;
        settings.seed = seedValue;
        const std::pair<const QCommandLineOption *, double *> numbers[]
            = { { &timingSigma, &settings.timingSigmaNs }, { &glitchRate, &settings.glitchRate },
                  { &rateHz, &settings.rateHz } };
        for (const auto &[option, value] : numbers) {
            if (!parser.isSet(*option))
                continue;
            bool ok = false;
            *value = parser.value(*option).toDouble(&ok);
            if (!ok) {
                err << "skytrace-sim: --" << option->names().constFirst() << " needs a number\n";
                return 1;
            }
        }
        const int exit = simulateForTruth(parser.value(truthFile), parser.value(sensorsFile),
            parser.isSet(layout) ? parser.value(layout) : QStringLiteral("square:300"), settings,
            parser.value(outDir), result, err);
        if (exit != 0)
            return exit;
    }
    if (parser.isSet(diagnostics)) {
        QFile file(parser.value(diagnostics));
        if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate)) {
            err << "skytrace-sim: cannot write " << file.fileName() << "\n";
            return 3;
        }
        file.write(diagnosticsCsv(*result));
    }
    if (!parser.isSet(quiet)) {
        QTextStream out(stdout);
        printSummary(*result, out);
    }
    return 0;
}
