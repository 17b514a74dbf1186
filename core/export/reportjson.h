#pragma once

// The headless report (DESIGN §9): inputs and counts, frame, overall statistics and the per-segment
// block (the numbers of the paper's Tables III/IV), as JSON. Pure: builds a document from results.

#include "analysis/analysis.h"

#include <QJsonObject>

namespace skytrace {

QJsonObject statisticsToJson(const ErrorStatistics &s);

QJsonObject buildReportJson(const Project &project, const Experiment &experiment, const PreparedData &data,
    const AnalysisResult &result);

} // namespace skytrace
