#pragma once

// points.csv of DESIGN §9: one row per paired point, the documented columns first and unchanged, then
// x, y and error of every other enabled estimator (ekf_gated_*, smoother_raw_*, …, in Estimator
// order; estimator.h); positions in the project frame (metres), empty cells where not applicable,
// clean/gated as 0/1.

#include "analysis/analysisresult.h"
#include "util/expected.h"

#include <QByteArray>
#include <QStringList>

namespace skytrace {

QStringList pointsCsvColumns(const AnalysisResult &result);
QByteArray pointsCsv(const AnalysisResult &result);
// The same bytes streamed into path through AtomicFile, never the whole file in memory (a long
// flight's points.csv is hundreds of megabytes).
Status writePointsCsv(const AnalysisResult &result, const QString &path);

} // namespace skytrace
