#pragma once

// points.csv of DESIGN §9: one row per paired point, exactly the documented columns, positions in the
// project frame (metres), empty cells where not applicable, clean/gated as 0/1.

#include "analysis/analysisresult.h"

#include <QByteArray>
#include <QStringList>

namespace skytrace {

QStringList pointsCsvColumns();
QByteArray pointsCsv(const AnalysisResult &result);

} // namespace skytrace
