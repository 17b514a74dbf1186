#pragma once

// Simulated RF estimates for a real flight: the UAV's own GPS log (any truth file the readers take)
// is the emitter path, and the RF system — sensors, TDoA with timing noise, multipath, glitches,
// multilateration — is simulated around it exactly as for the demo (simulateRfDetections), so that
// a researcher with only a flight log gets estimates that behave like an RF network's. The
// simulation frame is the ENU frame at the sensors' mean position, the project default (DESIGN §3).
// Altitudes: the ground is the first fix's altitude (the take-off point; 0 when the log has none);
// sensors without an altitude stand on 2 m masts on it; fixes without one fly 30 m above it.
// Everything fails as an Error: fewer than 3 sensors, a truth track with fewer than 2 fixes, a layout
// text that does not parse, files that cannot be written.

#include "project/project.h"
#include "sim/experimentsimulator.h"
#include "util/expected.h"

#include <QString>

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

// "square:300": four sensors on the corners of a square of that side (m), centred on the flight's
// mean position, named RF1…RF4 (south-west, south-east, north-east, north-west).
Expected<std::vector<Sensor>> sensorLayout(const QString &spec, const Track &truth);
std::vector<Sensor> squareLayout(const Track &truth, double sideM);

// The estimates for `truth` seen by `sensors`; result.truth is `truth`, result.segments is empty.
Expected<SimulationResult> simulateRfForTruth(
    const Track &truth, const std::vector<Sensor> &sensors, const TruthRfSettings &settings);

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
