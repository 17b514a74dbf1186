#pragma once

// One complete analysis: the project it ran on, the inputs as read, the prepared data, the basemap
// and the results. What the headless runner, the exporters and the GUI document hold; assembled in
// one place (makeAnalysisRun) from parts that are immutable and shared between the runs of one
// experiment.

#include "analysis/analysis.h"
#include "analysis/tuning.h"
#include "geo/basemap.h"

#include <memory>

namespace skytrace {

// The project's basemap as the runs draw it: loaded (GDAL, resampled into the frame) off the GUI
// thread, once per file version, frame and opacity (`key`), its alpha already scaled by the opacity.
// A basemap that cannot be read is still one: `error` says why (naming the file) and the figures
// show that instead.
struct RunBasemap
{
    QString key; // runBasemapKey() of what it was loaded for
    Basemap map; // empty when error is set
    std::optional<Error> error;
};

// What identifies a project's basemap in a frame: path, the file's modification time, the frame's
// definition and the opacity. Empty when the project has none or the data has no frame (nothing to
// draw). Cheap (one stat): compare it with RunBasemap::key to know whether to load again.
QString runBasemapKey(const Project &project, const PreparedData &data);
// Loads it (slow: reads and resamples the raster; safe off the GUI thread). Null when the key is empty.
std::shared_ptr<const RunBasemap> loadRunBasemap(const Project &project, const PreparedData &data);

struct AnalysisRun
{
    Project project;
    // The inputs as read and as prepared, immutable and shared: the reruns of one experiment (every
    // edit in the GUI) point at the same ones instead of copying them (a long flight's truth is
    // megabytes). Never null: an empty run holds empty ones.
    std::shared_ptr<const Experiment> experiment = std::make_shared<const Experiment>();
    std::shared_ptr<const PreparedData> data = std::make_shared<const PreparedData>();
    // Null: the project has no basemap (or the data no frame).
    std::shared_ptr<const RunBasemap> basemap;
    AnalysisResult result;
    std::vector<SegmentTuning> tuning; // one per segment when the project asks for "tuning"
};

// The one place a run is assembled from its parts (the GUI's reruns and loads, the headless run,
// runAnalysis): analyze() on the shared inputs, which the run then shares, never copies. Returned by
// value: moved into a shared_ptr<const AnalysisRun> by those that publish it.
AnalysisRun makeAnalysisRun(std::shared_ptr<const Experiment> experiment,
    std::shared_ptr<const PreparedData> data, std::shared_ptr<const RunBasemap> basemap,
    const Project &project, std::vector<SegmentTuning> tuning = {});

// The step between prepareData and analyze that every caller (runAnalysis, the headless run, the
// GUI's load) takes: the automatic segments when "segmentation" is "auto", then the tuned q (and r)
// of every filtered segment when "tuning" is set, written into project.segments as explicit
// values. Returns the tuning results (empty without "tuning").
std::vector<SegmentTuning> completeProject(Project &project, const PreparedData &data);

// loadExperiment + prepareData + completeProject + loadRunBasemap + makeAnalysisRun; the Error names
// file, line and problem (a basemap that cannot be read is not one: see RunBasemap::error).
Expected<AnalysisRun> runAnalysis(const Project &project);

} // namespace skytrace
