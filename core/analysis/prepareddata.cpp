#include "analysis/prepareddata.h"

#include "analysis/plausibility.h"
#include "io/inputquality.h"

#include <cmath>

namespace skytrace {

namespace {

// Truth and estimates (shifted by `offset`) that do not overlap in time but would after a whole-hour
// shift: a zone read wrongly, said with both files, the hours and the setting that fixes it; else
// nullopt.
std::optional<Error> clockMismatchError(
    const Experiment &experiment, const Project &project, const PreparedData &data, TimeNs offset)
{
    if (data.truthTimes.empty() || data.estimatesLocal.empty())
        return std::nullopt;
    const TimedInput truth = timedInput(experiment.truth.sourcePath,
        { data.truthTimes.front(), data.truthTimes.back() }, experiment.truthReport);
    const TimedInput estimates = timedInput(experiment.estimates.sourcePath,
        { saturatingAdd(data.estimatesLocal.front().t, offset),
            saturatingAdd(data.estimatesLocal.back().t, offset) },
        experiment.estimatesReport);
    const std::optional<ClockMismatch> mismatch = clockMismatch(truth, estimates);
    if (!mismatch)
        return std::nullopt;
    return makeError(clockMismatchMessage(*mismatch, truth, estimates),
        project.filePath.isEmpty() ? experiment.estimates.sourcePath : project.filePath);
}

} // namespace

Expected<PreparedData> prepareData(const Experiment &experiment, const Project &project)
{
    if (experiment.truth.fixes.empty())
        return makeError(QStringLiteral("no usable truth samples"), experiment.truth.sourcePath);
    // The geometry rule (issue #27) predicts each estimate's σ from the sensors: without them it
    // cannot run, and a rule that silently does nothing would hide that.
    if (project.maxPredictedSigmaM && experiment.sensors.size() < 3)
        return makeError(QStringLiteral("\"cleaning.max_predicted_sigma_m\" needs sensor positions (at least "
                                        "3 to predict a TDoA position's σ; the experiment has %1)")
                             .arg(experiment.sensors.size()),
            project.filePath);

    double originLat = experiment.truth.fixes.front().lat;
    double originLon = experiment.truth.fixes.front().lon;
    switch (project.frame.origin) {
    case FrameOrigin::Sensors:
        if (!experiment.sensors.empty()) {
            // The circular mean of the longitudes: sensors on both sides of 180° have their middle
            // near 180°, not at 0° on the far side of the Earth.
            std::vector<GeoPoint> positions;
            positions.reserve(experiment.sensors.size());
            for (const Sensor &s : experiment.sensors)
                positions.push_back({ s.lat, s.lon });
            const GeoPoint middle = meanPosition(positions);
            originLat = middle.lat;
            originLon = middle.lon;
        }
        break;
    case FrameOrigin::Truth:
        break;
    case FrameOrigin::Explicit:
        originLat = project.frame.originLat;
        originLon = project.frame.originLon;
        break;
    }
    auto frame = LocalFrame::create(project.frame.spec, originLat, originLon);
    if (!frame)
        return makeError(frame.error().message, project.filePath);

    PreparedData data;
    data.frame = std::make_shared<const LocalFrame>(std::move(frame).value());
    data.t0 = experiment.truth.fixes.front().t;

    // The truth straight into its arrays, converted in place (no temporary copies: a long flight's
    // truth is the largest thing in memory).
    const std::vector<GeoFix> &truth = experiment.truth.fixes;
    const std::size_t nTruth = truth.size();
    data.truthT.resize(nTruth);
    data.truthX.resize(nTruth);
    data.truthY.resize(nTruth);
    data.truthAlt.resize(nTruth);
    data.truthTimes.resize(nTruth);
    for (std::size_t i = 0; i < nTruth; ++i) {
        const GeoFix &f = truth[i];
        data.truthTimes[i] = f.t;
        data.truthT[i] = data.toSeconds(f.t);
        data.truthX[i] = f.lat;
        data.truthY[i] = f.lon;
        data.truthAlt[i] = f.alt;
    }
    data.frame->toLocal(data.truthX.data(), data.truthY.data(), int(nTruth));

    const std::vector<GeoFix> &estimates = experiment.estimates.fixes;
    {
        std::vector<double> a(estimates.size()), b(estimates.size());
        for (std::size_t i = 0; i < estimates.size(); ++i) {
            a[i] = estimates[i].lat;
            b[i] = estimates[i].lon;
        }
        data.frame->toLocal(a.data(), b.data(), int(estimates.size()));
        data.estimatesLocal.resize(estimates.size());
        for (std::size_t i = 0; i < estimates.size(); ++i)
            data.estimatesLocal[i] = { estimates[i].t, Eigen::Vector2d(a[i], b[i]) };
    }
    for (const Sensor &s : experiment.sensors) {
        data.sensorsLocal.push_back(data.frame->toLocal(s.lat, s.lon));
        data.sensorNames.push_back(s.name);
        data.sensorsAlt.push_back(s.alt);
    }

    AlignmentSettings alignment = project.alignment;
    if (alignment.offsetAuto && !data.estimatesLocal.empty()) {
        OffsetSearchSettings search;
        search.searchS = alignment.searchS;
        OffsetEstimate estimate
            = estimateClockOffset(data.truthSeries(), data.estimatesLocal, alignment, search);
        if (!estimate.clear) {
            // Estimates far from the flight have no clear offset either: say what is really wrong.
            const AlignmentResult unshifted
                = alignEstimatesToTruth(data.truthSeries(), data.estimatesLocal, alignment);
            if (std::optional<Error> implausible = checkEstimatesAgainstTruth(experiment, unshifted.pairs))
                return *implausible;
            if (std::optional<Error> zone = clockMismatchError(experiment, project, data, 0))
                return *zone;
            return makeError(
                QStringLiteral("\"alignment.offset_s\" is \"auto\" but the clock offset has no clear "
                               "optimum: %1; set a number instead")
                    .arg(estimate.reason),
                project.filePath);
        }
        alignment.offsetS = estimate.offsetS;
        data.offsetEstimate = std::move(estimate);
    }
    data.offsetS = alignment.offsetS;
    data.alignment = alignEstimatesToTruth(data.truthSeries(), data.estimatesLocal, alignment);
    if (data.alignment.pairs.empty() && !data.estimatesLocal.empty()) {
        // Estimates thousands of km away pair with nothing either: that is the problem to name.
        if (std::optional<Error> implausible = checkEstimatesAgainstTruth(experiment, {}))
            return *implausible;
        const TimeNs offset = secondsToNs(alignment.offsetS);
        const TimeNs first = saturatingAdd(data.estimatesLocal.front().t, offset);
        const TimeNs last = saturatingAdd(data.estimatesLocal.back().t, offset);
        const bool disjoint = last < data.truthTimes.front() || first > data.truthTimes.back();
        if (disjoint)
            if (std::optional<Error> zone = clockMismatchError(experiment, project, data, offset))
                return *zone;
        const QString span
            = QStringLiteral("estimates span %1 – %2 UTC, truth spans %3 – %4 UTC")
                  .arg(formatUtcMs(first), formatUtcMs(last), formatUtcMs(data.truthTimes.front()),
                      formatUtcMs(data.truthTimes.back()));
        return makeError(disjoint
                ? QStringLiteral("the estimates do not overlap the truth in time (%1); check the "
                                 "time zone or alignment.offset_s")
                      .arg(span)
                : QStringLiteral("no estimate could be paired with a truth sample (%1, mode %2); "
                                 "try alignment mode \"interpolate\" or a larger tolerance")
                      .arg(span, alignmentModeName(project.alignment.mode)),
            experiment.estimates.sourcePath);
    }
    // A truth-only project has no estimates file: nothing to pair, and that is not an error.
    if (data.estimatesLocal.empty() && project.hasEstimates())
        return makeError(QStringLiteral("no usable estimates"), experiment.estimates.sourcePath);
    // Estimates far from the truth (swapped or negated columns, a wrong CRS) or equal to it (the GPS
    // log as estimates) would give absurd errors, or none: refused.
    if (std::optional<Error> implausible = checkEstimatesAgainstTruth(experiment, data.alignment.pairs))
        return *implausible;
    return data;
}

} // namespace skytrace
