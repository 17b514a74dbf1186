#pragma once

// points.csv of DESIGN §9: one row per paired point, the documented columns first and unchanged, then
// x, y and error of every other enabled estimator (ekf_gated_*, smoother_raw_*, …, in Estimator
// order; estimator.h); positions in the project frame (metres), empty cells where not applicable,
// clean/gated as 0/1. Given the run's inputs, what the estimates file says about each estimate
// follows last, each column only when some estimate has it: rf_sigma_m (its σ, from sigma_m or a
// CEP), rf_valid_sensors and rf_sensor_names (a Keysight N6854A's sensors that took part).

#include "analysis/analysisresult.h"
#include "analysis/experiment.h"
#include "util/expected.h"

#include <QByteArray>
#include <QStringList>

namespace skytrace {

QStringList pointsCsvColumns(const AnalysisResult &result, const Experiment *inputs = nullptr);
QByteArray pointsCsv(const AnalysisResult &result, const Experiment *inputs = nullptr);
// The same bytes streamed into path through AtomicFile, never the whole file in memory (a long
// flight's points.csv is hundreds of megabytes).
Status writePointsCsv(const AnalysisResult &result, const QString &path, const Experiment *inputs = nullptr);

} // namespace skytrace
