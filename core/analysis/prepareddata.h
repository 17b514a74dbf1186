#pragma once

// The experiment in the local metric frame, paired by time: the stage of the pipeline that only
// changes when the inputs, the frame or the alignment change. The live rerun (analyze()) starts from
// here, so parameter edits never touch PROJ or the input files.

#include "analysis/experiment.h"
#include "analysis/offsetestimator.h"
#include "data/alignment.h"
#include "geo/localframe.h"

#include <memory>
#include <optional>
#include <vector>

namespace skytrace {

struct PreparedData
{
    std::shared_ptr<const LocalFrame> frame; // shared: results keep it for exporting back to WGS84
    TimeNs t0 = 0; // first kept truth sample

    // Truth in the frame, structure of arrays (seconds from t0, metres) for cheap per-segment slices,
    // and its exact UTC times for the pairing: 40 bytes a truth sample, the only copy in the frame.
    std::vector<double> truthT, truthX, truthY, truthAlt;
    std::vector<TimeNs> truthTimes;
    std::vector<LocalSample> estimatesLocal;
    std::vector<Eigen::Vector2d> sensorsLocal;
    std::vector<QString> sensorNames;

    AlignmentResult alignment;
    double offsetS = 0.0; // the offset the pairs were made with (alignment.offset_s, or its estimate)
    std::optional<OffsetEstimate> offsetEstimate; // set when alignment.offset_s is "auto"

    int truthCount() const { return int(truthT.size()); }
    // The truth as the alignment and the offset estimator read it (a view of the vectors above).
    TruthSeries truthSeries() const
    {
        return { truthTimes.data(), truthX.data(), truthY.data(), truthTimes.size() };
    }
    int estimateCount() const { return int(estimatesLocal.size()); }
    double toSeconds(TimeNs t) const { return secondsBetween(t0, t); } // no int64 overflow
};

// Frame origin (sensors' mean lat/lon, else first truth fix, or explicit), conversion, alignment.
// With "offset_s": "auto" the clock offset is estimated first (estimateClockOffset) and the pairs
// are made with it. Errors: invalid frame, no truth, estimates that do not overlap the truth in time,
// an automatic offset without a clear optimum. A project
// without estimates (truth only) prepares the truth and pairs nothing.
Expected<PreparedData> prepareData(const Experiment &experiment, const Project &project);

} // namespace skytrace
