#include "analysis/analysisrun.h"

#include "analysis/autosegmenter.h"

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

Expected<AnalysisRun> runAnalysis(const Project &project)
{
    auto experiment = loadExperiment(project);
    if (!experiment)
        return experiment.error();
    auto data = prepareData(*experiment, project);
    if (!data)
        return data.error();
    AnalysisRun run;
    run.project = project;
    run.experiment = std::make_shared<const Experiment>(std::move(experiment).value());
    run.data = std::make_shared<const PreparedData>(std::move(data).value());
    run.tuning = completeProject(run.project, *run.data);
    run.result = analyze(*run.data, run.project);
    return run;
}

} // namespace skytrace
