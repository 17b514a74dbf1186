#pragma once

// Simulated RF estimates for a real flight: the UAV's own GPS log (any truth file the readers take)
// is the emitter path, and the RF system — sensors, TDoA with timing noise, multipath, glitches,
// multilateration — is simulated around it exactly as for the demo (simulateRfDetections), so that
// a researcher with only a flight log gets estimates that behave like an RF network's. The
// simulation frame is the ENU frame at the sensors' mean position, the project default (DESIGN §3).
// Altitudes: the ground is the first fix's altitude (the take-off point; 0 when the log has none);
// sensors without an altitude stand on 2 m masts on it; fixes without one fly 30 m above it.
// Everything fails as an Error: sensors that cannot locate this flight (checkSensorsForFlight),
// settings outside their ranges, a truth track with fewer than 2 fixes, a layout text that does not
// parse, files that cannot be written. Positions are averaged with the circular mean of the
// longitudes (centreOf), so that a flight or a network across the antimeridian is centred on itself.

#include "geo/localframe.h"
#include "project/project.h"
#include "sim/experimentsimulator.h"
#include "util/expected.h"

#include <QString>

#include <optional>
#include <vector>

namespace skytrace::sim {

// The RF options of a simulated network for a real flight (the demo's multipath and glitch model).
struct TruthRfSettings
{
    quint64 seed = 1;
    double rateHz = 1.0; // mean detection rate
    double timingSigmaNs = 15.0;
    double glitchRate = 0.1; // share of detections that come from another emitter
    double multipathRate = 0.12; // share of detections with a late path (20–60 ns) at one sensor

    RfOptions rfOptions() const;
};

// The accepted ranges of the settings (skytrace-sim's; the dialog's spin boxes have the same): beyond them a
// simulation makes no estimates (a rate so low that no detection falls in the flight) or absurd ones.
inline constexpr double kMinRateHz = 0.1;
inline constexpr double kMaxRateHz = 20.0;
inline constexpr double kMaxTimingSigmaNs = 1000.0; // 300 m of range noise per sensor
inline constexpr double kMinLayoutSideM = 10.0;
inline constexpr double kMaxLayoutSideM = 100000.0;
// Estimates whose own σ (√trace of the CRLB at the solution) is larger are counted as unsolved.
inline constexpr double kMaxEstimateSigmaM = 1000.0;
// A sensor farther than this from every fix of the flight is a wrong file or a missing position.
inline constexpr double kMaxSensorDistanceM = 100000.0;

// The settings within their ranges; the Error says which is not (not about a file).
Status checkSettings(const TruthRfSettings &settings);

// Whether `sensors` can locate `truth`: 3 to rf::kMaxSensors of them, each with a valid position that
// is not 0, 0 (a missing position written as zeros), no two at the same place, each within
// kMaxSensorDistanceM of the flight (horizontally from its nearest fix, vertically from its ground).
// The Error names `sensorsFile` (when given) and the sensor.
Status checkSensorsForFlight(
    const std::vector<Sensor> &sensors, const Track &truth, const QString &sensorsFile = {});

// The middle of the sensors or of the fixes (geo's meanPosition: the circular mean of the
// longitudes, so on any longitude); NaN for none.
GeoPoint centreOf(const std::vector<Sensor> &sensors);
GeoPoint centreOf(const std::vector<GeoFix> &fixes);

// "square:300": four sensors on the corners of a square of that side (m, kMinLayoutSideM to
// kMaxLayoutSideM), centred on the flight's middle (centreOf: on any longitude), named
// RF1…RF4 (south-west, south-east, north-east, north-west).
Expected<std::vector<Sensor>> sensorLayout(const QString &spec, const Track &truth);
// The side of a "square:SIDE_M" layout text; nullopt when it does not parse or is out of range.
std::optional<double> squareLayoutSide(const QString &spec);
std::vector<Sensor> squareLayout(const Track &truth, double sideM);

// The estimates for `truth` seen by `sensors`; result.truth is `truth`, result.segments is empty.
// Checks the settings and the sensors (checkSensorsForFlight, naming no file) first. The result may
// hold no estimate (every detection dropped or unsolved — a solution with σ over kMaxEstimateSigmaM
// counts as unsolved): the caller decides what that means.
Expected<SimulationResult> simulateRfForTruth(
    const Track &truth, const std::vector<Sensor> &sensors, const TruthRfSettings &settings);

// Where the GUI writes a simulation for a project that has no file yet: "skytrace-simulated" in the
// system's temporary folder. Saving the project copies what it holds beside the project
// (Document::saveAs), so that a saved project never points into it.
QString temporarySimulationFolder();

// The files of a simulation next to each other: <stem>-rf-estimates.csv and <stem>-rf-sensors.csv.
struct RfSimulationFiles
{
    QString estimates;
    QString sensors;
};
// Paths in `directory` for `stem`; unique: when either file exists already, "<stem>-2", "-3", … is
// used instead (the GUI never overwrites the files an earlier simulation's undo step points at).
RfSimulationFiles rfSimulationFiles(const QString &directory, const QString &stem, bool unique);
Status writeRfSimulation(const SimulationResult &result, const RfSimulationFiles &files);

// A project for the simulated experiment: `truth` as given (its read options kept), the written
// estimates and sensors, the default settings and one CV segment "S1" over the whole flight.
Project projectForRfSimulation(
    const InputSpec &truth, const Track &truthTrack, const RfSimulationFiles &files);

} // namespace skytrace::sim
