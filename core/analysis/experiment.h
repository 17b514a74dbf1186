#pragma once

// The raw inputs of one experiment as read from the project's files, with what the readers reported.
// loadExperiment() is the only place that touches the input files; everything after it is pure
// computation. On failure the Error names the file, the line and the problem (exit code 2 headless).
// With a ProgressReporter, each file gets its share of the range by size ("Reading truth.csv", then
// the estimates, then the sensors); after a cancel the Error is cancelledError().
// Plausibility (analysis/plausibility.h): estimates that are the truth's own file are an Error;
// estimates that look like a GPS log get a warning in estimatesReport; sensors at 0, 0 or more than
// 100 km from the truth are dropped with a warning in sensorsReport (also for inline sensors, named
// after the project file).

#include "data/track.h"
#include "io/readoptions.h"
#include "project/project.h"
#include "util/expected.h"

#include <QStringList>

#include <vector>

namespace skytrace {

class ProgressReporter;

struct Experiment
{
    Track truth;
    Track estimates; // empty (and no sourcePath) for a truth-only project
    std::vector<Sensor> sensors;
    ReadReport truthReport;
    ReadReport estimatesReport;
    ReadReport sensorsReport;
};

ReadOptions readOptionsFor(const InputSpec &input);

// What the estimates file says about one estimate beyond its position and time (the Point
// inspector, the hover read-out and points.csv show it): its σ (from a sigma_m or CEP column) and
// the sensors of a Keysight N6854A geolocation (FixDetail).
struct EstimateAttributes
{
    double sigmaM = kNaN; // NaN: not given
    int validSensors = -1; // -1: not given
    QString sensorNames; // empty: not given
};
// Of estimate `index` (PointResult::estimateIndex); all absent when out of range.
EstimateAttributes estimateAttributes(const Experiment &experiment, int index);

Expected<Experiment> loadExperiment(const Project &project, ProgressReporter *progress = nullptr);

// What reading the inputs left out or noticed, one line each (no "warning: " prefix): per input file
// that had skipped rows, a line with the count by reason and the first problem; then the readers' own
// notes (duplicates dropped, rows or sensors without fix, times past midnight, a GPS-like track).
// Inline sensors' notes name the project file. Last, a line per input file (truth, estimates,
// sensors, basemap) in a temporary folder (util/folders.h), which the system may empty, unless the
// project file is in that folder as well. The headless run prints them; the GUI's status summary
// counts them and lists them in its tooltip.
QStringList inputWarnings(const Experiment &experiment, const Project &project);

} // namespace skytrace
