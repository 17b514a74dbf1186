#pragma once

// The headless report (DESIGN §9): inputs and counts, frame, overall statistics and the per-segment
// block (the numbers of the paper's Tables III/IV), as JSON. Pure: builds a document from results.

#include "analysis/analysis.h"
#include "analysis/tuning.h"

#include <QJsonObject>

namespace skytrace {

QJsonObject statisticsToJson(const ErrorStatistics &s);

// `tuning`: the results of the project's "tuning" (analysisrun.h completeProject), reported as
// "tuning" when the project has it.
QJsonObject buildReportJson(const Project &project, const Experiment &experiment, const PreparedData &data,
    const AnalysisResult &result, std::span<const SegmentTuning> tuning = {});

} // namespace skytrace
