#include "analysis/prepareddata.h"

#include <cmath>

namespace skytrace {

Expected<PreparedData> prepareData(const Experiment &experiment, const Project &project)
{
    if (experiment.truth.fixes.empty())
        return makeError(QStringLiteral("no usable truth samples"), experiment.truth.sourcePath);

    double originLat = experiment.truth.fixes.front().lat;
    double originLon = experiment.truth.fixes.front().lon;
    switch (project.frame.origin) {
    case FrameOrigin::Sensors:
        if (!experiment.sensors.empty()) {
            double sumLat = 0, sumLon = 0;
            for (const Sensor &s : experiment.sensors) {
                sumLat += s.lat;
                sumLon += s.lon;
            }
            originLat = sumLat / double(experiment.sensors.size());
            originLon = sumLon / double(experiment.sensors.size());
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

    const auto convert = [&](const Track &track, std::vector<LocalSample> &out) {
        const int n = int(track.fixes.size());
        std::vector<double> a(static_cast<std::size_t>(n));
        std::vector<double> b(static_cast<std::size_t>(n));
        for (int i = 0; i < n; ++i) {
            a[std::size_t(i)] = track.fixes[std::size_t(i)].lat;
            b[std::size_t(i)] = track.fixes[std::size_t(i)].lon;
        }
        data.frame->toLocal(a.data(), b.data(), n);
        out.resize(std::size_t(n));
        for (int i = 0; i < n; ++i)
            out[std::size_t(i)]
                = { track.fixes[std::size_t(i)].t, Eigen::Vector2d(a[std::size_t(i)], b[std::size_t(i)]) };
    };
    convert(experiment.truth, data.truthLocal);
    convert(experiment.estimates, data.estimatesLocal);

    const std::size_t nTruth = data.truthLocal.size();
    data.truthT.resize(nTruth);
    data.truthX.resize(nTruth);
    data.truthY.resize(nTruth);
    data.truthAlt.resize(nTruth);
    for (std::size_t i = 0; i < nTruth; ++i) {
        data.truthT[i] = data.toSeconds(data.truthLocal[i].t);
        data.truthX[i] = data.truthLocal[i].p.x();
        data.truthY[i] = data.truthLocal[i].p.y();
        data.truthAlt[i] = experiment.truth.fixes[i].alt;
    }
    for (const Sensor &s : experiment.sensors) {
        data.sensorsLocal.push_back(data.frame->toLocal(s.lat, s.lon));
        data.sensorNames.push_back(s.name);
    }

    AlignmentSettings alignment = project.alignment;
    if (alignment.offsetAuto && !data.estimatesLocal.empty()) {
        OffsetSearchSettings search;
        search.searchS = alignment.searchS;
        OffsetEstimate estimate
            = estimateClockOffset(data.truthLocal, data.estimatesLocal, alignment, search);
        if (!estimate.clear)
            return makeError(
                QStringLiteral("\"alignment.offset_s\" is \"auto\" but the clock offset has no clear "
                               "optimum: %1; set a number instead")
                    .arg(estimate.reason),
                project.filePath);
        alignment.offsetS = estimate.offsetS;
        data.offsetEstimate = std::move(estimate);
    }
    data.offsetS = alignment.offsetS;
    data.alignment = alignEstimatesToTruth(data.truthLocal, data.estimatesLocal, alignment);
    if (data.alignment.pairs.empty() && !data.estimatesLocal.empty()) {
        const TimeNs offset = secondsToNs(alignment.offsetS);
        const TimeNs first = saturatingAdd(data.estimatesLocal.front().t, offset);
        const TimeNs last = saturatingAdd(data.estimatesLocal.back().t, offset);
        const bool disjoint = last < data.truthLocal.front().t || first > data.truthLocal.back().t;
        const QString span
            = QStringLiteral("estimates span %1 – %2 UTC, truth spans %3 – %4 UTC")
                  .arg(formatUtcMs(first), formatUtcMs(last), formatUtcMs(data.truthLocal.front().t),
                      formatUtcMs(data.truthLocal.back().t));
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
    return data;
}

} // namespace skytrace
