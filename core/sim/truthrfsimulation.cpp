#include "sim/truthrfsimulation.h"

#include "geo/localframe.h"
#include "rf/tdoamodel.h"
#include "sim/rfdetectionsimulator.h"
#include "sim/simulationwriter.h"
#include "util/atomicwrite.h"
#include "util/random.h"

#include <QDir>
#include <QFileInfo>
#include <QLocale>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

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

template<typename Point>
GeoPoint centreOfPoints(const std::vector<Point> &points)
{
    std::vector<GeoPoint> positions;
    positions.reserve(points.size());
    for (const Point &p : points)
        positions.push_back({ p.lat, p.lon });
    return meanPosition(positions);
}

// Great-circle distance on the mean Earth sphere (m): plenty for "within 100 km" on any longitude.
double groundDistanceM(double lat1, double lon1, double lat2, double lon2)
{
    constexpr double kEarthRadiusM = 6371008.8;
    constexpr double kRad = std::numbers::pi / 180.0;
    const double sinLat = std::sin(0.5 * (lat2 - lat1) * kRad);
    const double sinLon = std::sin(0.5 * (lon2 - lon1) * kRad);
    const double a = sinLat * sinLat + std::cos(lat1 * kRad) * std::cos(lat2 * kRad) * sinLon * sinLon;
    return 2.0 * kEarthRadiusM * std::asin(std::min(1.0, std::sqrt(a)));
}

QString sensorLabel(const std::vector<Sensor> &sensors, std::size_t i)
{
    const QString &name = sensors[i].name;
    return name.isEmpty() ? QStringLiteral("sensor #%1").arg(i + 1)
                          : QStringLiteral("sensor \"%1\"").arg(name);
}

// A range's limit as written in a message: "0.1", "100000" (never "1e+05").
QString limitText(double value) { return QString::number(value, 'f', QLocale::FloatingPointShortest); }

// "8890 km"; a distance too large to mean anything is not spelled out digit by digit.
QString kmText(double metres)
{
    if (!(metres < 1e9))
        return QStringLiteral("over 1000000 km");
    return QStringLiteral("%1 km").arg(metres / 1000.0, 0, 'f', 0);
}

} // namespace

GeoPoint centreOf(const std::vector<Sensor> &sensors) { return centreOfPoints(sensors); }

GeoPoint centreOf(const std::vector<GeoFix> &fixes) { return centreOfPoints(fixes); }

Status checkSettings(const TruthRfSettings &settings)
{
    if (!(settings.rateHz >= kMinRateHz && settings.rateHz <= kMaxRateHz))
        return makeError(QStringLiteral("RF simulation: the rate %1 Hz is outside %2 to %3 Hz")
                             .arg(settings.rateHz)
                             .arg(limitText(kMinRateHz), limitText(kMaxRateHz)));
    if (!(settings.timingSigmaNs >= 0.0 && settings.timingSigmaNs <= kMaxTimingSigmaNs))
        return makeError(QStringLiteral("RF simulation: the timing σ %1 ns is outside 0 to %2 ns")
                             .arg(settings.timingSigmaNs)
                             .arg(limitText(kMaxTimingSigmaNs)));
    if (!(settings.glitchRate >= 0.0 && settings.glitchRate <= 1.0))
        return makeError(
            QStringLiteral("RF simulation: the glitch rate %1 is outside 0 to 1").arg(settings.glitchRate));
    if (!(settings.multipathRate >= 0.0 && settings.multipathRate <= 1.0))
        return makeError(QStringLiteral("RF simulation: the multipath rate %1 is outside 0 to 1")
                             .arg(settings.multipathRate));
    return Ok {};
}

Status checkSensorsForFlight(
    const std::vector<Sensor> &sensors, const Track &truth, const QString &sensorsFile)
{
    const auto fail = [&](const QString &message) -> Status { return makeError(message, sensorsFile); };
    if (sensors.size() < 3)
        return fail(QStringLiteral("%1 sensors; the RF simulation needs at least 3").arg(sensors.size()));
    if (sensors.size() > std::size_t(rf::kMaxSensors))
        return fail(QStringLiteral("%1 sensors; the RF simulation takes at most %2")
                        .arg(sensors.size())
                        .arg(rf::kMaxSensors));
    const double ground = groundAltitude(truth);
    for (std::size_t i = 0; i < sensors.size(); ++i) {
        const Sensor &s = sensors[i];
        if (!(std::abs(s.lat) <= 90.0 && std::abs(s.lon) <= 180.0))
            return fail(QStringLiteral("%1 has no valid position").arg(sensorLabel(sensors, i)));
        if (s.lat == 0.0 && s.lon == 0.0)
            return fail(QStringLiteral("%1 is at 0, 0 (a missing position?)").arg(sensorLabel(sensors, i)));
        for (std::size_t k = 0; k < i; ++k)
            if (groundDistanceM(s.lat, s.lon, sensors[k].lat, sensors[k].lon) < 0.01)
                return fail(QStringLiteral("%1 and %2 are at the same place")
                                .arg(sensorLabel(sensors, k), sensorLabel(sensors, i)));
        if (truth.fixes.empty())
            continue;
        // The nearest fix only when none is near enough (the usual sensor stops at the first fix).
        const double height = std::isfinite(s.alt) ? s.alt - ground : 0.0;
        double distance = std::numeric_limits<double>::infinity();
        for (const GeoFix &f : truth.fixes) {
            distance = std::min(distance, std::hypot(groundDistanceM(s.lat, s.lon, f.lat, f.lon), height));
            if (distance <= kMaxSensorDistanceM)
                break;
        }
        if (!(distance <= kMaxSensorDistanceM))
            return fail(QStringLiteral("%1 is %2 from the flight; every sensor must be within %3 of it")
                            .arg(sensorLabel(sensors, i), kmText(distance), kmText(kMaxSensorDistanceM)));
    }
    return Ok {};
}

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
    if (truth.fixes.empty())
        return {};
    const GeoPoint centre = centreOf(truth.fixes);
    auto frame = LocalFrame::create(FrameSpec {}, centre.lat, centre.lon);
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

std::optional<double> squareLayoutSide(const QString &spec)
{
    const QStringList parts = spec.trimmed().toLower().split(QLatin1Char(':'));
    bool ok = false;
    const double side = parts.size() == 2 ? parts[1].toDouble(&ok) : 0.0;
    if (parts.size() != 2 || parts[0] != QLatin1String("square") || !ok
        || !(side >= kMinLayoutSideM && side <= kMaxLayoutSideM))
        return std::nullopt;
    return side;
}

Expected<std::vector<Sensor>> sensorLayout(const QString &spec, const Track &truth)
{
    const std::optional<double> side = squareLayoutSide(spec);
    if (!side)
        return makeError(QStringLiteral("sensor layout \"%1\" not understood; use square:SIDE_M with SIDE_M "
                                        "from %2 to %3 m")
                             .arg(spec)
                             .arg(limitText(kMinLayoutSideM), limitText(kMaxLayoutSideM)));
    if (truth.fixes.empty())
        return makeError(QStringLiteral("no truth fixes to centre the sensor layout on"), truth.sourcePath);
    return squareLayout(truth, *side);
}

Expected<SimulationResult> simulateRfForTruth(
    const Track &truth, const std::vector<Sensor> &sensors, const TruthRfSettings &settings)
{
    if (truth.fixes.size() < 2)
        return makeError(QStringLiteral("the truth track needs at least 2 fixes"), truth.sourcePath);
    if (Status valid = checkSettings(settings); !valid)
        return valid.error();
    if (Status valid = checkSensorsForFlight(sensors, truth); !valid)
        return valid.error();

    const GeoPoint centre = centreOf(sensors);
    auto frame = LocalFrame::create(FrameSpec {}, centre.lat, centre.lon);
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
    // A solution the network itself rates worse than a kilometre is the far branch of the hyperbolae
    // (seen 130 km off with 15 ns of noise): a receiver discards it, so it counts as unsolved. After
    // the detections, so that no random stream moves.
    const auto far = std::remove_if(result.estimates.begin(), result.estimates.end(),
        [](const SimulatedEstimate &e) { return !(e.fix.sigma <= kMaxEstimateSigmaM); });
    result.unsolved += int(result.estimates.end() - far);
    result.estimates.erase(far, result.estimates.end());
    return result;
}

QString temporarySimulationFolder()
{
    return QDir(QDir::tempPath()).absoluteFilePath(QStringLiteral("skytrace-simulated"));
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
