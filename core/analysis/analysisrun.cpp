#include "analysis/analysisrun.h"

#include "analysis/autosegmenter.h"

#include <QFileInfo>

#include <algorithm>

namespace skytrace {

std::vector<SegmentTuning> completeProject(Project &project, const PreparedData &data)
{
    applyAutoSegmentation(project, data);
    if (!project.tuning)
        return {};
    std::vector<SegmentTuning> fits = tuneSegments(data, project, *project.tuning);
    for (const SegmentTuning &fit : fits) {
        Segment &segment = project.segments[std::size_t(fit.segment)];
        segment = fit.apply(segment, project.tuning->tuneR);
    }
    return fits;
}

QString runBasemapKey(const Project &project, const PreparedData &data)
{
    if (!project.basemap || !data.frame)
        return {};
    const BasemapSpec &spec = *project.basemap;
    const QFileInfo info(spec.path);
    return spec.path + QLatin1Char('|') + QString::number(info.lastModified().toMSecsSinceEpoch())
        + QLatin1Char('|') + data.frame->definition() + QLatin1Char('|')
        + QString::number(spec.opacity, 'g', 6);
}

std::shared_ptr<const RunBasemap> loadRunBasemap(const Project &project, const PreparedData &data)
{
    QString key = runBasemapKey(project, data);
    if (key.isEmpty())
        return nullptr;
    auto basemap = std::make_shared<RunBasemap>();
    basemap->key = std::move(key);
    Expected<Basemap> map = loadBasemap(project.basemap->path, *data.frame);
    if (!map) {
        basemap->error = map.error();
        return basemap;
    }
    const double opacity = std::clamp(project.basemap->opacity, 0.0, 1.0);
    for (std::uint32_t &px : map->argb) {
        const auto alpha = std::uint32_t(double(px >> 24) * opacity + 0.5);
        px = (alpha << 24) | (px & 0x00ffffffu);
    }
    basemap->map = std::move(*map);
    return basemap;
}

AnalysisRun makeAnalysisRun(std::shared_ptr<const Experiment> experiment,
    std::shared_ptr<const PreparedData> data, std::shared_ptr<const RunBasemap> basemap,
    const Project &project, std::vector<SegmentTuning> tuning)
{
    AnalysisRun run;
    run.result = analyze(*data, project);
    run.project = project;
    run.experiment = std::move(experiment);
    run.data = std::move(data);
    run.basemap = std::move(basemap);
    run.tuning = std::move(tuning);
    return run;
}

Expected<AnalysisRun> runAnalysis(const Project &given)
{
    auto experiment = loadExperiment(given);
    if (!experiment)
        return experiment.error();
    auto data = prepareData(*experiment, given);
    if (!data)
        return data.error();
    Project project = given;
    std::vector<SegmentTuning> tuning = completeProject(project, *data);
    auto prepared = std::make_shared<const PreparedData>(std::move(data).value());
    auto basemap = loadRunBasemap(project, *prepared);
    return makeAnalysisRun(std::make_shared<const Experiment>(std::move(experiment).value()),
        std::move(prepared), std::move(basemap), project, std::move(tuning));
}

} // namespace skytrace
