#pragma once

// Plausibility of an experiment's geography (issue #29: nothing absurd is ever printed as a result).
// Files each reader accepts can still not belong together: a sensor at 0°, 0° or on another
// continent (it moved the frame origin by thousands of km), estimates thousands of km from the truth
// (swapped or negated columns, a wrong CRS), estimates that are the truth itself. loadExperiment()
// and prepareData() run these checks, so the headless run and the GUI refuse or warn alike. Pure
// functions (isSameFile asks the file system); an Error names the file at fault. Distances are great-circle
// distances on a sphere of the Earth's mean radius (within 0.5 %: enough for limits of kilometres,
// and unlike distances in the frame never small for a point on the far side of the Earth).

#include "analysis/experiment.h"
#include "data/alignment.h"
#include "util/expected.h"

#include <QString>

#include <optional>
#include <vector>

namespace skytrace {

// A sensor farther than this from the truth track's extent is not one of the flight's sensors.
inline constexpr double kMaxSensorDistanceM = 100'000.0;
// Estimates whose median distance from the truth is larger are not estimates of the flight.
inline constexpr double kMaxMedianEstimateDistanceM = 10'000.0;
// Estimates within this of the truth at ≥ kCoincidentShare of the pairs are the truth, not RF.
inline constexpr double kCoincidentErrorM = 0.05;
inline constexpr double kCoincidentShare = 0.9;

double greatCircleDistanceM(double lat1, double lon1, double lat2, double lon2);

// Two names of one file: the same path, or links to one file (same device and inode). False when
// either is empty or does not exist.
bool isSameFile(const QString &a, const QString &b);

// What loadExperiment refuses before reading the estimates: the estimates input is the truth's own
// file (the import dialog's check too), or nullopt.
std::optional<QString> estimatesAreTruthFileProblem(const QString &truthPath, const QString &estimatesPath);

// The warning loadExperiment adds to the estimates' report when the estimates look like a GPS log
// (looksLikeGpsTrack, the import dialog's rule: ≥ 5 Hz and sub-metre smooth), or nullopt.
std::optional<QString> gpsLikeEstimatesWarning(const Track &estimates);

// Removes the sensors that cannot belong to the flight: at exactly 0°, 0° (no fix, as the readers
// drop DJI rows at 0, 0) or farther than kMaxSensorDistanceM from the truth's extent (its box in
// latitude and longitude, across the antimeridian too). One warning in `report.warnings` names
// `source` (the sensors file, or the project file for inline sensors) and the sensors dropped.
// Returns how many were dropped.
int dropImplausibleSensors(
    std::vector<Sensor> &sensors, const Track &truth, const QString &source, ReadReport &report);

// The estimates against the truth, once prepareData has paired them (`pairs`, possibly empty: then
// the estimates' median position is compared with the truth's). An Error naming the
// estimates file when the median distance exceeds kMaxMedianEstimateDistanceM, with a hint at the
// likely cause (swapped lat/lon, a negated longitude or latitude, one column mapped twice, degrees
// read as metres, else "check the columns or the CRS"); or when the estimates coincide with the
// truth (≥ kCoincidentShare of at least 3 pairs within kCoincidentErrorM). Reads the experiment's
// truth and estimate fixes (the pairs' estimateIndex points into the latter); nullopt when either
// is empty.
std::optional<Error> checkEstimatesAgainstTruth(
    const Experiment &experiment, const std::vector<PairedPoint> &pairs);

} // namespace skytrace
