#include "analysis/analysisrun.h"

#include "analysis/autosegmenter.h"

namespace skytrace {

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
    run.experiment = std::move(experiment).value();
    run.data = std::move(data).value();
    applyAutoSegmentation(run.project, run.data);
    run.result = analyze(run.data, run.project);
    return run;
}

} // namespace skytrace
