// skytrace-sim: generate a simulated passive-RF experiment (truth, estimates, sensors, project).
//   skytrace-sim --demo --out DIR [--seed N] [--quiet]
//   skytrace-sim --truth FILE [--sensors FILE | --sensor-layout square:300] --out DIR [--seed N]
//                [--timing-sigma-ns 15] [--glitch-rate 0.1] [--rate-hz 1]
// The first simulates the demo scenario; the second simulates an RF network's estimates for a real
// flight log (read by the normal readers) and writes <stem>-rf-estimates.csv, <stem>-rf-sensors.csv
// and <stem>-rf.skytrace.json, a project that opens directly. Prints the error statistics of the
// estimates against the truth, so that the demo can be checked against the paper's numbers
// (DESIGN §11). Exit codes: 0 ok, 1 usage (every option's value and range is checked before a file
// is read), 2 bad input (a file that cannot be read, sensors that cannot locate the flight — more
// than 100 km from it, at 0, 0 — or a simulation that made no estimate: nothing is written then),
// 3 cannot write. Every error is one line on stderr that names the option, or the file as
// "file: problem" (Error::toString).

#include "analysis/experiment.h"
#include "geo/localframe.h"
#include "io/trackreader.h"
#include "rf/tdoacrlb.h"
#include "sim/demoscenario.h"
#include "sim/experimentsimulator.h"
#include "sim/simulationwriter.h"
#include "sim/truthrfsimulation.h"
#include "util/atomicwrite.h"
#include "util/oneline.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QLocale>
#include <QTextStream>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

using namespace skytrace;

namespace {

// A range's limit as written in a message: "0.1", "100000" (never "1e+05").
QString limitText(double value) { return QString::number(value, 'f', QLocale::FloatingPointShortest); }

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
    const GeoPoint centre = sim::centreOf(result.sensors);
    const auto frame = LocalFrame::create(FrameSpec {}, centre.lat, centre.lon);
    QByteArray out = "t_s,error_m,glitch,multipath,gdop,truth_x_m,truth_y_m,est_x_m,est_y_m\n";
    if (!frame || result.sensors.empty())
        return out;
    std::vector<Eigen::Vector3d> sensors;
    for (const Sensor &s : result.sensors) {
        const Eigen::Vector2d xy = frame->toLocal(s.lat, s.lon);
        sensors.push_back({ xy.x(), xy.y(), s.alt });
    }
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

// "12.34 m", or "none" when there is no value (no clean estimate): never "nan m".
QString metresText(double metres)
{
    return std::isfinite(metres) ? QString::number(metres, 'f', 2) + QStringLiteral(" m")
                                 : QStringLiteral("none");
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
    double mean = std::nan("");
    if (!clean.empty()) {
        mean = 0.0;
        for (double d : clean)
            mean += d;
        mean /= double(clean.size());
    }
    const int k = int(result.estimates.size());
    out << "truth samples   " << result.truth.fixes.size() << "\n"
        << "flight duration " << QString::number(result.flightDurationS, 'f', 1) << " s\n"
        << "detections      " << result.detections << " (dropped " << result.droppedDetections
        << ", unsolved " << result.unsolved << ")\n"
        << "estimates K     " << k << "\n"
        << "error > 60 m    " << glitches << " ("
        << QString::number(100.0 * glitches / std::max(k, 1), 'f', 1) << " %)\n"
        << "clean mean      " << metresText(mean) << "\n"
        << "clean p90       " << metresText(percentile(clean, 0.9)) << "\n"
        << "clean max       " << metresText(percentile(clean, 1.0)) << "\n"
        << "raw max         " << metresText(k > 0 ? rawMax : std::nan("")) << "\n"
        << "segments\n";
    for (const sim::SimulatedSegment &s : result.segments) {
        out << "  " << s.name.leftJustified(9) << s.model.leftJustified(9)
            << QString::number(s.startS, 'f', 3) << " – " << QString::number(s.endS, 'f', 3) << " s\n";
    }
}

// One line on stderr, the exit code returned.
int fail(QTextStream &err, const QString &message, int exitCode)
{
    err << "skytrace-sim: " << oneLine(message) << "\n";
    return exitCode;
}

int fail(QTextStream &err, const Error &error, int exitCode) { return fail(err, error.toString(), exitCode); }

// Why a simulation made no estimate, in words that point at what to change.
QString noEstimateReason(const sim::SimulationResult &result, double rateHz)
{
    if (result.detections == 0)
        return QStringLiteral("no RF estimate: no detection falls in the %1 s flight at --rate-hz %2")
            .arg(result.flightDurationS, 0, 'f', 1)
            .arg(rateHz);
    if (result.droppedDetections == result.detections)
        return QStringLiteral(
            "no RF estimate: all %1 detections fall in dropouts or in gaps of more than 1 s "
            "between fixes")
            .arg(result.detections);
    return QStringLiteral("no RF estimate: none of %1 detections could be located within %4 km "
                          "by multilateration (%2 unsolved, %3 dropped); are the sensors in a line, or the "
                          "flight far outside them?")
        .arg(result.detections)
        .arg(result.unsolved)
        .arg(result.droppedDetections)
        .arg(limitText(sim::kMaxEstimateSigmaM / 1000.0));
}

// --truth: reads the flight and the sensors (or makes the layout), simulates, writes the estimates,
// the sensors and a project next to each other. Returns the exit code; writes nothing unless the
// simulation made at least one estimate.
int simulateForTruth(const QString &truthPath, const QString &sensorsPath, double layoutSide,
    const sim::TruthRfSettings &settings, const QString &outDir, Expected<sim::SimulationResult> &result,
    QTextStream &err)
{
    InputSpec truthSpec;
    truthSpec.path = QFileInfo(truthPath).absoluteFilePath();
    auto truth = readTrack(truthSpec.path, InputRole::Truth, readOptionsFor(truthSpec));
    if (!truth)
        return fail(err, truth.error(), 2);
    std::vector<Sensor> sensors;
    if (sensorsPath.isEmpty()) {
        sensors = sim::squareLayout(*truth, layoutSide);
        // A flight that circles 100 km away from its own middle leaves the layout off the flight.
        if (Status usable = sim::checkSensorsForFlight(sensors, *truth); !usable)
            return fail(err,
                QStringLiteral("--sensor-layout square:%1 on %2: %3")
                    .arg(limitText(layoutSide), truthPath, usable.error().message),
                2);
    } else {
        auto read = readSensors(QFileInfo(sensorsPath).absoluteFilePath(), ReadOptions {});
        if (!read)
            return fail(err, read.error(), 2);
        sensors = std::move(*read);
        // Here, where the file is known, so that the message names it.
        if (Status usable = sim::checkSensorsForFlight(sensors, *truth, sensorsPath); !usable)
            return fail(err, usable.error(), 2);
    }
    result = sim::simulateRfForTruth(*truth, sensors, settings);
    if (!result)
        return fail(err, result.error(), 2);
    if (result->estimates.empty())
        return fail(err, makeError(noEstimateReason(*result, settings.rateHz), truthPath), 2);
    const QString stem = QFileInfo(truthPath).completeBaseName();
    const sim::RfSimulationFiles files = sim::rfSimulationFiles(outDir, stem, false);
    const QString projectPath = QDir(outDir).absoluteFilePath(stem + QStringLiteral("-rf.skytrace.json"));
    Status written = sim::writeRfSimulation(*result, files);
    if (written)
        written = saveProject(sim::projectForRfSimulation(truthSpec, *truth, files), projectPath);
    if (!written)
        return fail(err, written.error(), 3);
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
        QStringLiteral("Sensor positions (any sensors format), within 100 km of the flight."),
        QStringLiteral("FILE"));
    const QCommandLineOption layout(QStringLiteral("sensor-layout"),
        QStringLiteral("Sensor layout around the flight: square:SIDE_M, 10 to 100000 m (default "
                       "square:300)."),
        QStringLiteral("LAYOUT"));
    const QCommandLineOption timingSigma(QStringLiteral("timing-sigma-ns"),
        QStringLiteral("Arrival-time noise per sensor in ns, 0 to 1000 (default 15)."), QStringLiteral("NS"));
    const QCommandLineOption glitchRate(QStringLiteral("glitch-rate"),
        QStringLiteral("Share of detections from another emitter, 0 to 1 (default 0.1)."),
        QStringLiteral("P"));
    const QCommandLineOption rateHz(QStringLiteral("rate-hz"),
        QStringLiteral("Mean estimate rate in Hz, 0.1 to 20 (default 1)."), QStringLiteral("HZ"));
    parser.addOptions({ demo, truthFile, sensorsFile, layout, timingSigma, glitchRate, rateHz, outDir, seed,
        quiet, diagnostics });
    parser.process(app); // unknown options and missing values: Qt's one line, exit 1

    // Usage errors: one line each, exit 1, before any file is read.
    QTextStream err(stderr);
    const auto usage = [&](const QString &message) { return fail(err, message, 1); };
    const auto name
        = [](const QCommandLineOption &option) { return QStringLiteral("--") + option.names().constFirst(); };
    if (!parser.positionalArguments().isEmpty())
        return usage(QStringLiteral("unexpected argument %1 (options are spelled --name VALUE; see --help)")
                         .arg(excerpt(parser.positionalArguments().constFirst())));
    if (parser.isSet(demo) == parser.isSet(truthFile))
        return usage(QStringLiteral("give either --demo or --truth FILE (see --help)"));
    if (!parser.isSet(outDir))
        return usage(QStringLiteral("--out DIR is required"));
    if (parser.isSet(sensorsFile) && parser.isSet(layout))
        return usage(QStringLiteral("--sensors and --sensor-layout cannot be combined"));
    for (const QCommandLineOption *option : { &outDir, &truthFile, &sensorsFile, &diagnostics })
        if (parser.isSet(*option) && parser.value(*option).trimmed().isEmpty())
            return usage(QStringLiteral("%1 needs a non-empty path").arg(name(*option)));
    if (parser.isSet(demo))
        for (const QCommandLineOption *option : { &sensorsFile, &layout, &timingSigma, &glitchRate, &rateHz })
            if (parser.isSet(*option))
                return usage(QStringLiteral("%1 applies to --truth only, not to --demo").arg(name(*option)));

    quint64 seedValue = parser.isSet(demo) ? sim::kDemoSeed : 1;
    if (parser.isSet(seed)) {
        bool ok = false;
        const QString text = parser.value(seed).trimmed();
        seedValue = text.toULongLong(&ok);
        if (!ok || text.startsWith(QLatin1Char('-')))
            return usage(QStringLiteral("--seed %1 is not a whole number; accepted: 0 to %2")
                             .arg(excerpt(text))
                             .arg(std::numeric_limits<quint64>::max()));
    }

    sim::TruthRfSettings settings;
    settings.seed = seedValue;
    struct NumberOption
    {
        const QCommandLineOption *option;
        double *value;
        double min;
        double max;
        const char *unit;
    };
    const NumberOption numbers[]
        = { { &timingSigma, &settings.timingSigmaNs, 0.0, sim::kMaxTimingSigmaNs, " ns" },
              { &glitchRate, &settings.glitchRate, 0.0, 1.0, " (a share of the detections)" },
              { &rateHz, &settings.rateHz, sim::kMinRateHz, sim::kMaxRateHz, " Hz" } };
    for (const NumberOption &n : numbers) {
        if (!parser.isSet(*n.option))
            continue;
        const QString text = parser.value(*n.option).trimmed();
        bool ok = false;
        const double value = text.toDouble(&ok);
        // !(in range) also refuses nan; inf is out of every range.
        if (!ok || !(value >= n.min && value <= n.max))
            return usage(QStringLiteral("%1 %2 is %3; accepted: %4 to %5%6")
                             .arg(name(*n.option), excerpt(text),
                                 ok ? QStringLiteral("out of range") : QStringLiteral("not a number"),
                                 limitText(n.min), limitText(n.max), QLatin1String(n.unit)));
        *n.value = value;
    }
    double layoutSide = 300.0;
    if (parser.isSet(layout)) {
        const std::optional<double> side = sim::squareLayoutSide(parser.value(layout));
        if (!side)
            return usage(QStringLiteral("--sensor-layout %1 is not understood; accepted: square:SIDE_M with "
                                        "SIDE_M from %2 to %3 m")
                             .arg(excerpt(parser.value(layout)), limitText(sim::kMinLayoutSideM),
                                 limitText(sim::kMaxLayoutSideM)));
        layoutSide = *side;
    }

    Expected<sim::SimulationResult> result = makeError(QString());
    if (parser.isSet(demo)) {
        result = sim::ExperimentSimulator::run(sim::demoScenario(seedValue));
        if (!result)
            return fail(err, result.error(), 1);
        const Status written = sim::SimulationWriter::writeAll(*result, parser.value(outDir));
        if (!written)
            return fail(err, written.error(), 3);
    } else {
        const int exit = simulateForTruth(parser.value(truthFile), parser.value(sensorsFile), layoutSide,
            settings, parser.value(outDir), result, err);
        if (exit != 0)
            return exit;
    }
    if (parser.isSet(diagnostics)) {
        const Status written = writeFileAtomically(parser.value(diagnostics), diagnosticsCsv(*result));
        if (!written)
            return fail(err, written.error(), 3);
    }
    if (!parser.isSet(quiet)) {
        QTextStream out(stdout);
        printSummary(*result, out);
    }
    return 0;
}
