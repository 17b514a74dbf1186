#pragma once

// Builds the per-segment NIS figure ("nis"): for every filtered segment, on a log axis, the mean
// normalised innovation squared of the EKF's clean run as the verdict tests it (filled: the points
// its outlier screen accepted, RunConsistency::testedNisMean) over the interval of that test for as
// many χ²₂ values (grey bars: [χ²₂ₙ(α/4), χ²₂ₙ(1 − α/4)] / n, α = filter.divergence.false_alarm, 0.01
// by default; tracking/consistency.cpp, findInconsistency), the raw run's mean over all its points
// (hollow: the glitches' share), and the line E[NIS] = 2 of a consistent filter. A filled dot above
// its bar says the filter's R or Q is too small for the segment, below it too large: exactly the
// segments the verdict calls inconsistent by their mean (docs/verdicts.md). Segments are named on the
// x axis. Pure: clears and refills the plot. Graphs "nisClean", "nisRaw", "nisInterval" (the bars'
// data), line item "nisExpected".

#include "analysis/analysisrun.h"
#include "plots/plotstyle.h"

#include <QString>

#include <vector>

class QCustomPlot;

namespace skytrace {

// One segment's numbers as the figure shows them.
struct SegmentNis
{
    int segment = -1; // index into AnalysisResult::segments
    QString name;
    int n = 0; // NIS values the clean run's mean test reads (the interval's count)
    double clean = 0; // their mean
    double raw = 0; // the raw run's mean NIS over all its points (NaN without a raw run)
    double lower = 0, upper = 0; // the mean test's interval for n χ²₂ values
};

// The filtered segments whose clean run has NIS values, in segment order.
// falseAlarm: the verdict's α (DivergenceCriteria::falseAlarm), half of it to the mean's two tails.
std::vector<SegmentNis> segmentNis(const AnalysisResult &result, double falseAlarm);

void buildNisPlot(QCustomPlot *plot, const AnalysisRun &run, const PlotStyle &style);

} // namespace skytrace
