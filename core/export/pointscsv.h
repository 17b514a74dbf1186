#pragma once

// points.csv of DESIGN §9: one row per paired point, exactly the documented columns, positions in the
// project frame (metres), empty cells where not applicable, clean/gated as 0/1.

#include "analysis/analysisresult.h"
#include "util/expected.h"

#include <QByteArray>
#include <QStringList>

namespace skytrace {

QStringList pointsCsvColumns();
QByteArray pointsCsv(const AnalysisResult &result);
// The same bytes streamed into path through AtomicFile, never the whole file in memory (a long
// flight's points.csv is hundreds of megabytes).
Status writePointsCsv(const AnalysisResult &result, const QString &path);

} // namespace skytrace
