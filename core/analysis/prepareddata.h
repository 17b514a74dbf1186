#pragma once

// The experiment in the local metric frame, paired by time: the stage of the pipeline that only
// changes when the inputs, the frame or the alignment change. The live rerun (analyze()) starts from
// here, so parameter edits never touch PROJ or the input files.

#include "analysis/experiment.h"
#include "analysis/offsetestimator.h"
#include "data/alignment.h"
#include "geo/localframe.h"
#include "tracking/filtersettings.h"
#include "tracking/motionmodel.h"

#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <tuple>
#include <vector>

namespace skytrace {

// The truth-derived process noise of a truth span and a model (defaultProcessNoiseFor), remembered:
// it depends only on the truth, and every rerun after a parameter edit asks for every segment's
// again (a tenth of a one-hour flight's live rerun). Thread-safe: the GUI thread and the rerun
// worker analyse one PreparedData at the same time. A copy starts empty, since a copy is made to
// be changed (a PreparedData itself must not change once analysed).
class TruthNoiseMemo
{
public:
    using Key = std::tuple<int, int, MotionModel>; // truth index range [first, last), model

    TruthNoiseMemo() = default;
    TruthNoiseMemo(const TruthNoiseMemo &) { }
    TruthNoiseMemo &operator=(const TruthNoiseMemo &)
    {
        const std::lock_guard lock(m_mutex);
        m_values.clear();
        return *this;
    }

    std::optional<ProcessNoise> find(const Key &key) const
    {
        const std::lock_guard lock(m_mutex);
        const auto it = m_values.find(key);
        return it == m_values.end() ? std::nullopt : std::optional(it->second);
    }
    void store(const Key &key, const ProcessNoise &q) const
    {
        const std::lock_guard lock(m_mutex);
        if (m_values.size() >= kMaxEntries) // segment edits over a long session: never unbounded
            m_values.clear();
        m_values.emplace(key, q);
    }

private:
    static constexpr std::size_t kMaxEntries = 100'000;
    mutable std::mutex m_mutex;
    mutable std::map<Key, ProcessNoise> m_values;
};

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
    std::vector<double> sensorsAlt; // each sensor's altitude as read (m, NaN where the input has none)

    AlignmentResult alignment;
    double offsetS = 0.0; // the offset the pairs were made with (alignment.offset_s, or its estimate)
    std::optional<OffsetEstimate> offsetEstimate; // set when alignment.offset_s is "auto"
    TruthNoiseMemo processNoiseMemo; // defaultProcessNoiseFor's results

    int truthCount() const { return int(truthT.size()); }
    // The truth as the alignment and the offset estimator read it (a view of the vectors above).
    TruthSeries truthSeries() const
    {
        return { truthTimes.data(), truthX.data(), truthY.data(), truthTimes.size() };
    }
    int estimateCount() const { return int(estimatesLocal.size()); }
    double toSeconds(TimeNs t) const { return secondsBetween(t0, t); } // no int64 overflow
};

// Frame origin (sensors' mean lat/lon — the circular mean of the longitudes, see meanPosition() —,
// else first truth fix, or explicit), conversion, alignment. With "offset_s": "auto" the clock offset
// is estimated first (estimateClockOffset) and the pairs are made with it. Errors: invalid frame, no
// truth, estimates that do not overlap the truth in time (naming the project, both files, the hours
// and the zone to set when a whole-hour shift would make them overlap: io/inputquality.h,
// clockMismatch), an automatic offset without a clear optimum, estimates a median of more than
// 10 km from the truth or equal to it (checkEstimatesAgainstTruth, analysis/plausibility.h). A
// project without estimates (truth only) prepares the truth and pairs nothing.
Expected<PreparedData> prepareData(const Experiment &experiment, const Project &project);

} // namespace skytrace
