#include "analysis/experiment.h"

#include "io/trackreader.h"

namespace skytrace {

ReadOptions readOptionsFor(const InputSpec &input)
{
    ReadOptions o;
    o.format = input.format;
    o.columns = input.columns;
    o.timeFormat = input.timeFormat;
    o.timezone = input.timezone;
    o.date = input.date;
    o.maxBadRowFraction = input.maxBadRows;
    return o;
}

Expected<Experiment> loadExperiment(const Project &project)
{
    Experiment e;
    auto truth
        = readTrack(project.truth.path, InputRole::Truth, readOptionsFor(project.truth), &e.truthReport);
    if (!truth)
        return truth.error();
    e.truth = std::move(truth).value();
    auto estimates = readTrack(
        project.estimates.path, InputRole::Estimates, readOptionsFor(project.estimates), &e.estimatesReport);
    if (!estimates)
        return estimates.error();
    e.estimates = std::move(estimates).value();
    if (project.sensorsInline) {
        e.sensors = project.inlineSensors;
    } else if (!project.sensorsFile.path.isEmpty()) {
        auto sensors
            = readSensors(project.sensorsFile.path, readOptionsFor(project.sensorsFile), &e.sensorsReport);
        if (!sensors)
            return sensors.error();
        e.sensors = std::move(sensors).value();
    }
    return e;
}

} // namespace skytrace
