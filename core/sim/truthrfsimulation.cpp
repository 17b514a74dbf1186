#include "sim/truthrfsimulation.h"

#include "geo/localframe.h"
#include "rf/tdoamodel.h"
#include "sim/random.h"
#include "sim/rfdetectionsimulator.h"
#include "sim/simulationwriter.h"
#include "util/atomicwrite.h"

#include <QDir>
#include <QFileInfo>

#include <algorithm>
#include <cmath>

namespace skytrace::sim {

namespace {

// Streams of the RF noise sources (the same ids as the scenario simulator's).
enum Stream : quint64
{
    Schedule = 4,
    Sync,
    Dropout,
    Glitch,
    Timing,
    Multipath
};

constexpr double kMastM = 2.0;
constexpr double kDefaultFlightHeightM = 30.0;
constexpr double kMaxTruthGapS = 1.0; // no estimate where the log has a longer gap

double groundAltitude(const Track &truth)
{
    for (const GeoFix &f : truth.fixes)
        if (std::isfinite(f.alt))
            return f.alt;
    return 0.0;
}

} // namespace

RfOptions TruthRfSettings::rfOptions() const
{
    RfOptions rf;
    rf.meanIntervalS = 1.0 / rateHz;
    rf.intervalJitterS = 0.25 * rf.meanIntervalS;
    rf.timingSigmaNs = timingSigmaNs;
    rf.multipathProbability = multipathRate;
    rf.multipathMinNs = 20.0;
    rf.multipathMaxNs = 60.0;
    rf.glitchProbability = glitchRate;
    rf.glitchMinM = 70.0;
    rf.glitchMaxM = 200.0;
    return rf;
}

std::vector<Sensor> squareLayout(const Track &truth, double sideM)
{
    double lat = 0.0;
    double lon = 0.0;
    for (const GeoFix &f : truth.fixes) {
        lat += f.lat;
        lon += f.lon;
    }
    const double n = double(std::max<std::size_t>(truth.fixes.size(), 1));
    auto frame = LocalFrame::create(FrameSpec {}, lat / n, lon / n);
    if (!frame)
        return {};
    const double h = 0.5 * sideM;
    const double alt = groundAltitude(truth) + kMastM;
    const double corners[4][2] = { { -h, -h }, { h, -h }, { h, h }, { -h, h } };
    std::vector<Sensor> sensors;
    for (int i = 0; i < 4; ++i) {
        const GeoPoint p = frame->toGeo(corners[i][0], corners[i][1]);
        sensors.push_back({ QStringLiteral("RF%1").arg(i + 1), p.lat, p.lon, alt });
    }
    return sensors;
}

Expected<std::vector<Sensor>> sensorLayout(const QString &spec, const Track &truth)
{
    const QStringList parts = spec.trimmed().toLower().split(QLatin1Char(':'));
    bool ok = false;
    const double side = parts.size() == 2 ? parts[1].toDouble(&ok) : 0.0;
    if (parts.size() != 2 || parts[0] != QLatin1String("square") || !ok || !(side >= 10.0 && side <= 1e5))
        return makeError(
            QStringLiteral("sensor layout \"%1\" not understood; use square:SIDE_M (10 to 100000)")
                .arg(spec));
    if (truth.fixes.empty())
        return makeError(QStringLiteral("no truth fixes to centre the sensor layout on"), truth.sourcePath);
    return squareLayout(truth, side);
}

Expected<SimulationResult> simulateRfForTruth(
    const Track &truth, const std::vector<Sensor> &sensors, const TruthRfSettings &settings)
{
    if (truth.fixes.size() < 2)
        return makeError(QStringLiteral("the truth track needs at least 2 fixes"), truth.sourcePath);
    if (sensors.size() < 3)
        return makeError(
            QStringLiteral("the RF simulation needs at least 3 sensors, got %1").arg(sensors.size()));
    if (!(settings.rateHz > 0.0 && settings.rateHz <= 100.0) || !(settings.timingSigmaNs >= 0.0)
        || !(settings.glitchRate >= 0.0 && settings.glitchRate <= 1.0)
        || !(settings.multipathRate >= 0.0 && settings.multipathRate <= 1.0))
        return makeError(QStringLiteral("RF simulation: the rate must be in (0, 100] Hz, the timing σ ≥ 0, "
                                        "the glitch and multipath rates in [0, 1]"));

    double latSum = 0.0;
    double lonSum = 0.0;
    for (const Sensor &s : sensors) {
        latSum += s.lat;
        lonSum += s.lon;
    }
    auto frame
        = LocalFrame::create(FrameSpec {}, latSum / double(sensors.size()), lonSum / double(sensors.size()));
    if (!frame)
        return frame.error();

    const double ground = groundAltitude(truth);
    std::vector<Eigen::Vector3d> sensorsLocal;
    for (const Sensor &s : sensors) {
        const Eigen::Vector2d xy = frame->toLocal(s.lat, s.lon);
        sensorsLocal.push_back({ xy.x(), xy.y(), std::isfinite(s.alt) ? s.alt : ground + kMastM });
    }
    auto model = rf::TdoaModel::create(sensorsLocal, 0);
    if (!model)
        return makeError(QStringLiteral("RF simulation: %1").arg(model.error().message));

    // The flight in the frame, seconds from its first fix.
    const TimeNs t0 = truth.fixes.front().t;
    const std::size_t n = truth.fixes.size();
    std::vector<double> t(n), x(n), y(n), z(n);
    for (std::size_t i = 0; i < n; ++i) {
        const GeoFix &f = truth.fixes[i];
        const Eigen::Vector2d xy = frame->toLocal(f.lat, f.lon);
        t[i] = nsToSeconds(f.t - t0);
        x[i] = xy.x();
        y[i] = xy.y();
        z[i] = std::isfinite(f.alt) ? f.alt : ground + kDefaultFlightHeightM;
    }

    EmitterPath path;
    path.durationS = t.back();
    path.startTime = t0;
    path.positionAt = [&](double at) -> std::optional<Eigen::Vector3d> {
        const auto hi = std::size_t(std::lower_bound(t.begin(), t.end(), at) - t.begin());
        if (hi >= n)
            return std::nullopt;
        if (t[hi] == at)
            return Eigen::Vector3d(x[hi], y[hi], z[hi]);
        if (hi == 0 || t[hi] - t[hi - 1] > kMaxTruthGapS)
            return std::nullopt;
        const std::size_t lo = hi - 1;
        const double f = (at - t[lo]) / (t[hi] - t[lo]);
        return Eigen::Vector3d(
            x[lo] + f * (x[hi] - x[lo]), y[lo] + f * (y[hi] - y[lo]), z[lo] + f * (z[hi] - z[lo]));
    };

    Random root(settings.seed);
    RfStreams streams { root.split(Schedule), root.split(Sync), root.split(Dropout), root.split(Glitch),
        root.split(Timing), root.split(Multipath) };
    SimulationResult result;
    result.sensors = sensors;
    for (Sensor &s : result.sensors)
        if (!std::isfinite(s.alt))
            s.alt = ground + kMastM;
    result.truth = truth;
    result.flightDurationS = path.durationS;
    simulateRfDetections(path, *frame, *model, settings.rfOptions(), streams, result);
    return result;
}

RfSimulationFiles rfSimulationFiles(const QString &directory, const QString &stem, bool unique)
{
    const QDir dir(directory);
    const auto filesFor = [&](const QString &s) {
        return RfSimulationFiles { dir.absoluteFilePath(s + QStringLiteral("-rf-estimates.csv")),
            dir.absoluteFilePath(s + QStringLiteral("-rf-sensors.csv")) };
    };
    RfSimulationFiles files = filesFor(stem);
    for (int i = 2; unique && (QFileInfo::exists(files.estimates) || QFileInfo::exists(files.sensors)); ++i)
        files = filesFor(QStringLiteral("%1-%2").arg(stem).arg(i));
    return files;
}

Status writeRfSimulation(const SimulationResult &result, const RfSimulationFiles &files)
{
    if (!QDir().mkpath(QFileInfo(files.estimates).absolutePath()))
        return makeError(
            QStringLiteral("cannot create the output folder"), QFileInfo(files.estimates).absolutePath());
    if (Status s = writeFileAtomically(files.estimates, SimulationWriter::estimatesCsv(result)); !s)
        return s;
    return writeFileAtomically(files.sensors, SimulationWriter::sensorsCsv(result));
}

Project projectForRfSimulation(
    const InputSpec &truth, const Track &truthTrack, const RfSimulationFiles &files)
{
    Project project;
    project.truth = truth;
    project.estimates.path = files.estimates;
    project.sensorsFile.path = files.sensors;
    if (truthTrack.fixes.size() >= 2) {
        Segment whole;
        whole.name = QStringLiteral("S1");
        whole.startS = 0.0;
        whole.endS = nsToSeconds(truthTrack.fixes.back().t - truthTrack.fixes.front().t);
        project.segments.push_back(whole);
    }
    return project;
}

} // namespace skytrace::sim
