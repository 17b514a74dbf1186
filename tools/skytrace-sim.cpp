// skytrace-sim: generate a simulated passive-RF experiment (truth, estimates, sensors, project).
//   skytrace-sim --demo --out DIR [--seed N] [--quiet]
// Prints the error statistics of the estimates against the simulated truth, so that the demo can be
// checked against the paper's numbers (DESIGN §11). Exit codes: 0 ok, 1 usage, 3 cannot write.

#include "geo/localframe.h"
#include "rf/tdoacrlb.h"
#include "sim/demoscenario.h"
#include "sim/experimentsimulator.h"
#include "sim/simulationwriter.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QFile>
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
    parser.addOptions({ demo, outDir, seed, quiet, diagnostics });
    parser.process(app);

    QTextStream err(stderr);
    if (!parser.isSet(demo) || !parser.isSet(outDir)) {
        err << "usage: skytrace-sim --demo --out DIR [--seed N]\n";
        return 1;
    }
    quint64 seedValue = sim::kDemoSeed;
    if (parser.isSet(seed)) {
        bool ok = false;
        seedValue = parser.value(seed).toULongLong(&ok);
        if (!ok) {
            err << "skytrace-sim: --seed needs a non-negative integer\n";
            return 1;
        }
    }
    const auto result = sim::ExperimentSimulator::run(sim::demoScenario(seedValue));
    if (!result) {
        err << "skytrace-sim: " << result.error().toString() << "\n";
        return 1;
    }
    const Status written = sim::SimulationWriter::writeAll(*result, parser.value(outDir));
    if (!written) {
        err << "skytrace-sim: " << written.error().toString() << "\n";
        return 3;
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
