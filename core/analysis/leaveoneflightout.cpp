#include "analysis/leaveoneflightout.h"

#include "analysis/analysis.h"
#include "analysis/autosegmenter.h"
#include "analysis/experiment.h"
#include "analysis/prepareddata.h"
#include "tracking/modelregistry.h"

namespace skytrace {

Expected<TuningFlight> prepareTuningFlight(const QString &name, Project project)
{
    if (!project.tuning)
        return makeError(
            QStringLiteral("leave-one-flight-out tuning needs the project's \"tuning\""), project.filePath);
    auto experiment = loadExperiment(project);
    if (!experiment)
        return experiment.error();
    auto data = prepareData(*experiment, project);
    if (!data)
        return data.error();
    TuningFlight flight;
    flight.options = *project.tuning;
    // The segments as completeProject makes them (the minimum duration follows "tuning"), then
    // written down: the held-out run analyses exactly these.
    applyAutoSegmentation(project, *data);
    project.segmentation.automatic = false;
    project.tuning.reset();
    for (int i = 0; i < int(project.segments.size()); ++i)
        if (auto series = tuningSeries(*data, project, i))
            flight.series.push_back(std::move(*series));
    flight.project = std::move(project);

    const TuningFlight *self[] = { &flight };
    flight.inSampleFits = fitModels(self, flight.options);
    const Project inSample = withModelFits(flight.project, flight.inSampleFits, flight.options.tuneR);
    flight.inSample = summarizeFlight(name, analyze(*data, inSample));
    return flight;
}

std::vector<ModelFit> fitModels(std::span<const TuningFlight *const> training, const TuningOptions &options)
{
    std::vector<ModelFit> fits;
    for (const ModelInfo &info : motionModels()) {
        std::vector<const TuningSeries *> series;
        int flights = 0;
        for (const TuningFlight *flight : training) {
            bool gave = false;
            for (const TuningSeries &s : flight->series) {
                if (s.start.model != info.id)
                    continue;
                series.push_back(&s);
                gave = true;
            }
            flights += gave ? 1 : 0;
        }
        if (series.empty())
            continue;
        ModelFit fit;
        fit.model = info.id;
        fit.flights = flights;
        fit.fit = tuneSeries(series, options);
        fits.push_back(std::move(fit));
    }
    return fits;
}

std::vector<ModelFit> heldOutFits(
    std::span<const TuningFlight *const> flights, std::size_t heldOut, const TuningOptions &options)
{
    std::vector<const TuningFlight *> others;
    for (std::size_t i = 0; i < flights.size(); ++i)
        if (i != heldOut)
            others.push_back(flights[i]);
    return fitModels(others, options);
}

Project withModelFits(Project project, std::span<const ModelFit> fits, bool tuneR)
{
    for (Segment &segment : project.segments) {
        const std::optional<MotionModel> model = toMotionModel(segment.model);
        if (!model)
            continue;
        for (const ModelFit &fit : fits) {
            if (fit.model != *model || !fit.fit.fitted)
                continue;
            segment.q = fit.fit.q;
            if (tuneR)
                segment.r = fit.fit.r;
        }
    }
    return project;
}

} // namespace skytrace
